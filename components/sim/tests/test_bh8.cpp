#include "phri/sim/bh8.hpp"

#include <gtest/gtest.h>

using namespace phri::sim;

namespace {
void run(Bh8Sim& h, double seconds, std::optional<double> handle) {
  for (int k = 0; k < static_cast<int>(seconds / 0.01 + 0.5); ++k) h.step(0.01, handle);
}
}  // namespace

TEST(Bh8, ClosesOnAirToItsLimitInAboutASecondWithoutAGrasp) {
  Bh8Params p;
  Bh8Sim h(p);
  h.command(GripperAction::Close);
  run(h, 0.5, std::nullopt);
  EXPECT_NEAR(h.state().finger_rad[0], 1.2, 1e-9);
  EXPECT_TRUE(h.state().moving);
  run(h, 1.0, std::nullopt);
  for (double q : h.state().finger_rad) EXPECT_DOUBLE_EQ(q, p.finger_max_rad);
  EXPECT_FALSE(h.state().grasped);
  EXPECT_FALSE(h.state().moving);
  h.command(GripperAction::Open);
  run(h, 1.1, std::nullopt);
  for (double q : h.state().finger_rad) EXPECT_DOUBLE_EQ(q, 0.0);
}

TEST(Bh8, GraspsAHandleByStallingEveryFingerOnIt) {
  Bh8Params p;
  Bh8Sim h(p);
  const double d = 40;  // a 40 mm handle
  const double contact = h.contactAngle(d);
  EXPECT_NEAR(contact, p.finger_max_rad * (1 - 40.0 / 180), 1e-12);
  h.command(GripperAction::Close);
  run(h, 2, d);
  EXPECT_TRUE(h.state().grasped);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_TRUE(h.state().stalled[i]);
    EXPECT_NEAR(h.state().strain[i], p.stall_strain, 1e-9);
    EXPECT_NEAR(h.state().finger_rad[i], contact + p.stall_strain / p.contact_stiffness_per_rad, 1e-9);
  }
  EXPECT_FALSE(h.state().moving);
  // The handle taken away (it slipped out): no grasp, the fingers go on closing.
  h.step(0.01, std::nullopt);
  EXPECT_FALSE(h.state().grasped);
  run(h, 1, std::nullopt);
  EXPECT_DOUBLE_EQ(h.state().finger_rad[2], p.finger_max_rad);
}

TEST(Bh8, OpenReleasesAndSpreadMovesWithinItsRange) {
  Bh8Params p;
  Bh8Sim h(p);
  h.command(GripperAction::Close);
  run(h, 2, 60.0);
  ASSERT_TRUE(h.state().grasped);
  h.command(GripperAction::Open);
  h.step(0.01, 60.0);
  EXPECT_FALSE(h.state().grasped);
  h.command(GripperAction::Spread, 5.0);  // clamped to 180 deg
  run(h, 0.5, std::nullopt);
  EXPECT_NEAR(h.state().spread_rad, 1.55, 1e-9);
  run(h, 1, std::nullopt);
  EXPECT_DOUBLE_EQ(h.state().spread_rad, p.spread_max_rad);
  // The emergency stop: every motion stops where it is.
  h.command(GripperAction::Close);
  run(h, 0.3, std::nullopt);
  const double at = h.state().finger_rad[0];
  h.halt();
  run(h, 1, std::nullopt);
  EXPECT_DOUBLE_EQ(h.state().finger_rad[0], at);
  EXPECT_FALSE(h.state().moving);
}

TEST(Bh8Params, Validate) {
  EXPECT_TRUE(Bh8Params{}.validate().empty());
  Bh8Params p;
  p.stall_strain = 2;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].message, "expected in (0, 1], got 2");
}
