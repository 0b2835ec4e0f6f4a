// The arm process's joint-state gate as a plain class: stale, bad, braking and late samples.
#include "phri/arm_control/joint_state_gate.hpp"
#include "phri/core/rejections.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {
using namespace phri;

class Gate : public testing::Test {
 protected:
  Gate() : model_(kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml")),
           gate_(model_, dt_) {
    pos_.assign(7, 0.1);
    vel_.assign(7, 0.0);
    last_.setZero(7);
    recent_[0] = last_;
  }
  arm::JointSample sample(double received_s) {
    arm::JointSample s;
    s.position = pos_.data(), s.position_count = pos_.size();
    s.velocity = vel_.data(), s.velocity_count = vel_.size();
    s.received_s = received_s;
    return s;
  }
  const arm::GateDecision& tick(double now, const arm::JointSample* s, std::size_t recent = 1, double last_cmd = 0) {
    return gate_.tick(now, s, recent_, recent, last_, last_cmd);
  }
  const double dt_ = 0.01;
  kin::ChainModel model_;
  arm::JointStateGate gate_;
  std::vector<double> pos_, vel_;
  kin::JointVector last_;
  kin::JointVector recent_[1];
};

TEST_F(Gate, NoSampleIsStaleAndSaysSoOnce) {
  EXPECT_EQ(tick(1.0, nullptr).verdict, arm::GateVerdict::Stale);
  EXPECT_TRUE(gate_.stale());
  const auto& d = tick(1.01, nullptr);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Stale);
  EXPECT_FALSE(d.became_stale);
}

TEST_F(Gate, ASampleOlderThanThreePeriodsIsStale) {
  auto s = sample(1.0);
  EXPECT_EQ(tick(1.0 + 2.9 * dt_, &s).verdict, arm::GateVerdict::Use);
  const auto& d = tick(1.0 + 3.1 * dt_, &s);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Stale);
  EXPECT_TRUE(d.became_stale);
}

TEST_F(Gate, FreshAgainSaysHowLongTheTaskMissed) {
  EXPECT_EQ(tick(1.0, nullptr).verdict, arm::GateVerdict::Stale);
  auto s = sample(1.5);
  const auto& d = tick(1.5, &s, 1, /*last command at*/ 0.9);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Use);
  EXPECT_NEAR(d.resume_gap_s, 1.5 - 0.9 - dt_, 1e-12);
  EXPECT_LT(tick(1.51, &s).resume_gap_s, 0);  // once
}

TEST_F(Gate, TheFirstSampleBeforeAnyCommandResumesNothing) {
  EXPECT_EQ(tick(1.0, nullptr, 0).verdict, arm::GateVerdict::Stale);
  auto s = sample(1.5);
  const auto& d = tick(1.5, &s, /*no command sent yet*/ 0, 0.0);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Use);
  EXPECT_LT(d.resume_gap_s, 0);
}

TEST_F(Gate, ASampleIsMovedForwardByItsAgeWithTheLastCommand) {
  last_.setConstant(0.2);
  recent_[0] = last_;
  vel_.assign(7, 0.2);  // the drives follow it
  auto s = sample(1.0);
  const auto& d = tick(1.0 + 2.5 * dt_, &s);
  ASSERT_EQ(d.verdict, arm::GateVerdict::Use);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(d.q[i], 0.1 + 0.2 * 2.5 * dt_, 1e-12);
  // Within a period too: by its age (before, a sample up to a period old was used as it was).
  const auto& on_time = tick(1.0 + 0.5 * dt_, &s);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(on_time.q[i], 0.1 + 0.2 * 0.5 * dt_, 1e-12);
  const auto& fresh = tick(1.0, &s);
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(fresh.q[i], 0.1);
  // At most three periods (older is stale).
  const auto& old = tick(1.0 + 2.99 * dt_, &s);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(old.q[i], 0.1 + 0.2 * 2.99 * dt_, 1e-12);
}

TEST_F(Gate, BadSamplesAreRejectedOnceWithTheirReasonAndTheLastGoodOneHolds) {
  auto good = sample(1.0);
  ASSERT_EQ(tick(1.0, &good).verdict, arm::GateVerdict::Use);
  pos_[3] = std::numeric_limits<double>::quiet_NaN();
  auto bad = sample(1.01);
  const auto& d = tick(1.01, &bad);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Use);
  ASSERT_NE(d.rejected_field, nullptr);
  EXPECT_STREQ(d.rejected_field, "joint_states.position");
  EXPECT_STREQ(d.rejected_why, "non-finite value");
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(d.q[i], 0.1);  // held
  EXPECT_EQ(tick(1.015, &bad).rejected_field, nullptr);         // the same sample counts once
  EXPECT_EQ(tick(1.0 + 3.5 * dt_, &bad).verdict, arm::GateVerdict::BadAndStale);
}

TEST_F(Gate, EachKindOfBadPosition) {
  pos_.assign(6, 0.0);
  auto s = sample(1.0);
  EXPECT_STREQ(tick(1.0, &s).rejected_why, "wrong number of positions");
  pos_.assign(7, 0.0);
  pos_[0] = 13.0;
  s = sample(1.01);
  EXPECT_STREQ(tick(1.01, &s).rejected_why, "absurd value (beyond 4 pi rad)");
  EXPECT_EQ(tick(1.01, &s).verdict, arm::GateVerdict::BadAndStale);  // no good state yet
}

TEST_F(Gate, DrivesThatMatchNoRecentCommandAreBrakingAndTheCommandContinuesIt) {
  last_.setConstant(0.5);
  recent_[0] = last_;
  vel_.assign(7, 0.1);  // far from 0.5: they brake on their own
  auto s = sample(1.0);
  const double now = 1.0 + 0.4 * dt_;
  const auto& d = tick(now, &s);
  ASSERT_EQ(d.verdict, arm::GateVerdict::Braking);
  kin::JointVector measured(7);
  measured.setConstant(0.1);
  const kin::JointVector expected = arm::brakingContinuation(model_, measured, 0.4 * dt_ + dt_);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(d.command[i], expected[i], 1e-15);
}

TEST_F(Gate, ANonFiniteVelocityIsRejectedButThePositionIsUsed) {
  vel_[2] = std::numeric_limits<double>::infinity();
  auto s = sample(1.0);
  const auto& d = tick(1.0, &s);
  EXPECT_EQ(d.verdict, arm::GateVerdict::Use);
  EXPECT_STREQ(d.rejected_field, "joint_states.velocity");
}

TEST(RejectionCounter, LogsTheFirstNineThenEveryThousandthAndCountsAll) {
  RejectionCounter c;
  int logged = 0;
  for (int i = 0; i < 3000; ++i) logged += c.count() ? 1 : 0;
  EXPECT_EQ(c.total(), 3000u);
  EXPECT_EQ(logged, 9 + 3);  // 1..9, 1000, 2000, 3000
}
}  // namespace
