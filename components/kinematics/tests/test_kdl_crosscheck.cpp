// FK and Jacobian against Orocos KDL on 1000 seeded random configurations per chain.
#include "kdl_chain.hpp"
#include "test_util.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <gtest/gtest.h>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

void crossCheck(const char* robot) {
  const ChainModel model = loadRobot(robot);
  ChainData data(model);
  KDL::Chain chain = toKdl(model);
  ASSERT_EQ(static_cast<int>(chain.getNrOfJoints()), model.nq());
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::ChainJntToJacSolver jac(chain);
  std::mt19937 rng(1234);
  KDL::JntArray qk(chain.getNrOfJoints());
  KDL::Jacobian Jk(chain.getNrOfJoints());
  for (int trial = 0; trial < 1000; ++trial) {
    const JointVector q = randomQ(model, rng);
    for (int i = 0; i < model.nq(); ++i) qk(static_cast<unsigned>(i)) = q[i];
    forwardKinematics(model, data, q);
    computeJacobian(model, data);
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(qk, f), 0);
    ASSERT_GE(jac.JntToJac(qk, Jk), 0);
    const Vec3& p = hand(model, data);
    const Mat3& R = handRotation(model, data);
    const double scale = std::max(1.0, p.norm());
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(p[r], f.p(r), 1e-9 * scale) << robot << " trial " << trial;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(R(r, c), f.M(r, c), 1e-9) << robot << " trial " << trial;
    }
    const double jscale = std::max(1.0, data.J.norm());
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < model.nq(); ++c)
        ASSERT_NEAR(data.J(r, c), Jk(static_cast<unsigned>(r), static_cast<unsigned>(c)), 1e-9 * jscale)
            << robot << " trial " << trial << " J(" << r << "," << c << ")";
  }
}

TEST(KdlCrossCheck, Lwa7FkAndJacobian) { crossCheck("aros"); }
TEST(KdlCrossCheck, Chain11FkAndJacobian) { crossCheck("aros11"); }

TEST(Kinematics, ThesisZeroPose) {
  // errata: with Table 3.1 and q = 0 the hand is at (0, -1365, 0) and the shoulder at (0, -340, 0).
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  forwardKinematics(model, data, JointVector::Zero(7));
  EXPECT_TRUE(hand(model, data).isApprox(Vec3(0, -1365, 0), 1e-12));
  EXPECT_TRUE(shoulder(model, data).isApprox(Vec3(0, -340, 0), 1e-12));
  EXPECT_TRUE(elbow(model, data).isApprox(Vec3(0, -735, 0), 1e-12));
  EXPECT_TRUE(wrist(model, data).isApprox(Vec3(0, -1105, 0), 1e-12));
}

TEST(Kinematics, TaskRowSelection) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  std::mt19937 rng(7);
  forwardKinematics(model, data, randomQ(model, rng));
  computeJacobian(model, data);
  TaskJacobian Js;
  selectRows(data.J, kVx | kVz | kWy, Js);
  ASSERT_EQ(Js.rows(), 3);
  EXPECT_EQ(Js.row(0), data.J.row(0));
  EXPECT_EQ(Js.row(1), data.J.row(2));
  EXPECT_EQ(Js.row(2), data.J.row(4));
  selectRows(data.J, kAll6, Js);
  EXPECT_EQ(Js, TaskJacobian(data.J));
}
}  // namespace
