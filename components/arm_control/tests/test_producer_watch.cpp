#include "phri/arm_control/producer_watch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {
using namespace phri::arm;
constexpr double kNone = std::numeric_limits<double>::infinity();

ProducerAges ages(double base, double force, double perception) { return {{base, force, perception}}; }

TEST(ProducerWatch, NothingRequiredNeverHolds) {
  ProducerWatch w(SupervisionParams{});
  EXPECT_FALSE(w.tick(ages(kNone, kNone, kNone)).hold);
  EXPECT_FALSE(w.tick(ages(NAN, 5, 5)).hold);
}

TEST(ProducerWatch, ASilentRequiredProducerHoldsAndSaysWhich) {
  SupervisionParams p;
  p.base_control = p.force_sensing = p.perception = true;
  ProducerWatch w(p);
  auto v = w.tick(ages(0.02, 0.01, 0.03));
  EXPECT_FALSE(v.hold);
  EXPECT_FALSE(v.changed);
  v = w.tick(ages(0.101, 0.01, 0.03));  // base control past its 0.1 s
  EXPECT_TRUE(v.hold);
  EXPECT_TRUE(v.changed);
  EXPECT_EQ(v.silent, Producer::BaseControl);
  EXPECT_STREQ(toString(v.silent), "phri-base-control");
  EXPECT_DOUBLE_EQ(v.silent_for_s, 0.101);
  v = w.tick(ages(0.2, 0.01, 0.03));
  EXPECT_TRUE(v.hold);
  EXPECT_FALSE(v.changed);  // logged once
  v = w.tick(ages(0.01, 0.01, 0.03));
  EXPECT_FALSE(v.hold);
  EXPECT_TRUE(v.changed);
  // Perception has its own, longer timeout.
  EXPECT_FALSE(w.tick(ages(0.01, 0.01, 0.4)).hold);
  v = w.tick(ages(0.01, 0.01, 0.6));
  EXPECT_TRUE(v.hold);
  EXPECT_EQ(v.silent, Producer::Perception);
  EXPECT_STREQ(toString(v.silent), "perception");
}

TEST(ProducerWatch, NeverReceivedOrNanIsSilent) {
  SupervisionParams p;
  p.force_sensing = true;
  ProducerWatch w(p);
  auto v = w.tick(ages(kNone, kNone, kNone));
  EXPECT_TRUE(v.hold);
  EXPECT_EQ(v.silent, Producer::ForceSensing);
  EXPECT_TRUE(std::isinf(v.silent_for_s));
  EXPECT_TRUE(w.tick(ages(0, NAN, 0)).hold);
  EXPECT_FALSE(w.tick(ages(kNone, 0.05, kNone)).hold);  // the others are not required
}

// Property: over random ages, hold is exactly "some required producer is older than its timeout".
TEST(ProducerWatch, HoldIsExactlyARequiredProducerPastItsTimeout) {
  std::uint32_t state = 20261218;
  auto uniform = [&] { return (state = state * 1664525u + 1013904223u) / 4294967296.0; };
  for (int mask = 0; mask < 8; ++mask) {
    SupervisionParams p;
    p.base_control = mask & 1, p.force_sensing = mask & 2, p.perception = mask & 4;
    ProducerWatch w(p);
    for (int i = 0; i < 2000; ++i) {
      const ProducerAges a = ages(uniform() * 0.2, uniform() * 0.2, uniform() * 1.0);
      const bool expect = (p.base_control && a.age_s[0] > 0.1) || (p.force_sensing && a.age_s[1] > 0.1) ||
                          (p.perception && a.age_s[2] > 0.5);
      ASSERT_EQ(w.tick(a).hold, expect) << "mask " << mask << " case " << i;
    }
  }
}

TEST(SupervisionParams, TimeoutsAreBounded) {
  SupervisionParams p;
  EXPECT_TRUE(p.validate().empty());
  p.twist_timeout_s = 0;
  p.obstacles_timeout_s = 3;
  const auto is = p.validate();
  ASSERT_EQ(is.size(), 2u);
  EXPECT_EQ(is[0].key, "twist_timeout_s");
  EXPECT_EQ(is[0].message, "expected a value in (0, 1], got 0");
  EXPECT_EQ(is[1].key, "obstacles_timeout_s");
  EXPECT_EQ(is[1].message, "expected a value in (0, 2], got 3");
}
}  // namespace
