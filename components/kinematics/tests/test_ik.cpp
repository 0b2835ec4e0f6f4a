// Closed-form IK with the arm angle: FK(IK(pose, psi)) = pose and psi(IK(pose, psi)) = psi.
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

TEST(InverseKinematics, RoundTripOnRandomReachablePoses) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model), check(model);
  std::mt19937 rng(2024);
  int solved = 0, skipped = 0;
  for (int t = 0; t < 2000; ++t) {
    const JointVector q0 = randomQ(model, rng);
    forwardKinematics(model, data, q0);
    double psi = 0;
    if (armAngle(model, data, psi) != IkStatus::Ok) { ++skipped; continue; }
    const Vec3 p = hand(model, data);
    const Mat3 R = handRotation(model, data);
    JointVector q;
    ASSERT_EQ(inverseKinematics(model, p, R, psi, branchOf(q0), q), IkStatus::Ok) << "trial " << t;
    forwardKinematics(model, check, q);
    EXPECT_LT((hand(model, check) - p).norm(), 1e-9 * p.norm()) << "trial " << t;
    EXPECT_LT((handRotation(model, check) - R).norm(), 1e-9) << "trial " << t;
    double psi2 = 0;
    ASSERT_EQ(armAngle(model, check, psi2), IkStatus::Ok);
    EXPECT_LT(std::abs(wrapAngle(psi2 - psi)), 1e-9) << "trial " << t;
    // Same branch, same pose, same psi: the very configuration (up to 2 pi).
    for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(wrapAngle(q[i] - q0[i])), 1e-7) << "trial " << t << " joint " << i;
    ++solved;
  }
  EXPECT_GE(solved, 1990);
  EXPECT_LE(skipped, 10);
}

TEST(InverseKinematics, EveryPsiOfAReachablePose) {
  const ChainModel model = loadRobot("aros");
  ChainData check(model);
  const Mat3 R = rotationFromRpy(0.3, -0.4, 1.1);
  const Vec3 p(300, -900, -200);
  for (int k = -17; k <= 18; ++k) {
    const double psi = k * M_PI / 18;
    for (int b = 0; b < 8; ++b) {
      const IkBranch br{b & 1 ? 1 : -1, b & 2 ? 1 : -1, b & 4 ? 1 : -1};
      JointVector q;
      ASSERT_EQ(inverseKinematics(model, p, R, psi, br, q), IkStatus::Ok);
      forwardKinematics(model, check, q);
      EXPECT_LT((hand(model, check) - p).norm(), 1e-9 * p.norm());
      EXPECT_LT((handRotation(model, check) - R).norm(), 1e-9);
      double psi2 = 0;
      ASSERT_EQ(armAngle(model, check, psi2), IkStatus::Ok);
      EXPECT_LT(std::abs(wrapAngle(psi2 - psi)), 1e-9);
      EXPECT_EQ(q[1] > 0 ? 1 : -1, br.theta2);
      EXPECT_EQ(q[3] > 0 ? 1 : -1, br.theta4);
    }
  }
}

TEST(InverseKinematics, ErrorsInsteadOfNaN) {
  const ChainModel model = loadRobot("aros");
  JointVector q;
  const Mat3 I = Mat3::Identity();
  // Too far: wrist beyond D3 + D5 from the shoulder.
  EXPECT_EQ(inverseKinematics(model, Vec3(2000, -340, 0), I, 0, {}, q), IkStatus::Unreachable);
  // Too close: the wrist on the shoulder.
  EXPECT_EQ(inverseKinematics(model, Vec3(0, -340, 260), I, 0, {}, q), IkStatus::Unreachable);
  // Wrist straight below the shoulder: psi undefined.
  EXPECT_EQ(inverseKinematics(model, Vec3(0, -340, -400 + 260), I, 0, {}, q),
            IkStatus::WristOnVerticalThroughShoulder);
  // Exactly stretched along y: the elbow circle is a point.
  EXPECT_EQ(inverseKinematics(model, Vec3(0, -1365, 0), rotationFromRpy(M_PI / 2, 0, 0), 0, {}, q),
            IkStatus::ArmStretched);
  EXPECT_EQ(inverseKinematics(model, Vec3(NAN, 0, 0), I, 0, {}, q), IkStatus::BadInput);
  EXPECT_EQ(inverseKinematics(model, Vec3(300, -900, 0), I, INFINITY, {}, q), IkStatus::BadInput);
  const ChainModel eleven = loadRobot("aros11");
  EXPECT_EQ(inverseKinematics(eleven, Vec3(300, -900, 0), I, 0, {}, q), IkStatus::NotSrsChain);
  EXPECT_STREQ(toString(IkStatus::Unreachable), "pose unreachable: shoulder-wrist distance outside [|D3-D5|, D3+D5]");
}

TEST(Orientation, RpyRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> a(-M_PI, M_PI), b(-M_PI / 2 + 1e-3, M_PI / 2 - 1e-3);
  for (int t = 0; t < 1000; ++t) {
    const double r = a(rng), p = b(rng), y = a(rng);
    const Vec3 rpy = rpyFromRotation(rotationFromRpy(r, p, y));
    EXPECT_NEAR(rpy[0], r, 1e-9);
    EXPECT_NEAR(rpy[1], p, 1e-9);
    EXPECT_NEAR(rpy[2], y, 1e-9);
  }
  // R = Rz(yaw) Ry(pitch) Rx(roll): roll acts first, about the fixed x axis.
  const Mat3 R = rotationFromRpy(M_PI / 2, 0, 0);
  EXPECT_TRUE((R * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-12));
}
}  // namespace
