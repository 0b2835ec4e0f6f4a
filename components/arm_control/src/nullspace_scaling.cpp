// The avoidance behaviours in the task's nullspace, each scaled by Eq 4.7 / 4.11: its projected
// gradient's largest joint speed grows toward the behaviour's K (K_j3, K_s1, K_o3), never beyond.
#include "phri/arm_control/controller.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <cmath>

namespace phri::arm {

void ArmController::addScaledNullspace(const JointVector& gradient, double k_max, double k_rate, double sign) {
  // Queued: every behaviour's gradient is projected in one product (flushNullspace).
  G_.col(behaviours_) = gradient;
  gain_[behaviours_] = sign * k_max;
  inv_rate_[behaviours_] = 1.0 / k_rate;
  ++behaviours_;
}

template <int N>
PHRI_MULTIVERSION void ArmController::flushNullspace() {
  // N = 7 for the 7-DOF arm (every size fixed), Dynamic otherwise. The unused columns of the queue
  // are zero with zero gain.
  const int n = n_;
  const Eigen::Map<const Eigen::Matrix<double, N, N>> Np(N_.data(), n, n);
  const Eigen::Map<const Eigen::Matrix<double, N, kQueue>> G(G_.data(), n, kQueue);
  Eigen::Map<Eigen::Matrix<double, N, kQueue>> NG(NG_.data(), n, kQueue);
  if (ws_.nullity_one) {
    // N = u u^T (one redundant joint): N G = u (u^T G), a seventh of the products.
    const Eigen::Map<const Eigen::Matrix<double, N, 1>> u(ws_.null_vector.data(), n);
    const Eigen::Matrix<double, 1, kQueue> uG = u.transpose() * G;
    NG.noalias() = u * uG;
  } else {
    NG.noalias() = Np.lazyProduct(G);
  }
  // Eq 4.7 / 4.11: each projected gradient's largest speed m grows toward k_max, never beyond:
  // alpha = sign k_max (1 - e^(-m / k_rate)) / (m + epsilon), the exponentials in one packet.
  const Eigen::Array<double, 1, kQueue> m = NG.cwiseAbs().colwise().maxCoeff();
  Eigen::Array<double, 1, kQueue> e = (-(m * inv_rate_).min(40.0)).exp();
  e = (e < 4.3e-18).select(0.0, e);  // e^-40: the speed is k_max
  const Eigen::Matrix<double, kQueue, 1> alpha = (gain_ * (1.0 - e) / (m + params_.epsilon)).matrix().transpose();
  constexpr int kMax = N == Eigen::Dynamic ? kin::kMaxJoints : N;
  Eigen::Map<Eigen::Matrix<double, N, 1>> out(qdot_null_.data(), n);
  if (first_obstacle_ <= 0) {
    out.noalias() += NG * alpha;
    return;
  }
  // Obstacle avoidance has priority: a lower behaviour (joint limits, singularity) keeps only its
  // part that does not oppose the obstacles' combined motion, so equal caps never cancel it.
  const Eigen::Matrix<double, N, kQueue, 0, kMax, kQueue> C = NG * alpha.asDiagonal();
  const Eigen::Matrix<double, N, 1, 0, kMax, 1> o = C.rightCols(kQueue - first_obstacle_).rowwise().sum();
  const double oo = o.squaredNorm();
  out += o;
  for (int k = 0; k < first_obstacle_; ++k) {
    const double along = C.col(k).dot(o);
    if (along < 0 && oo > 0) out += C.col(k) - (along / oo) * o;
    else out += C.col(k);
  }
}

PHRI_MULTIVERSION void ArmController::flushNullspace() {
  if (behaviours_ == 0) return;
  for (int k = behaviours_; k < kQueue; ++k) G_.col(k).setZero(), gain_[k] = 0, inv_rate_[k] = 0;
  if (n_ == 7) flushNullspace<7>();
  else flushNullspace<Eigen::Dynamic>();
  behaviours_ = 0;
  first_obstacle_ = -1;
}

}  // namespace phri::arm
