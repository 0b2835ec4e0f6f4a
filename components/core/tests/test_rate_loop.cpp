#include "phri/core/rate_loop.hpp"

#include <gtest/gtest.h>

namespace {
TEST(FixedRateLoop, CountsOverrunsInsteadOfDrifting) {
  phri::FixedRateLoop loop(200.0);  // 5 ms
  loop.waitNext();
  EXPECT_EQ(loop.overruns(), 0u);
  std::this_thread::sleep_for(std::chrono::milliseconds(23));  // misses 4 deadlines
  loop.waitNext();
  EXPECT_GE(loop.overruns(), 4u);
  EXPECT_LE(loop.overruns(), 6u);
  const auto before = phri::FixedRateLoop::Clock::now();
  loop.waitNext();  // re-anchored: one period, not a burst
  const double dt = std::chrono::duration<double>(phri::FixedRateLoop::Clock::now() - before).count();
  EXPECT_LT(dt, 0.0075);
}
}  // namespace
