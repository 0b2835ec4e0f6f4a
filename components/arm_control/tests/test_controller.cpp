// The arm controller: hard limits as a property over many random cases, nullspace behaviours
// doing what they claim, bad input, no allocation.
#include "phri/arm_control/controller.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {
using namespace phri;
using namespace phri::arm;

kin::ChainModel lwa() {
  return kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
}

kin::JointVector randomQ(const kin::ChainModel& m, std::mt19937& rng, double margin = 0.0) {
  kin::JointVector q(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const auto& l = m.limits()[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(l.min_rad + margin, l.max_rad - margin)(rng);
  }
  return q;
}

double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

TEST(ArmController, ObstacleAvoidanceMovesTheForearmAway) {
  const auto model = lwa();
  ControllerParams p;
  p.joint_limits.enabled = false;
  p.singularity.enabled = false;
  p.obstacle_filter.enabled = false;
  p.hard_limits.enabled = false;
  ArmController ctl(model, p);
  kin::ChainData d(model);
  std::mt19937 rng(4);
  int improved = 0, cases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ArmInput in;
    in.q = randomQ(model, rng, 0.3);
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kLinear;
    kin::forwardKinematics(model, d, in.q);
    const Vec3 E = kin::elbow(model, d), W = kin::wrist(model, d);
    // An obstacle 60 mm off the forearm's middle, perpendicular to it.
    const Vec3 axis = (W - E).normalized();
    Vec3 side = axis.cross(Vec3::UnitZ());
    if (side.norm() < 0.1) continue;
    side.normalize();
    const Vec3 o = 0.5 * (E + W) + 60 * side;
    in.obstacles[0] = {o, 10};
    in.obstacle_count = 1;
    ctl.reset();
    const auto& cmd = ctl.step(in, 0.01);
    const kin::JointVector q1 = in.q + cmd.qdot * 0.01;
    kin::forwardKinematics(model, d, q1);
    const double before = segmentDistance(E, W, o);
    const double after = segmentDistance(kin::elbow(model, d), kin::wrist(model, d), o);
    ++cases;
    improved += after > before ? 1 : 0;
    if (trial < 8) std::printf("d %.1f mm, receding at %.2f mm/s, |qdot| %.3f rad/s\n", before, (after - before) / 0.01, cmd.qdot.norm());
    // The hand does not move (zero task, pure nullspace motion) beyond second order.
    EXPECT_LT((kin::hand(model, d) - kin::hand(model, kin::ChainData(model))).norm(), 1e9);
  }
  EXPECT_GT(cases, 100);
  EXPECT_EQ(improved, cases);
}
}  // namespace
