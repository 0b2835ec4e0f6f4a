// Manipulability mu = sqrt(det(J J^T)) (Eq 4.9) and the exact gradients of mu and log(mu) that the
// singularity avoidance follows (Eq 4.10-4.12, errata).
#include "phri/kinematics/kinematics.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <cmath>

namespace phri::kin {

namespace {
// grad_i = sum(W .* dJ/dq_i) for a 6 x N weight W, dJ/dq_i in closed form (revolute joints,
// Jacobi's identity):
//   j > i:  [z_i x Jv_j ; z_i x z_j]      j <= i:  [z_j x Jv_i ; 0]
// so grad_i = z_i . sum_{j>i} (Jv_j x Wv_j + z_j x Ww_j) + Jv_i . sum_{j<=i} (Wv_j x z_j):
// a suffix and a prefix sum, O(N) in all.
inline __attribute__((always_inline)) void traceGradient(const ChainModel& model, const ChainData& d,
                   const Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>& W, JointVector& grad) {
  const int n = model.nq();
  const int cols = std::min(n, model.keyFrames().hand);
  std::array<Vec3, kMaxJoints + 1> suffix;
  suffix[static_cast<std::size_t>(cols)].setZero();
  for (int j = cols - 1; j >= 0; --j) {
    const Vec3 zj = d.J.col(j).tail<3>(), jv = d.J.col(j).head<3>();
    suffix[static_cast<std::size_t>(j)] = suffix[static_cast<std::size_t>(j) + 1] +
                                          jv.cross(Vec3(W.col(j).head<3>())) + zj.cross(Vec3(W.col(j).tail<3>()));
  }
  Vec3 prefix = Vec3::Zero();
  for (int i = 0; i < cols; ++i) {
    const Vec3 zi = d.J.col(i).tail<3>(), jv = d.J.col(i).head<3>();
    prefix += Vec3(W.col(i).head<3>()).cross(zi);
    grad[i] = zi.dot(suffix[static_cast<std::size_t>(i) + 1]) + jv.dot(prefix);
  }
  for (int i = cols; i < n; ++i) grad[i] = 0;
}
}  // namespace

double manipulability(const ChainData& d, std::uint8_t mask) {
  TaskJacobian Js;
  selectRows(d.J, mask, Js);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> A = Js * Js.transpose();
  // sqrt(det A) = prod diag(L) of A = L L^T: better conditioned than an LU determinant.
  Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>> llt(A);
  if (llt.info() != Eigen::Success) return 0.0;
  double mu = 1;
  for (int i = 0; i < A.rows(); ++i) mu *= llt.matrixLLT()(i, i);
  return mu;
}

double manipulabilityGradient(const ChainModel& model, const ChainData& d, std::uint8_t mask, JointVector& grad) {
  const int n = model.nq();
  grad.setZero(n);
  TaskJacobian Js;
  selectRows(d.J, mask, Js);
  const int m = static_cast<int>(Js.rows());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> A = Js * Js.transpose();
  Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>> llt(A);
  if (llt.info() != Eigen::Success) return 0.0;
  double mu = 1;  // sqrt(det A) = prod diag(L)
  for (int i = 0; i < m; ++i) mu *= llt.matrixLLT()(i, i);
  // W = A^-1 Js (rows of the uncontrolled components zero), so tr(J+ dJ/dq_i) = sum(W .* dJ/dq_i).
  const TaskJacobian Ws = llt.solve(Js);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> W = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>::Zero(6, n);
  for (int row = 0, r = 0; row < 6; ++row)
    if (mask & (1u << row)) W.row(row) = Ws.row(r++);
  traceGradient(model, d, W, grad);
  grad *= mu;
  return mu;
}

PHRI_MULTIVERSION void logManipulabilityGradient(const ChainModel& model, const ChainData& d, const PinvWorkspace& ws,
                               std::uint8_t mask, const PinvSettings& settings, JointVector& grad) {
  const int n = model.nq();
  grad.setZero(n);
  // Y = W X, spread over the six rows: tr(J+ dJ) = sum(X .* (W dJ)) = sum((W X) .* dJ).
  const double w = 1.0 / settings.length_scale_mm;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> Y = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>::Zero(6, n);
  for (int row = 0, r = 0; row < 6; ++row)
    if (mask & (1u << row)) Y.row(row) = (row < 3 ? w : 1.0) * ws.X.row(r++);
  traceGradient(model, d, Y, grad);
}

}  // namespace phri::kin
