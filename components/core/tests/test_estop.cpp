#include "phri/core/estop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

using phri::EstopEvent;
using phri::EstopLatch;

TEST(EstopLatch, LatchesOnARaiseAndOnlyAnExplicitNewerResetReleasesIt) {
  EstopLatch l;
  EXPECT_FALSE(l.latched());
  EXPECT_EQ(l.describe(), "clear");
  EXPECT_TRUE(l.apply({true, "phri estop", "operator", 10.0}));
  EXPECT_TRUE(l.latched());
  EXPECT_EQ(l.describe(), "latched by phri estop (operator) at 10.000");
  EXPECT_FALSE(l.apply({true, "phri-sim", "collision", 11.0}));  // still latched
  EXPECT_FALSE(l.apply({false, "phri estop", "stale reset", 9.0}));  // older than the raises: ignored
  EXPECT_TRUE(l.latched());
  EXPECT_TRUE(l.apply({false, "phri estop", "operator", 12.0}));
  EXPECT_FALSE(l.latched());
  EXPECT_EQ(l.describe(), "released");
  EXPECT_FALSE(l.apply({true, "phri-sim", "late copy of the old raise", 11.0}));  // a late joiner's history
  EXPECT_FALSE(l.latched());
  EXPECT_EQ(l.raises(), 3u);
  EXPECT_EQ(l.resets(), 2u);
}

// Property: the verdict depends on the events, not on the order they arrive in (a late joiner gets
// each writer's last event in any order): latched iff the newest raise is newer than the newest reset.
TEST(EstopLatch, VerdictIsIndependentOfArrivalOrder) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<EstopEvent> ev;
    const int n = 1 + static_cast<int>(rng() % 8);
    double newest_raise = -1, newest_reset = -1;
    for (int i = 0; i < n; ++i) {
      const bool raise = rng() % 2 == 0;
      const double t = 1 + static_cast<double>(rng() % 1000) + 0.001 * i;  // distinct stamps
      ev.push_back({raise, "w" + std::to_string(i), "", t});
      (raise ? newest_raise : newest_reset) = std::max(raise ? newest_raise : newest_reset, t);
    }
    const bool expected = newest_raise > newest_reset;
    for (int perm = 0; perm < 4; ++perm) {
      std::shuffle(ev.begin(), ev.end(), rng);
      EstopLatch l;
      for (const auto& e : ev) l.apply(e);
      ASSERT_EQ(l.latched(), expected) << "trial " << trial;
      if (expected) {
        ASSERT_EQ(l.lastRaise().stamp_s, newest_raise);
      }
    }
  }
}
