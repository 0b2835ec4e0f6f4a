#include "phri/core/rate_loop.hpp"

#include <gtest/gtest.h>

namespace {
using Clock = phri::FixedRateLoop::Clock;

// Judged against the deadlines the loop keeps, not against how long a sleep took: this host stalls
// now and then for tens of ms, and a wall-time bound would fail on the host, not on the loop.
TEST(FixedRateLoop, CountsOverrunsInsteadOfDrifting) {
  phri::FixedRateLoop loop(200.0);  // 5 ms
  const auto period = loop.period();
  loop.waitNext();
  EXPECT_EQ(loop.overruns(), 0u);
  const auto missed_from = loop.nextDeadline();
  std::this_thread::sleep_for(std::chrono::milliseconds(23));  // misses at least 4 deadlines
  const auto called = Clock::now();
  loop.waitNext();
  // Every deadline that passed before the call is an overrun, none more.
  const auto passed = static_cast<std::uint64_t>((called - missed_from) / period + 1);
  EXPECT_GE(loop.overruns(), 4u);
  EXPECT_GE(loop.overruns(), passed);
  EXPECT_LE(loop.overruns(), passed + 1);
  // Re-anchored: the deadline it waited for was the first one after the call, so the next one is at
  // most two periods after it (no burst of catch-up ticks), and still on the original grid.
  const auto next = loop.nextDeadline();
  EXPECT_GT(next - called, period);
  EXPECT_LE(next - called, 2 * period);
  EXPECT_EQ((next - missed_from) % period, Clock::duration::zero());
}
}  // namespace
