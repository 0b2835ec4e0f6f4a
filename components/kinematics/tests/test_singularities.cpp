// Table 3.5: every listed singularity makes sigma_min(J) vanish, whatever the other joints;
// random configurations do not.
#include "phri/kinematics/singularity.hpp"
#include "test_util.hpp"

#include <Eigen/SVD>
#include <gtest/gtest.h>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

double sigmaMin(const ChainModel& m, ChainData& d, const JointVector& q) {
  forwardKinematics(m, d, q);
  computeJacobian(m, d);
  Eigen::JacobiSVD<Jacobian> svd(d.J);
  return svd.singularValues()[5];
}

TEST(Singularities, Table35ConditionsAreSingular) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  ASSERT_EQ(model.singularities().size(), 6u);
  std::mt19937 rng(35);
  for (const auto& c : model.singularities()) {
    for (int t = 0; t < 200; ++t) {
      JointVector q = randomQ(model, rng);
      for (const auto& [joint, value] : c.joints) q[joint] = value;
      EXPECT_LT(sigmaMin(model, data, q), 1e-9) << c.name;
      const auto report = singularityReport(model, data, q, 1e-6);
      bool listed = false;
      for (const auto& n : report.near) listed = listed || n.name == c.name;
      EXPECT_TRUE(listed) << c.name;
    }
  }
}

TEST(Singularities, RandomConfigurationsAreNot) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  std::mt19937 rng(36);
  for (int t = 0; t < 1000; ++t) EXPECT_GT(sigmaMin(model, data, randomQ(model, rng)), 1e-9);
}

TEST(Singularities, ReportNamesTheNearestAndHowFar) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  JointVector q(7);
  q << 0.1, 0.02, M_PI / 2 - 0.01, -0.8, 0.3, 0.9, 0.0;
  const auto r = singularityReport(model, data, q, 5 * M_PI / 180);
  ASSERT_EQ(r.near.size(), 1u);
  EXPECT_EQ(r.near[0].name, "shoulder_theta2_0_theta3_90");
  EXPECT_NEAR(r.near[0].distance_rad, 0.02, 1e-12);
  EXPECT_GT(r.sigma_min, 0);
  EXPECT_EQ(r.distances.size(), 6u);
}
}  // namespace
