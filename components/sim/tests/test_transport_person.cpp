// The joint transportation's person: lead, lower the hand, let go, take the lifted object, carry it,
// lower it, and let the robot go; the pull only while they hold; the carry leg in scenario time.
#include "phri/sim/transport_person.hpp"

#include <gtest/gtest.h>

using namespace phri::sim;
using Eigen::Vector3d;

namespace {
struct Fixture {
  HumanSpec lead;
  TransportPersonSpec spec;
  Fixture() {
    lead.path_mm = {{0, 0}, {300, 0}};
    lead.speed_mm_s = 100, lead.start_s = 0, lead.stiffness_n_mm = 0.3, lead.damping_n_s_mm = 0;
    spec.lower_mm = 150, spec.lower_speed_mm_s = 100, spec.stand_s = 1, spec.hold_low_s = 1;
    spec.take_lift_mm = 50, spec.take_after_s = 2;
    spec.carry = lead;
    spec.carry.path_mm = {{0, 0}, {0, 500}};
  }
};
}  // namespace

TEST(TransportPerson, LeadsLowersLetsGoTakesCarriesAndHandsOver) {
  Fixture f;
  const Vector3d grip(1000, 0, 800);
  TransportPerson p(f.lead, f.spec, grip);
  const double dt = 0.01;
  Vector3d robot = grip;  // a robot hand that follows the person exactly
  bool held = false;
  double lift = 0;
  for (int k = 0; k <= 100 * 40; ++k) {
    const double t = k * dt;
    if (t >= 9 && t < 9.01) held = true;            // the robot grasps ...
    if (held) lift = std::min(100.0, (t - 9) * 100);  // ... and lifts 100 mm
    if (p.phase() == TransportPhase::Carry && p.loweredLoadS() && t > *p.loweredLoadS() + 1) held = false;  // it lets go
    p.step(t, robot, held, lift);
    if (p.holds()) robot = p.hand();
    if (k == 300) {
      EXPECT_NEAR(p.hand().x(), 1300, 1e-9);  // the lead path's end (3 s at 100 mm/s)
    }
    if (k == 500) {  // stood 1 s, then lowered 100 mm/s for 1 s
      EXPECT_EQ(p.phase(), TransportPhase::Lead);
      EXPECT_NEAR(p.hand().z(), 800 - 100, 1e-6);
    }
  }
  ASSERT_TRUE(p.loweredAtObjectS());
  EXPECT_NEAR(*p.loweredAtObjectS(), 5.5, 0.011);  // 150 mm at 100 mm/s after standing 1 s
  ASSERT_TRUE(p.tookS());
  EXPECT_NEAR(*p.tookS(), 9.5 + 2, 0.011);  // lifted 50 mm at 9.5 s, then take_after_s
  ASSERT_TRUE(p.loweredLoadS());
  EXPECT_NEAR(*p.loweredLoadS(), *p.tookS() + 5 + 1 + 1.5, 0.02);  // 500 mm at 100 mm/s, stand, lower
  EXPECT_EQ(p.phase(), TransportPhase::Delivered);
  EXPECT_NEAR(p.hand().y(), 500, 1e-6);  // the carry path relative to where they took the object
  EXPECT_FALSE(p.holds());
  EXPECT_EQ(p.pull(robot + Vector3d(0, 0, 100), Vector3d::Zero()), Vector3d::Zero());
}

TEST(TransportPerson, PullsOnlyWhileHoldingAndLetsGoWhenTheHandsDriftApart) {
  Fixture f;
  const Vector3d grip(0, 0, 800);
  TransportPerson p(f.lead, f.spec, grip);
  p.step(1.0, grip, false, 0);
  const Vector3d f1 = p.pull(grip, Vector3d::Zero());
  EXPECT_NEAR(f1.x(), 0.3 * 100, 1e-9);  // 100 mm ahead, 0.3 N/mm
  EXPECT_TRUE(p.holds());
  EXPECT_EQ(p.pull(grip - Vector3d(1000, 0, 0), Vector3d::Zero()), Vector3d::Zero());  // 1.1 m apart: they let go
  EXPECT_FALSE(p.holds());
  EXPECT_TRUE(p.letGoEarly());
}

TEST(TransportPerson, TheObjectMustBeLiftedLongEnoughBeforeTheyTakeIt) {
  Fixture f;
  const Vector3d grip(0, 0, 800);
  TransportPerson p(f.lead, f.spec, grip);
  double t = 0;
  for (; p.phase() == TransportPhase::Lead; t += 0.01) p.step(t, p.hand(), false, 0);
  EXPECT_FALSE(p.holds());  // let go
  for (double u = 0; u < 1.5; u += 0.01, t += 0.01) p.step(t, grip, true, 60);  // lifted 1.5 s
  for (double u = 0; u < 0.3; u += 0.01, t += 0.01) p.step(t, grip, true, 20);  // set back down
  for (double u = 0; u < 1.5; u += 0.01, t += 0.01) p.step(t, grip, true, 60);  // lifted again: 1.5 s < 2 s
  EXPECT_EQ(p.phase(), TransportPhase::LetGo);
  for (double u = 0; u < 0.6; u += 0.01, t += 0.01) p.step(t, grip, true, 60);
  EXPECT_EQ(p.phase(), TransportPhase::Carry);
}

TEST(TransportPerson, AnEmergencyStopFreezesTheLowering) {
  Fixture f;
  const Vector3d grip(0, 0, 800);
  TransportPerson p(f.lead, f.spec, grip);
  for (int k = 0; k <= 450; ++k) p.step(k * 0.01, p.hand(), false, 0);  // path end 3 s, stand 1 s, 0.5 s lowering
  const double z = p.hand().z();
  EXPECT_NEAR(z, 800 - 50, 1.5);
  for (int k = 451; k <= 950; ++k) p.step(k * 0.01, p.hand(), false, 0, /*frozen*/ true);  // 5 s stopped
  EXPECT_DOUBLE_EQ(p.hand().z(), z);
  EXPECT_EQ(p.phase(), TransportPhase::Lead);
  for (int k = 951; k <= 1150; ++k) p.step(k * 0.01, p.hand(), false, 0);  // released: 1 s more lowers the rest
  EXPECT_NEAR(p.hand().z(), 800 - 150, 1e-6);
}

TEST(TransportPersonSpec, ValidateNamesTheKey) {
  TransportPersonSpec s;
  s.carry.path_mm = {{0, 0}};
  s.lower_mm = 0;
  s.take_after_s = -1;
  const auto is = s.validate();
  ASSERT_EQ(is.size(), 2u);
  EXPECT_EQ(is[0].key, "lower_mm");
  EXPECT_EQ(is[0].message, "expected in (0, 600], got 0");
  EXPECT_EQ(is[1].key, "take_after_s");
}
