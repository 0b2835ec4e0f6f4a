// phri-base-control's input handling as a plain class: what reaches the VES from joint_states and
// scan, and what is rejected.
#include "phri/base_control/input_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {
using namespace phri;

class BaseGate : public testing::Test {
 protected:
  BaseGate() : model_(kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml")) {
    params_.robot = "aros.yaml";
    params_.laser_mount_xy_yaw = {100, 0, 90};
    gate_ = std::make_unique<base::BaseInputGate>(model_, params_);
    q_.assign(7, 0.2);
    ranges_.assign(181, 2.5f);
  }
  base::JointPositions js(double age) { return {q_.data(), q_.size(), age}; }
  base::ScanSample scan(double age, std::uint64_t seq = 1) {
    return {ranges_.data(), ranges_.size(), -M_PI / 2, M_PI / 180, age, seq};
  }
  kin::ChainModel model_;
  base::BaseProcessParams params_;
  std::unique_ptr<base::BaseInputGate> gate_;
  std::vector<double> q_;
  std::vector<float> ranges_;
};

TEST_F(BaseGate, AFreshJointStateGivesTheArmsPointsByForwardKinematics) {
  auto s = js(0.0);
  const base::ArmPoints& p = gate_->arm(&s);
  kin::ChainData d(model_);
  kin::JointVector q(7);
  q.setConstant(0.2);
  kin::forwardKinematics(model_, d, q);
  EXPECT_NEAR((p.hand - kin::hand(model_, d)).norm(), 0, 1e-12);
  EXPECT_NEAR((p.elbow - kin::elbow(model_, d)).norm(), 0, 1e-12);
  EXPECT_EQ(gate_->rejection().field, nullptr);
}

TEST_F(BaseGate, NoStaleOrBadJointStateGivesANanHandSoTheVesStops) {
  EXPECT_TRUE(std::isnan(gate_->arm(nullptr).hand.x()));
  auto stale = js(params_.joint_state_timeout_s);
  EXPECT_TRUE(std::isnan(gate_->arm(&stale).hand.x()));
  EXPECT_EQ(gate_->rejection().field, nullptr);  // stale is not a bad message
  q_.pop_back();
  auto short_one = js(0.0);
  EXPECT_TRUE(std::isnan(gate_->arm(&short_one).hand.x()));
  EXPECT_STREQ(gate_->rejection().field, "joint_states.position");
  EXPECT_STREQ(gate_->rejection().why, "wrong size");
  q_.push_back(std::numeric_limits<double>::quiet_NaN());
  auto nan_one = js(0.0);
  EXPECT_TRUE(std::isnan(gate_->arm(&nan_one).hand.x()));
  EXPECT_STREQ(gate_->rejection().why, "non-finite value");
}

TEST_F(BaseGate, TheScanIsInMillimetresWithTheMountAndFreshUntilItsTimeout) {
  auto s = scan(0.0);
  const base::Ranges& r = gate_->scan(&s);
  ASSERT_EQ(r.count, 181);
  EXPECT_FLOAT_EQ(r.ranges_mm[0], 2500.0f);
  EXPECT_TRUE(r.fresh);
  EXPECT_DOUBLE_EQ(r.mount[0], 100);
  EXPECT_NEAR(r.mount[2], M_PI / 2, 1e-15);
  auto old = scan(params_.ves.scan_timeout_s);
  EXPECT_FALSE(gate_->scan(&old).fresh);
  EXPECT_FALSE(gate_->scan(nullptr).fresh);
}

TEST_F(BaseGate, InfAndNanRangesPassAsREP117SaysButBadGeometryIsRejectedOncePerSample) {
  ranges_[3] = std::numeric_limits<float>::infinity();
  ranges_[4] = std::numeric_limits<float>::quiet_NaN();
  auto s = scan(0.0);
  const base::Ranges& r = gate_->scan(&s);
  EXPECT_TRUE(r.fresh);
  EXPECT_TRUE(std::isinf(r.ranges_mm[3]));
  EXPECT_TRUE(std::isnan(r.ranges_mm[4]));
  auto bad = scan(0.0, 2);
  bad.angle_increment_rad = 0;
  EXPECT_FALSE(gate_->scan(&bad).fresh);
  EXPECT_STREQ(gate_->rejection().field, "scan.angle_increment");
  EXPECT_FALSE(gate_->scan(&bad).fresh);
  EXPECT_EQ(gate_->rejection().field, nullptr);  // the same sample read again: counted once
  std::vector<float> many(base::BaseInputGate::kMaxRanges + 1, 1.0f);
  base::ScanSample huge{many.data(), many.size(), -M_PI / 2, M_PI / 180, 0.0, 3};
  EXPECT_FALSE(gate_->scan(&huge).fresh);
  EXPECT_STREQ(gate_->rejection().field, "scan.ranges");
}
}  // namespace

namespace {
using namespace phri;

base::OdometrySample odom(double t, double x_m, double y_m, double yaw, std::uint64_t seq, double age = 0,
                          double written_age = 0) {
  return {t, x_m, y_m, std::sin(yaw / 2), std::cos(yaw / 2), age, seq, written_age};
}

TEST_F(BaseGate, ThePlatformsVelocityFromTheLastTwoOdometrySamplesInItsOwnFrame) {
  base::PlatformVelocity v;
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));  // none yet
  gate_->odometry(odom(1.00, 1.0, 2.0, M_PI / 2, 1));
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));  // one is not a velocity
  gate_->odometry(odom(1.00, 1.0, 2.0, M_PI / 2, 1));  // the same sample read again
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));
  // Heading +y in the world at 100 mm/s while turning at 0.5 rad/s.
  gate_->odometry(odom(1.02, 1.0, 2.002, M_PI / 2 + 0.01, 2));
  ASSERT_TRUE(gate_->measuredVelocity(0.1, 0.1, v));
  EXPECT_NEAR(v.vx_mm_s, 100 * std::cos(0.01), 1e-6);
  EXPECT_NEAR(v.vy_mm_s, -100 * std::sin(0.01), 1e-6);
  EXPECT_NEAR(v.wz_rad_s, 0.5, 1e-9);
  gate_->odometry(odom(1.02, 1.0, 2.002, M_PI / 2 + 0.01, 2, /*age*/ 0.2));
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));  // stale
  gate_->odometry(odom(1.50, 1.0, 2.05, M_PI / 2 + 0.01, 3));
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));  // 0.48 s apart: an average over a stall
  gate_->odometry(odom(1.52, 1.0, 2.052, M_PI / 2 + 0.01, 4));
  gate_->odometry(odom(1.54, 1.0, 2.054, M_PI / 2 + 0.01, 5));
  EXPECT_TRUE(gate_->measuredVelocity(0.1, 0.1, v));
  // Resumed after a 0.5 s stall: the samples queued meanwhile arrive now, received fresh, written
  // when the platform still moved (its drives have braked since): no velocity from them.
  gate_->odometry(odom(1.56, 1.0, 2.056, M_PI / 2 + 0.01, 6, /*age*/ 0, /*written*/ 0.45));
  gate_->odometry(odom(1.58, 1.0, 2.058, M_PI / 2 + 0.01, 7, /*age*/ 0, /*written*/ 0.43));
  EXPECT_FALSE(gate_->measuredVelocity(0.1, 0.1, v));
}

TEST(VesResume, TheNextCommandRampsFromTheMeasuredVelocityNotFromTheLastCommand) {
  base::VesParams p;
  base::VesController ves(p);
  // The LWA with its wrist 60 mm further out than comfortable (L2 long): the platform moves forward.
  base::ArmPoints arm{kin::Vec3(284, -594, -103), kin::Vec3(645, -409, -213), kin::Vec3(708, -184, -258)};
  std::vector<float> free_space(682, std::numeric_limits<float>::infinity());
  base::Ranges scan{free_space.data(), 682, -0.5 * 239.77 * M_PI / 180, 239.77 / 681 * M_PI / 180, {}, true};
  const double dt = 0.02;
  double before = 0;
  for (int k = 0; k < 100; ++k) before = ves.step(arm, scan, dt).vx_mm_s;
  ASSERT_GT(std::abs(before), 3 * p.max_acceleration_mm_s2 * dt);  // it is moving
  ves.resumeFrom(0, 0, 0);  // the drives braked to rest meanwhile
  const base::BaseCommand& c = ves.step(arm, scan, dt);
  EXPECT_LE(std::abs(c.vx_mm_s), p.max_acceleration_mm_s2 * dt + 1e-9);
  EXPECT_LE(std::abs(c.wz_rad_s), p.max_yaw_acceleration_rad_s2 * dt + 1e-9);
  base::Ranges none;
  ves.resumeFrom(1e9, 5, -1e9);  // clamped to the VES's own limits; no lateral speed on a differential drive
  ves.resumeFrom(1e9, 5, -1e9);
  const base::BaseCommand& d = ves.step(arm, none, dt);
  EXPECT_LE(d.vx_mm_s, p.max_speed_mm_s);
  EXPECT_EQ(d.vy_mm_s, 0.0);
  EXPECT_GE(d.wz_rad_s, -p.max_yaw_rate_rad_s);
}
// The final stop (SIGTERM) of a moving platform: every step within the acceleration limits, the
// curvature and the decoupling twist's share kept, at rest within |v| / a_max.
TEST(VesBrake, TheFinalStopDeceleratesWithinTheLimitsOnItsArc) {
  base::VesParams p;
  base::VesController ves(p);
  const double dt = 0.02;
  ves.resumeFrom(300, 0, 0.3);  // within the VES's own limits (0.35 rad/s, 500 mm/s)
  double vx = 300, wz = 0.3;
  int steps = 0;
  for (; steps < 200; ++steps) {
    const base::BaseCommand& c = ves.brakeStep(dt);
    EXPECT_LE(vx - c.vx_mm_s, p.max_acceleration_mm_s2 * dt + 1e-9) << steps;
    EXPECT_LE(wz - c.wz_rad_s, p.max_yaw_acceleration_rad_s2 * dt + 1e-9) << steps;
    EXPECT_GE(c.vx_mm_s, 0.0);
    if (c.vx_mm_s > 0) {
      EXPECT_NEAR(c.wz_rad_s / c.vx_mm_s, 0.3 / 300, 1e-12) << steps;  // on its arc
    }
    vx = c.vx_mm_s, wz = c.wz_rad_s;
    if (vx == 0 && wz == 0) break;
  }
  // Limited by the larger of 300 / 600 and 0.3 / 1.0 s: 0.5 s, 25 steps of 12 mm/s (one more for rounding).
  EXPECT_GE(steps + 1, 25);
  EXPECT_LE(steps + 1, 26);
  EXPECT_EQ(ves.brakeStep(dt).vx_mm_s, 0.0);  // stays at rest
}
}  // namespace

namespace {
// The platform never moves without a live arm controller that follows its task: no status, an old
// one, or one saying it yielded, each mark the points as not following (the VES then holds).
TEST_F(BaseGate, TheArmsStatusMissingOldOrNotFollowingHoldsThePlatform) {
  EXPECT_FALSE(gate_->armStatus(nullptr).following);
  base::ArmStatusSample s{true, 0.05};
  EXPECT_TRUE(gate_->armStatus(&s).following);
  s.age_s = params_.arm_status_timeout_s + 0.01;
  EXPECT_FALSE(gate_->armStatus(&s).following);
  s = {false, 0.05};
  EXPECT_FALSE(gate_->armStatus(&s).following);
  s = {true, params_.arm_status_timeout_s};
  EXPECT_TRUE(gate_->armStatus(&s).following);
  EXPECT_FALSE(gate_->armStatus(&s).beyond_reach);
  s.beyond_reach = true;  // the person out-walks the arm: passed on while the status is fresh
  EXPECT_TRUE(gate_->armStatus(&s).beyond_reach);
  s.age_s = params_.arm_status_timeout_s + 0.01;
  EXPECT_FALSE(gate_->armStatus(&s).beyond_reach);
}

TEST_F(BaseGate, TheArmsStatusGivesTheSpeedThePersonLeadsAtZeroWhenOld) {
  EXPECT_TRUE(std::isnan(gate_->armStatus(nullptr).led_speed_mm_s));  // none yet: no stop detection
  base::ArmStatusSample s{true, 1, 0.05, false, 50};
  EXPECT_DOUBLE_EQ(gate_->armStatus(&s).led_speed_mm_s, 50);
  s.age_s = params_.arm_status_timeout_s + 0.01;  // old: nobody is known to command the hand
  EXPECT_EQ(gate_->armStatus(&s).led_speed_mm_s, 0.0);
  s.age_s = 0.05, s.led_speed_mm_s = std::numeric_limits<double>::infinity();
  EXPECT_EQ(gate_->armStatus(&s).led_speed_mm_s, 0.0);
  s.led_speed_mm_s = std::numeric_limits<double>::quiet_NaN();  // not in hand-velocity mode
  EXPECT_TRUE(std::isnan(gate_->armStatus(&s).led_speed_mm_s));
}

// An arm outside hand-velocity mode (a grasp's target tracking, a hold) is led by nobody: the VES
// brings the platform to rest (found live in the joint transportation: the platform turned 0.4 rad
// while the arm grasped the handle, and drove off after the release, the arm holding).
TEST_F(BaseGate, AnArmNotInHandVelocityModeIsNotLed) {
  base::ArmStatusSample s{true, 1, 0.05, false, 50};
  EXPECT_TRUE(gate_->armStatus(&s).led);
  s.led_speed_mm_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(gate_->armStatus(&s).led);
  s.led_speed_mm_s = 0;  // in hand-velocity mode with the hand still: led (the person-stop rule's case)
  EXPECT_TRUE(gate_->armStatus(&s).led);
  EXPECT_TRUE(gate_->armStatus(nullptr).led);  // no status: not following, the platform holds anyway
}
}  // namespace
