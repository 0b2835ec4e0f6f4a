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
  // The newest deadline that passed is served at once (late), the older ones skipped: the next one
  // is at most a period after the call (no burst of catch-up ticks), still on the original grid.
  const auto served = loop.lastDeadline();
  EXPECT_LE(served, called);
  EXPECT_LT(called - served, period);
  const auto next = loop.nextDeadline();
  EXPECT_GT(next, called);
  EXPECT_LE(next - called, period);
  EXPECT_EQ((next - missed_from) % period, Clock::duration::zero());
}

// A tick that overran its period by a little is served late, not dropped: the gap between the
// ticks stays below two periods (a dropped tick made it exactly two: a command stream's 2-period
// DDS deadline then fired on the jitter of a single late step).
TEST(FixedRateLoop, ALateTickIsServedNotDropped) {
  phri::FixedRateLoop loop(100.0);  // 10 ms
  const auto period = loop.period();
  loop.waitNext();
  const auto first = loop.lastDeadline();
  // The step overran into the next period (the deadline passed a little before the call).
  std::this_thread::sleep_until(loop.nextDeadline() + std::chrono::microseconds(200));
  const auto overruns = loop.overruns();
  const auto called = Clock::now();
  loop.waitNext();
  // The late tick's own deadline, not the one after (a host stall may have made the call later
  // still: then the newest deadline before the call).
  const auto own = first + period * ((called - first) / period);
  EXPECT_EQ(loop.lastDeadline(), own);
  EXPECT_GE(loop.overruns(), overruns + 1);
  EXPECT_EQ(loop.nextDeadline(), own + period);
}
}  // namespace
