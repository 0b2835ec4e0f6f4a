// phri-force-sensing's input handling as a plain class: which wrench samples reach the compensation
// and the admittance, and the bias re-zeroing.
#include "phri/force_sensing/input_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {
using namespace phri;

class WrenchGateTest : public testing::Test {
 protected:
  WrenchGateTest() : model_(kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml")) {
    params_.robot = "aros.yaml", params_.end_effector = "hand";
    params_.rate_hz = 100, params_.stale_periods = 3;
    gate_ = std::make_unique<force::WrenchGate>(model_, params_);
    q_.assign(7, 0.3);
  }
  force::JointPositions js(double age = 0) { return {q_.data(), q_.size(), age}; }
  force::WrenchSample sample(double fz, std::uint64_t seq, double age = 0) {
    force::WrenchSample w;
    w.wrench << 1, 2, fz, 0.1, 0.2, 0.3;
    w.age_s = age, w.sequence = seq;
    return w;
  }
  kin::ChainModel model_;
  force::ForceProcessParams params_;
  std::unique_ptr<force::WrenchGate> gate_;
  std::vector<double> q_;
};

TEST_F(WrenchGateTest, AFreshSampleWithAFreshJointStateIsUsedWithTheSensorsRotation) {
  auto w = sample(5, 1);
  auto j = js();
  EXPECT_TRUE(gate_->tick(&w, &j).fresh);
  kin::ChainData d(model_);
  kin::JointVector q(7);
  q.setConstant(0.3);
  kin::forwardKinematics(model_, d, q);
  EXPECT_NEAR((gate_->rotation() - kin::handRotation(model_, d)).norm(), 0, 1e-12);
}

TEST_F(WrenchGateTest, StaleWrenchOrStaleOrBadJointsGiveNoWrench) {
  auto j = js();
  auto old = sample(5, 1, 3.0 / params_.rate_hz);
  EXPECT_FALSE(gate_->tick(&old, &j).fresh);
  auto w = sample(5, 2);
  EXPECT_FALSE(gate_->tick(&w, nullptr).fresh);
  auto old_j = js(3.1 / params_.rate_hz);
  EXPECT_FALSE(gate_->tick(&w, &old_j).fresh);
  q_[2] = std::numeric_limits<double>::quiet_NaN();
  auto bad_j = js();
  const auto& d = gate_->tick(&w, &bad_j);
  EXPECT_FALSE(d.fresh);  // the sensor's rotation is unknown: its reading cannot be compensated
  EXPECT_STREQ(d.rejected_field, "joint_states.position");
  EXPECT_FALSE(gate_->tick(nullptr, nullptr).fresh);
}

TEST_F(WrenchGateTest, ANonFiniteSampleIsRejectedOnceAndNeverUsed) {
  auto j = js();
  auto w = sample(std::numeric_limits<double>::infinity(), 1);
  const auto& d = gate_->tick(&w, &j);
  EXPECT_FALSE(d.fresh);
  EXPECT_STREQ(d.rejected_field, "force/raw.wrench");
  EXPECT_STREQ(d.rejected_why, "non-finite value");
  EXPECT_FALSE(gate_->tick(&w, &j).fresh);
  EXPECT_EQ(gate_->decision().rejected_field, nullptr);  // the same sample again: once
}

TEST_F(WrenchGateTest, ASaturatedSampleIsExcludedAndCountedOnce) {
  auto j = js();
  auto w = sample(params_.range_force_n, 1);
  EXPECT_FALSE(gate_->tick(&w, &j).fresh);
  EXPECT_TRUE(gate_->decision().saturated);
  EXPECT_FALSE(gate_->tick(&w, &j).fresh);
  EXPECT_EQ(gate_->saturatedSamples(), 1u);
  auto ok = sample(params_.range_force_n - 1, 2);
  EXPECT_TRUE(gate_->tick(&ok, &j).fresh);
  EXPECT_FALSE(gate_->decision().saturated);
}

TEST_F(WrenchGateTest, ReZeroingAveragesTheNextNewGoodSamples) {
  auto j = js();
  gate_->requestZero(3);
  EXPECT_TRUE(gate_->zeroing());
  auto a = sample(1, 1), b = sample(2, 2), sat = sample(1e6, 3), c = sample(6, 4);
  EXPECT_FALSE(gate_->tick(&a, &j).zero_mean);
  EXPECT_FALSE(gate_->tick(&a, &j).zero_mean);  // the same sample is not counted twice
  EXPECT_FALSE(gate_->tick(&b, &j).zero_mean);
  EXPECT_FALSE(gate_->tick(&sat, &j).zero_mean);  // a saturated one is not averaged
  const auto& d = gate_->tick(&c, &j);
  ASSERT_TRUE(d.zero_mean);
  EXPECT_EQ(d.zero_samples, 3u);
  EXPECT_NEAR((*d.zero_mean)[2], 3.0, 1e-12);
  EXPECT_FALSE(gate_->zeroing());
}
// The admittance stiffens only on a fresh VES state that says phi1 or L2 is past its limit.
TEST(StiffenForLimits, OnlyAFreshStatePastTheLimits) {
  EXPECT_FALSE(force::stiffenForLimits(nullptr, 0.2));  // a fixed arm: no VES
  force::VesLimitsSample s{true, 0.1};
  EXPECT_TRUE(force::stiffenForLimits(&s, 0.2));
  s.age_s = 0.25;
  EXPECT_FALSE(force::stiffenForLimits(&s, 0.2));
  s = {false, 0.0};
  EXPECT_FALSE(force::stiffenForLimits(&s, 0.2));
}
}  // namespace
