// Exact gradients (mu, E, W) against central differences, 1000 seeded configurations.
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;

double muAt(const ChainModel& m, ChainData& d, const JointVector& q, std::uint8_t mask) {
  forwardKinematics(m, d, q);
  computeJacobian(m, d);
  return manipulability(d, mask);
}

void checkMuGradient(const char* robot, std::uint8_t mask, int trials) {
  const ChainModel model = loadRobot(robot);
  ChainData data(model), probe(model);
  std::mt19937 rng(42);
  // Richardson-extrapolated central differences: O(h^4) truncation with a step large enough
  // that rounding in mu (~1e-16 * mu / h) stays far below the tolerance.
  const double h = 1e-3;
  int checked = 0;
  for (int t = 0; t < trials; ++t) {
    const JointVector q = randomQ(model, rng);
    forwardKinematics(model, data, q);
    computeJacobian(model, data);
    JointVector grad;
    const double mu = manipulabilityGradient(model, data, mask, grad);
    EXPECT_NEAR(mu, manipulability(data, mask), 1e-9 * mu);
    JointVector fd(model.nq());
    for (int i = 0; i < model.nq(); ++i) {
      auto central = [&](double step) {
        JointVector qp = q, qm = q;
        qp[i] += step;
        qm[i] -= step;
        return (muAt(model, probe, qp, mask) - muAt(model, probe, qm, mask)) / (2 * step);
      };
      fd[i] = (4 * central(h / 2) - central(h)) / 3;
    }
    // Relative to the gradient's size, with mu/rad as the floor near stationary points.
    const double scale = std::max(grad.norm(), 1e-3 * mu);
    EXPECT_LT((grad - fd).norm() / scale, 1e-6) << robot << " trial " << t << "\nexact " << grad.transpose()
                                                << "\nfd    " << fd.transpose();
    ++checked;
  }
  EXPECT_EQ(checked, trials);
}

TEST(Gradients, ManipulabilityFull6D) { checkMuGradient("aros", kAll6, 1000); }
TEST(Gradients, ManipulabilityLinearOnly) { checkMuGradient("aros", kLinear, 1000); }
TEST(Gradients, ManipulabilityMixedMask) { checkMuGradient("aros", kVx | kVy | kWz, 300); }
TEST(Gradients, ManipulabilityChain11) { checkMuGradient("aros11", kAll6, 300); }

void checkPointJacobians(const char* robot) {
  const ChainModel model = loadRobot(robot);
  ChainData data(model), probe(model);
  std::mt19937 rng(99);
  const double h = 1e-6;
  for (int t = 0; t < 1000; ++t) {
    const JointVector q = randomQ(model, rng);
    forwardKinematics(model, data, q);
    computeKeyPointJacobians(model, data);
    PointJacobian fdE(3, model.nq()), fdW(3, model.nq());
    for (int i = 0; i < model.nq(); ++i) {
      JointVector qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      forwardKinematics(model, probe, qp);
      const Vec3 ep = elbow(model, probe), wp = wrist(model, probe);
      forwardKinematics(model, probe, qm);
      fdE.col(i) = (ep - elbow(model, probe)) / (2 * h);
      fdW.col(i) = (wp - wrist(model, probe)) / (2 * h);
    }
    EXPECT_LT((data.J_elbow - fdE).norm() / data.J_elbow.norm(), 1e-6) << robot << " trial " << t;
    EXPECT_LT((data.J_wrist - fdW).norm() / data.J_wrist.norm(), 1e-6) << robot << " trial " << t;
  }
}

TEST(Gradients, ElbowAndWristJacobians) { checkPointJacobians("aros"); }
TEST(Gradients, ElbowAndWristJacobiansChain11) { checkPointJacobians("aros11"); }

TEST(Gradients, PointJacobianOfArbitraryLinkPoint) {
  // A point on the forearm (attached to frame 4) moves like the frame does.
  const ChainModel model = loadRobot("aros");
  ChainData data(model), probe(model);
  std::mt19937 rng(5);
  for (int t = 0; t < 200; ++t) {
    const JointVector q = randomQ(model, rng);
    forwardKinematics(model, data, q);
    const Vec3 local(10, 150, -20);
    const Vec3 point = data.p[4] + data.R[4] * local;
    PointJacobian J(3, 7), fd(3, 7);
    pointJacobian(model, data, 4, point, J);
    for (int i = 0; i < 7; ++i) {
      JointVector qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      forwardKinematics(model, probe, qp);
      const Vec3 a = probe.p[4] + probe.R[4] * local;
      forwardKinematics(model, probe, qm);
      fd.col(i) = (a - (probe.p[4] + probe.R[4] * local)) / 2e-6;
    }
    EXPECT_LT((J - fd).norm() / J.norm(), 1e-6);
  }
}
}  // namespace

namespace {
using namespace phri::kin;
using namespace phri::kin::testing;
// The gradient of log(mu) from the pseudo-inverse's factorisation, against central differences
// of log(manipulability()), for every task mask kind, away from singularities.
TEST(Gradients, LogManipulabilityFromPinv) {
  const ChainModel model = loadRobot("aros");
  ChainData data(model), probe(model);
  PinvWorkspace ws(7);
  std::mt19937 rng(77);
  int checked = 0;
  for (int t = 0; t < 600; ++t) {
    const JointVector q = randomQ(model, rng);
    const std::uint8_t mask = t % 3 == 0 ? std::uint8_t(kAll6) : t % 3 == 1 ? std::uint8_t(kLinear) : std::uint8_t(kVx | kVz | kWy);
    forwardKinematics(model, data, q);
    computeJacobian(model, data);
    TaskJacobian J;
    selectRows(data.J, mask, J);
    PseudoInverse P;
    JointMatrix N;
    if (pseudoInverse(J, mask, model.pinv(), ws, P, N).damping > 0) continue;
    JointVector g;
    logManipulabilityGradient(model, data, ws, mask, model.pinv(), g);
    JointVector fd(7);
    for (int i = 0; i < 7; ++i) {
      auto central = [&](double h) {
        JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        return (std::log(muAt(model, probe, qp, mask)) - std::log(muAt(model, probe, qm, mask))) / (2 * h);
      };
      fd[i] = (4 * central(5e-4) - central(1e-3)) / 3;
    }
    EXPECT_LT((g - fd).norm() / std::max(g.norm(), 1e-3), 1e-6) << "trial " << t;
    ++checked;
  }
  EXPECT_GT(checked, 400);
}
}  // namespace
