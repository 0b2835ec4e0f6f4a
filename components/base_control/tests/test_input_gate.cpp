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
