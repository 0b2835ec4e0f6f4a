// The robust pseudo-inverse: Moore-Penrose conditions away from singularities, bounded near them,
// and the nullspace projector.
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

TEST(PseudoInverse, MoorePenroseAwayFromSingularities) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  PinvWorkspace ws(7);
  std::mt19937 rng(11);
  int exact = 0;
  for (int t = 0; t < 1000; ++t) {
    forwardKinematics(model, data, randomQ(model, rng));
    computeJacobian(model, data);
    for (std::uint8_t mask : {std::uint8_t(kAll6), std::uint8_t(kLinear), std::uint8_t(kVx | kVy | kWz)}) {
      TaskJacobian J;
      selectRows(data.J, mask, J);
      PseudoInverse P;
      JointMatrix N;
      const PinvResult r = pseudoInverse(J, mask, model.pinv(), ws, P, N);
      if (r.damping > 0) continue;
      ++exact;
      const double s = J.norm() * P.norm();
      EXPECT_LT((J * P * J - J).norm() / J.norm(), 1e-9);
      EXPECT_LT((P * J * P - P).norm() / P.norm(), 1e-9);
      EXPECT_LT(((J * P).transpose() - J * P).norm(), 1e-9 * s);
      EXPECT_LT(((P * J).transpose() - P * J).norm(), 1e-9 * s);
      // Eq 3.52 where J J^T is well conditioned.
      const PseudoInverse thesis = J.transpose() * (J * J.transpose()).inverse();
      EXPECT_LT((thesis - P).norm() / P.norm(), 1e-8);
      // N projects onto the nullspace: J N = 0, N N = N, rank n - m.
      EXPECT_LT((J * N).norm() / J.norm(), 1e-9);
      EXPECT_LT((N * N - N).norm(), 1e-9);
      EXPECT_NEAR(N.trace(), 7 - J.rows(), 1e-9);
      // The full task on 7 joints: N = u u^T from the unit null vector (not I - J+ J), the same projector.
      EXPECT_EQ(ws.nullity_one, J.rows() == 6);
      if (ws.nullity_one) {
        EXPECT_NEAR(ws.null_vector.norm(), 1.0, 1e-12);
        EXPECT_LT((N - (JointMatrix::Identity(7, 7) - P * J)).norm(), 1e-9);
        EXPECT_LT((J * ws.null_vector).norm() / J.norm(), 1e-9);
      }
    }
  }
  EXPECT_GT(exact, 2500);
}

TEST(PseudoInverse, DampedAndBoundedAtASingularity) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model);
  PinvWorkspace ws(7);
  JointVector q(7);
  q << 0.3, 0.0, M_PI / 2, -1.0, 0.4, 0.7, 0.2;  // theta2 = 0, theta3 = 90 (Table 3.5, #2)
  forwardKinematics(model, data, q);
  computeJacobian(model, data);
  TaskJacobian J = data.J;
  PseudoInverse P;
  JointMatrix N;
  const PinvResult r = pseudoInverse(J, kAll6, model.pinv(), ws, P, N);
  EXPECT_LT(r.sigma_min, 1e-6);  // from eigenvalues of (W J)(W J)^T: ~sqrt(eps) resolution
  EXPECT_NEAR(r.damping, model.pinv().max_damping, 1e-9);
  // Damped least squares bounds each inverse singular value by 1 / (2 lambda): |J+ v| <= |W v| / (2 lambda).
  TaskVector v(6);
  v << 10, -20, 5, 0.1, -0.2, 0.3;  // mm/s, rad/s
  TaskVector wv = v;
  wv.head<3>() /= model.pinv().length_scale_mm;
  const JointVector qdot = P * v;
  EXPECT_TRUE(qdot.allFinite());
  EXPECT_LE(qdot.norm(), wv.norm() / (2 * model.pinv().max_damping) + 1e-12);
  // The damping grows continuously from 0 as sigma_min falls under the threshold.
  const PinvSettings s = model.pinv();
  double previous = -1;
  for (double eps : {0.5, 0.3, 0.2, 0.1, 0.05, 0.01}) {
    JointVector qe = q;
    qe[1] = eps;
    forwardKinematics(model, data, qe);
    computeJacobian(model, data);
    J = data.J;
    const PinvResult re = pseudoInverse(J, kAll6, s, ws, P, N);
    EXPECT_GE(re.damping, previous);
    previous = re.damping;
  }
}

TEST(PseudoInverse, ElevenJoints) {
  const ChainModel model = loadRobot("aros11");
  ChainData data(model);
  PinvWorkspace ws(11);
  std::mt19937 rng(8);
  int exact = 0;
  for (int t = 0; t < 200; ++t) {
    forwardKinematics(model, data, randomQ(model, rng));
    computeJacobian(model, data);
    TaskJacobian J = data.J;
    PseudoInverse P;
    JointMatrix N;
    const PinvResult r = pseudoInverse(J, kAll6, model.pinv(), ws, P, N);
    if (r.damping > 0) continue;
    ++exact;
    EXPECT_LT((J * P - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-9);
    EXPECT_NEAR(N.trace(), 5, 1e-9);
  }
  EXPECT_GT(exact, 150);
}
}  // namespace
