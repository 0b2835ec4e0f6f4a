// The (damped) pseudo-inverse of the task Jacobian and its nullspace projector (Eq 3.53-3.55, 4.1):
// a Cholesky fast path away from singularities, an eigen-decomposition with damping near them.
#include "phri/kinematics/kinematics.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>

namespace phri::kin {

PinvWorkspace::PinvWorkspace(int nq)
    : WJ(6, nq), A(6, 6), X(6, nq), v(6), eig(6), ev(6), V(6, 6), WJtV(nq, 6), null_vector(nq) {
  v.setOnes();
  null_vector.setZero();
}

namespace {
// The Cholesky fast path, with the task size M a compile-time constant so every loop over it
// unrolls (dynamic-size Eigen LLT and triangular solvers cost more than the math at M <= 6).
template <int M>
struct SmallCholesky {
  // The lower factor of A (into L, and 1 / L_jj into inv; false if A is not positive definite)
  // and whether A - shift I is positive definite too (its factor discarded), both in one loop so
  // that their sqrt and divide latencies overlap.
  __attribute__((always_inline)) static bool factorWithShiftTest(const PinvWorkspace::TaskSquare& A, double shift, double (&L)[6][6],
                                  double (&inv)[6], bool& shifted_ok) {
    double Ls[6][6], inv_s[6];
    bool ok = true, ok_s = true;
    for (int j = 0; j < M; ++j) {
      double d = A(j, j), ds = A(j, j) - shift;
      for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k], ds -= Ls[j][k] * Ls[j][k];
      ok = ok && d > 0, ok_s = ok_s && ds > 0;
      if (!ok) break;
      if (!ok_s) ds = 1.0;  // keep the loop finite; the answer is already no
      const double r = 1.0 / d, rs = 1.0 / ds;  // 1 / sqrt(d) = sqrt(d) / d, beside the sqrt
      L[j][j] = std::sqrt(d), Ls[j][j] = std::sqrt(ds);
      inv[j] = L[j][j] * r, inv_s[j] = Ls[j][j] * rs;
      for (int i = j + 1; i < M; ++i) {
        double v = A(i, j), vs = A(i, j);
        for (int k = 0; k < j; ++k) v -= L[i][k] * L[j][k], vs -= Ls[i][k] * Ls[j][k];
        L[i][j] = v * inv[j], Ls[i][j] = vs * inv_s[j];
      }
    }
    shifted_ok = ok_s;
    return ok;
  }
  // Solves L L^T x = b in place.
  __attribute__((always_inline)) static void solve(const double (&L)[6][6], const double (&inv)[6], double* x) {
    for (int i = 0; i < M; ++i) {
      for (int k = 0; k < i; ++k) x[i] -= L[i][k] * x[k];
      x[i] *= inv[i];
    }
    for (int i = M - 1; i >= 0; --i) {
      for (int k = i + 1; k < M; ++k) x[i] -= L[k][i] * x[k];
      x[i] *= inv[i];
    }
  }
  // Solves X L L^T = B in place for the n x M matrix B (all n right-hand sides at once, by column).
  template <typename Mat>
  __attribute__((always_inline)) static void solveRight(const double (&L)[6][6], const double (&inv)[6], Mat& B) {
    for (int i = 0; i < M; ++i) {
      for (int k = 0; k < i; ++k) B.col(i) -= L[i][k] * B.col(k);
      B.col(i) *= inv[i];
    }
    for (int i = M - 1; i >= 0; --i) {
      for (int k = i + 1; k < M; ++k) B.col(i) -= L[k][i] * B.col(k);
      B.col(i) *= inv[i];
    }
  }
};

// The fast path for a task of M rows and N joints (N may be Eigen::Dynamic); false when
// sigma_min < threshold (the caller damps).
template <int M, int N>
inline __attribute__((always_inline)) bool choleskyPinv(const PinvSettings& s, int linear_rows, PinvWorkspace& ws,
                                                        PseudoInverse& J_pinv, JointMatrix& nullspace, PinvResult& r) {
  using C = SmallCholesky<M>;
  const double t2 = s.sigma_threshold * s.sigma_threshold;
  const int n = static_cast<int>(ws.WJ.cols());
  // Views of the same storage with the sizes known at compile time (dynamic-size storage is packed).
  const Eigen::Map<const Eigen::Matrix<double, M, N>> WJ(ws.WJ.data(), M, n);
  ws.A.resize(M, M);
  Eigen::Map<Eigen::Matrix<double, M, M>>(ws.A.data()).noalias() = WJ.lazyProduct(WJ.transpose());
  // sigma_min >= threshold exactly when A - threshold^2 I is positive definite: its Cholesky runs
  // beside A's own.
  bool above_threshold = false;
  if (!C::factorWithShiftTest(ws.A, t2, ws.L, ws.L_inv, above_threshold) || !above_threshold) return false;
  J_pinv.resize(n, M);
  ws.X.resize(M, n);
  nullspace.resize(n, n);
  Eigen::Map<Eigen::Matrix<double, N, M>> P(J_pinv.data(), n, M);
  Eigen::Map<Eigen::Matrix<double, M, N>> X(ws.X.data(), M, n);
  Eigen::Map<Eigen::Matrix<double, N, N>> Ns(nullspace.data(), n, n);
  // J+ = (W J)^T A^-1 W: the transpose of X = A^-1 (W J), solved for all joints at once.
  P = WJ.transpose();
  C::solveRight(ws.L, ws.L_inv, P);
  X = P.transpose();
  double det_L = 1;  // sqrt(det A) = prod L_ii, within range here (sigma_min >= threshold)
  for (int i = 0; i < M; ++i) det_L *= ws.L[i][i];
  r.mu = det_L;
  if (M + 1 == n) {
    // Rank one: N = I - (W J)^T X = u u^T with u the unit null vector. N's column j is u u_j, and
    // its largest diagonal entry u_j^2 >= 1/n keeps the division well conditioned.
    int j = 0;
    double best = -1;
    for (int c = 0; c < n; ++c) {
      const double d = 1.0 - WJ.col(c).dot(X.col(c));
      if (d > best) best = d, j = c;
    }
    Eigen::Map<Eigen::Matrix<double, N, 1>> u(ws.null_vector.data(), n);
    u.noalias() = -(WJ.transpose() * X.col(j));
    u[j] += 1.0;
    u *= 1.0 / std::sqrt(u[j]);
    Ns.noalias() = u * u.transpose();
    ws.nullity_one = true;
  } else {
    Ns.setIdentity();
    Ns.noalias() -= WJ.transpose().lazyProduct(X);
  }
  P.leftCols(linear_rows) *= 1.0 / s.length_scale_mm;
  if (s.report_sigma_min) {
    // sigma_min for the report: one step of inverse iteration, warm-started from the last call
    // (the loop changes slowly); an upper bound that converges, never below the threshold here.
    if (ws.v.size() != M || !(ws.v.norm() > 0)) ws.v.setOnes(M);
    C::solve(ws.L, ws.L_inv, ws.v.data());
    ws.v.normalize();
    r.sigma_min = std::max(s.sigma_threshold, std::sqrt(std::max(0.0, ws.v.dot(ws.A * ws.v))));
  } else {
    r.sigma_min = s.sigma_threshold;  // a lower bound: the fast path proved sigma_min >= threshold
  }
  r.sigma_max = std::sqrt(ws.A.diagonal().maxCoeff());  // within sqrt(m) of the true one
  r.rank = M;
  return true;
}

// The arm's full 6D task on its 7 joints, the loop's common case: a second copy for AVX2 and FMA.
PHRI_MULTIVERSION bool choleskyPinv6x7(const PinvSettings& s, int linear_rows, PinvWorkspace& ws, PseudoInverse& J_pinv,
                                       JointMatrix& nullspace, PinvResult& r) {
  return choleskyPinv<6, 7>(s, linear_rows, ws, J_pinv, nullspace, r);
}

template <int M>
bool choleskyPinv(const PinvSettings& s, int linear_rows, PinvWorkspace& ws, PseudoInverse& J_pinv,
                  JointMatrix& nullspace, PinvResult& r) {
  // The 7-DOF arm gets every size fixed; other chains keep the joint count dynamic.
  if (M == 6 && ws.WJ.cols() == 7) return choleskyPinv6x7(s, linear_rows, ws, J_pinv, nullspace, r);
  return ws.WJ.cols() == 7 ? choleskyPinv<M, 7>(s, linear_rows, ws, J_pinv, nullspace, r)
                           : choleskyPinv<M, Eigen::Dynamic>(s, linear_rows, ws, J_pinv, nullspace, r);
}

bool choleskyPinv(int m, const PinvSettings& s, int linear_rows, PinvWorkspace& ws, PseudoInverse& J_pinv,
                  JointMatrix& nullspace, PinvResult& r) {
  switch (m) {
    case 1: return choleskyPinv<1>(s, linear_rows, ws, J_pinv, nullspace, r);
    case 2: return choleskyPinv<2>(s, linear_rows, ws, J_pinv, nullspace, r);
    case 3: return choleskyPinv<3>(s, linear_rows, ws, J_pinv, nullspace, r);
    case 4: return choleskyPinv<4>(s, linear_rows, ws, J_pinv, nullspace, r);
    case 5: return choleskyPinv<5>(s, linear_rows, ws, J_pinv, nullspace, r);
    case 6: return choleskyPinv<6>(s, linear_rows, ws, J_pinv, nullspace, r);
    default: return false;
  }
}
}  // namespace

PinvResult pseudoInverse(const TaskJacobian& J, std::uint8_t mask, const PinvSettings& s, PinvWorkspace& ws,
                         PseudoInverse& J_pinv, JointMatrix& nullspace) {
  const int m = static_cast<int>(J.rows());
  const int n = static_cast<int>(J.cols());
  const int linear_rows = taskRows(mask & kLinear);
  const double w = 1.0 / s.length_scale_mm;
  // Eigen-decomposition of A = (W J)(W J)^T = V diag(s^2) V^T (m x m, m <= 6): much cheaper than an
  // SVD of the m x n matrix, and exact enough since W makes A's entries comparable. Then
  //   J+ = (W J)^T V diag(1/(s^2 + l^2)) V^T W   and   J+ J = (W J)^T V diag(1/(s^2 + l^2)) V^T (W J),
  // which never divides by a singular value, so it stays bounded at a singularity.
  ws.WJ = J;
  ws.WJ.topRows(linear_rows) *= w;
  ws.nullity_one = false;
  PinvResult r;
  if (m == 0) {
    J_pinv.setZero(n, 0);
    nullspace.setIdentity(n, n);
    return r;
  }
  // Fast path, exact: while sigma_min >= threshold, J+ is the plain Moore-Penrose inverse, from A's
  // Cholesky factor. It leaves A = (W J)(W J)^T in ws.A either way.
  if (choleskyPinv(m, s, linear_rows, ws, J_pinv, nullspace, r)) return r;
  // The full 6D task takes a fixed-size solver (several times faster than the dynamic one).
  if (m == 6) {
    ws.eig6.compute(Eigen::Matrix<double, 6, 6>(ws.A), Eigen::ComputeEigenvectors);
    ws.ev = ws.eig6.eigenvalues();
    ws.V = ws.eig6.eigenvectors();
  } else {
    ws.eig.compute(ws.A, Eigen::ComputeEigenvectors);
    ws.ev = ws.eig.eigenvalues();
    ws.V = ws.eig.eigenvectors();
  }
  const auto& ev = ws.ev;  // ascending
  const auto& V = ws.V;
  r.sigma_max = std::sqrt(std::max(0.0, ev[m - 1]));
  r.sigma_min = std::sqrt(std::max(0.0, ev[0]));
  for (int i = 0; i < m; ++i) r.rank += ev[i] > 1e-12 * ev[m - 1] ? 1 : 0;
  double lambda2 = 0;
  if (r.sigma_min < s.sigma_threshold) {
    const double ratio = r.sigma_min / s.sigma_threshold;
    lambda2 = (1.0 - ratio * ratio) * s.max_damping * s.max_damping;
  }
  r.damping = std::sqrt(lambda2);
  ws.WJtV.noalias() = ws.WJ.transpose() * V;  // n x m
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> inv(m);
  for (int i = 0; i < m; ++i) {
    const double denom = std::max(0.0, ev[i]) + lambda2;
    // Undamped and exactly singular: no inverse along that direction.
    inv[i] = denom > 1e-12 * std::max(ev[m - 1], 1e-300) ? 1.0 / denom : 0.0;
  }
  double log_mu = 0;  // summed as logs: a product of m eigenvalues may leave the double range
  for (int i = 0; i < m; ++i)
    log_mu += ev[i] > 0 ? 0.5 * std::log(ev[i]) : -std::numeric_limits<double>::infinity();
  r.mu = std::exp(log_mu);
  // X = (damped) A^-1 W J = V diag(inv) WJtV^T; J+ = X^T W ; J+ J = WJtV diag(inv) WJtV^T.
  ws.X.noalias() = V * inv.asDiagonal() * ws.WJtV.transpose();
  J_pinv.noalias() = ws.X.transpose();
  J_pinv.leftCols(linear_rows) *= w;
  nullspace.setIdentity(n, n);
  nullspace.noalias() -= ws.WJtV * inv.asDiagonal() * ws.WJtV.transpose();
  return r;
}

}  // namespace phri::kin
