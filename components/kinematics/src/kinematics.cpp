#include "phri/kinematics/kinematics.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>

namespace phri::kin {

int taskRows(std::uint8_t mask) {
  int n = 0;
  for (int i = 0; i < 6; ++i) n += (mask >> i) & 1;
  return n;
}

double wrapAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

void forwardKinematics(const ChainModel& model, ChainData& d, const JointVector& q) {
  const auto& cs = model.constants();
  const int n = model.nq();
  for (int i = 0; i < n; ++i) {
    const auto& c = cs[static_cast<std::size_t>(i)];
    const double th = q[i] + c.theta_offset;
    const double ct = std::cos(th), st = std::sin(th);
    const Mat3& Rp = d.R[static_cast<std::size_t>(i)];
    // RotX(alpha) * RotZ(theta), written out.
    Mat3 A;
    A << ct, -st, 0, c.ca * st, c.ca * ct, -c.sa, c.sa * st, c.sa * ct, c.ca;
    d.R[static_cast<std::size_t>(i) + 1].noalias() = Rp * A;
    d.p[static_cast<std::size_t>(i) + 1].noalias() = d.p[static_cast<std::size_t>(i)] + Rp * (c.pre_offset + c.z_offset);
  }
}

void computeJacobian(const ChainModel& model, ChainData& d) {
  const int hand_frame = model.keyFrames().hand;
  const Vec3& ph = d.p[static_cast<std::size_t>(hand_frame)];
  for (int j = 0; j < model.nq(); ++j) {
    if (j + 1 > hand_frame) {
      d.J.col(j).setZero();
      continue;
    }
    const auto k = static_cast<std::size_t>(j) + 1;
    const Vec3 z = d.R[k].col(2);
    d.J.col(j).head<3>() = z.cross(ph - d.p[k]);
    d.J.col(j).tail<3>() = z;
  }
}

void pointJacobian(const ChainModel& model, const ChainData& d, int frame, const Vec3& point, PointJacobian& out) {
  for (int j = 0; j < model.nq(); ++j) {
    // Joint j+1 rotates frame j+1 and everything after it.
    if (j + 1 > frame) {
      out.col(j).setZero();
      continue;
    }
    const auto k = static_cast<std::size_t>(j) + 1;
    out.col(j) = d.R[k].col(2).cross(point - d.p[k]);
  }
}

void computeKeyPointJacobians(const ChainModel& model, ChainData& d) {
  const auto& kf = model.keyFrames();
  pointJacobian(model, d, kf.elbow, d.p[static_cast<std::size_t>(kf.elbow)], d.J_elbow);
  pointJacobian(model, d, kf.wrist, d.p[static_cast<std::size_t>(kf.wrist)], d.J_wrist);
}

void selectRows(const Jacobian& J, std::uint8_t mask, TaskJacobian& out) {
  out.resize(taskRows(mask), J.cols());
  int r = 0;
  for (int i = 0; i < 6; ++i)
    if (mask & (1u << i)) out.row(r++) = J.row(i);
}

PinvWorkspace::PinvWorkspace(int nq)
    : WJ(6, nq), A(6, 6), X(6, nq), v(6), eig(6), ev(6), V(6, 6), WJtV(nq, 6) {
  v.setOnes();
}

namespace {
// The Cholesky fast path, with the task size M a compile-time constant so every loop over it
// unrolls (dynamic-size Eigen LLT and triangular solvers cost more than the math at M <= 6).
template <int M>
struct SmallCholesky {
  // The lower factor of A (into L, and 1 / L_jj into inv; false if A is not positive definite)
  // and whether A - shift I is positive definite too (its factor discarded), both in one loop so
  // that their sqrt and divide latencies overlap.
  static bool factorWithShiftTest(const PinvWorkspace::TaskSquare& A, double shift, double (&L)[6][6],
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
  static void solve(const double (&L)[6][6], const double (&inv)[6], double* x) {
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
  static void solveRight(const double (&L)[6][6], const double (&inv)[6], Mat& B) {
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
bool choleskyPinv(const PinvSettings& s, int linear_rows, PinvWorkspace& ws, PseudoInverse& J_pinv,
                  JointMatrix& nullspace, PinvResult& r) {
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
  r.log_mu = std::log(det_L);
  Ns.setIdentity();
  Ns.noalias() -= WJ.transpose().lazyProduct(X);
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

template <int M>
bool choleskyPinv(const PinvSettings& s, int linear_rows, PinvWorkspace& ws, PseudoInverse& J_pinv,
                  JointMatrix& nullspace, PinvResult& r) {
  // The 7-DOF arm gets every size fixed; other chains keep the joint count dynamic.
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
  r.log_mu = 0;
  for (int i = 0; i < m; ++i)
    r.log_mu += ev[i] > 0 ? 0.5 * std::log(ev[i]) : -std::numeric_limits<double>::infinity();
  // X = (damped) A^-1 W J = V diag(inv) WJtV^T; J+ = X^T W ; J+ J = WJtV diag(inv) WJtV^T.
  ws.X.noalias() = V * inv.asDiagonal() * ws.WJtV.transpose();
  J_pinv.noalias() = ws.X.transpose();
  J_pinv.leftCols(linear_rows) *= w;
  nullspace.setIdentity(n, n);
  nullspace.noalias() -= ws.WJtV * inv.asDiagonal() * ws.WJtV.transpose();
  return r;
}


namespace {
// grad_i = sum(W .* dJ/dq_i) for a 6 x N weight W, dJ/dq_i in closed form (revolute joints,
// Jacobi's identity):
//   j > i:  [z_i x Jv_j ; z_i x z_j]      j <= i:  [z_j x Jv_i ; 0]
// so grad_i = z_i . sum_{j>i} (Jv_j x Wv_j + z_j x Ww_j) + Jv_i . sum_{j<=i} (Wv_j x z_j):
// a suffix and a prefix sum, O(N) in all.
void traceGradient(const ChainModel& model, const ChainData& d,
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

void logManipulabilityGradient(const ChainModel& model, const ChainData& d, const PinvWorkspace& ws,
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

Vec3 rotationLog(const Mat3& R) {
  // Directly from R's skew part below 90 degrees, where it is well conditioned; Eigen's quaternion
  // route beyond.
  const Vec3 v = 0.5 * Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // sin(angle) axis
  const double c = 0.5 * (R.trace() - 1.0), s2 = v.squaredNorm();                   // cos(angle), sin^2
  if (c > 0.0) {
    if (s2 < 1e-12) return (1.0 + s2 / 6.0) * v;  // angle / sin(angle) to O(angle^4)
    const double s = std::sqrt(s2);
    return (std::atan2(s, c) / s) * v;
  }
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Mat3 rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R) {
  // Eq 3.11-3.19 with the names of the errata: pitch about y, yaw about z, roll about x.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(std::abs(R(2, 0)) - 1.0) < 1e-12) {
    const double yaw = 0;
    const double roll = R(2, 0) < 0 ? std::atan2(R(0, 1), R(1, 1)) : -std::atan2(R(0, 1), R(1, 1));
    return {roll, pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

const char* toString(IkStatus s) {
  switch (s) {
    case IkStatus::Ok: return "ok";
    case IkStatus::NotSrsChain: return "closed-form IK needs the S-R-S 7-DOF structure of Table 3.1";
    case IkStatus::Unreachable: return "pose unreachable: shoulder-wrist distance outside [|D3-D5|, D3+D5]";
    case IkStatus::WristOnVerticalThroughShoulder:
      return "wrist on the vertical through the shoulder: the arm angle psi is undefined";
    case IkStatus::ArmStretched: return "arm stretched (theta4 = 0): the elbow circle degenerates to a point";
    case IkStatus::BadInput: return "non-finite pose or psi";
  }
  return "unknown";
}

IkBranch branchOf(const JointVector& q) {
  return {q[1] > 0 ? 1 : -1, q[3] > 0 ? 1 : -1, q[5] > 0 ? 1 : -1};
}

namespace {
constexpr double kDegenerate = 1e-9;
// sqrt(D3^2 - L_SC^2) carries ~1e-5 mm of rounding at full stretch.
constexpr double kStretched = 1e-6;

struct ElbowCircle {
  Vec3 S, W, C, u, v;
  double radius = 0, cos_theta4 = 0;
};

IkStatus elbowCircle(const SrsLengths& L, const Vec3& S, const Vec3& W, ElbowCircle& c) {
  c.S = S;
  c.W = W;
  const Vec3 sw = W - S;
  const double lsw = sw.norm();
  const double d3 = L.d3_mm, d5 = L.d5_mm;
  const double tol = 1e-9 * (d3 + d5);
  if (lsw > d3 + d5 + tol || lsw < std::abs(d3 - d5) - tol || lsw < tol) return IkStatus::Unreachable;
  c.cos_theta4 = std::clamp((lsw * lsw - d3 * d3 - d5 * d5) / (2 * d3 * d5), -1.0, 1.0);  // Eq 3.22
  const double lsc = (d3 * d3 + lsw * lsw - d5 * d5) / (2 * lsw);                       // Eq 3.24
  c.C = S + sw * (lsc / lsw);                                                            // Eq 3.25 (errata)
  c.radius = std::sqrt(std::max(0.0, d3 * d3 - lsc * lsc));                              // Eq 3.26
  const Vec3 u = sw.cross(Vec3::UnitZ());                                                // Eq 3.27
  if (u.norm() < kDegenerate * lsw) return IkStatus::WristOnVerticalThroughShoulder;
  c.u = u.normalized();
  c.v = c.u.cross(sw).normalized();                                                      // Eq 3.28 (errata)
  return IkStatus::Ok;
}
}  // namespace

IkStatus inverseKinematics(const ChainModel& model, const Vec3& hand_mm, const Mat3& R7, double psi,
                           const IkBranch& branch, JointVector& q) {
  if (!model.srs()) return IkStatus::NotSrsChain;
  if (!hand_mm.allFinite() || !R7.allFinite() || !std::isfinite(psi)) return IkStatus::BadInput;
  const SrsLengths& L = *model.srs();
  const Vec3 S(0, -L.d1_mm, 0);
  const Vec3 W = hand_mm - L.d7_mm * R7.col(2);  // Eq 3.20
  ElbowCircle c;
  if (auto st = elbowCircle(L, S, W, c); st != IkStatus::Ok) return st;
  if (c.radius < kStretched * L.d3_mm) return IkStatus::ArmStretched;
  const double theta4 = branch.theta4 * std::acos(c.cos_theta4);
  const Vec3 E = c.C + c.radius * (c.u * std::cos(psi) - c.v * std::sin(psi));  // Eq 3.29
  // Frame 4 (Eq 3.30-3.32); the axis of joint 4 flips with the sign of theta4.
  Vec3 z4 = (W - E).cross(E - S).normalized();
  if (branch.theta4 > 0) z4 = -z4;
  const Vec3 y4 = (W - E).normalized();
  const Vec3 x4 = y4.cross(z4);
  Mat3 R04;
  R04.col(0) = x4;
  R04.col(1) = y4;
  R04.col(2) = z4;
  // 3R4 = RotX(90 deg) RotZ(theta4).
  const double c4 = std::cos(theta4), s4 = std::sin(theta4);
  Mat3 R34;
  R34 << c4, -s4, 0, 0, 0, -1, s4, c4, 0;
  const Mat3 R03 = R04 * R34.transpose();  // Eq 3.33
  q.resize(7);
  // Eq 3.35-3.39, with either sign of theta2.
  {
    const double r23 = R03(1, 2);
    const double s2 = branch.theta2 * std::sqrt(std::max(0.0, 1 - r23 * r23));
    q[1] = std::atan2(s2, -r23);
    if (std::abs(s2) > kDegenerate) {
      q[0] = std::atan2(-R03(2, 2) / s2, -R03(0, 2) / s2);
      q[2] = std::atan2(R03(1, 1) / s2, -R03(1, 0) / s2);
    } else {
      const double c2 = -r23 >= 0 ? 1.0 : -1.0;
      q[0] = 0;
      q[2] = std::atan2(R03(2, 0), c2 * R03(0, 0));
    }
  }
  q[3] = theta4;
  // Eq 3.40-3.46, with either sign of theta6.
  {
    const Mat3 R47 = R04.transpose() * R7;
    const double r23 = R47(1, 2);
    const double s6 = branch.theta6 * std::sqrt(std::max(0.0, 1 - r23 * r23));
    q[5] = std::atan2(s6, r23);
    if (std::abs(s6) > kDegenerate) {
      q[4] = std::atan2(R47(2, 2) / s6, -R47(0, 2) / s6);
      q[6] = std::atan2(-R47(1, 1) / s6, R47(1, 0) / s6);
    } else {
      const double c6 = r23 >= 0 ? 1.0 : -1.0;
      q[4] = 0;
      q[6] = std::atan2(-R47(2, 0), c6 * R47(0, 0));
    }
  }
  for (int i = 0; i < 7; ++i) q[i] = wrapAngle(q[i]);
  return q.allFinite() ? IkStatus::Ok : IkStatus::BadInput;
}

IkStatus armAngle(const ChainModel& model, const ChainData& d, double& psi) {
  if (!model.srs()) return IkStatus::NotSrsChain;
  const SrsLengths& L = *model.srs();
  ElbowCircle c;
  if (auto st = elbowCircle(L, shoulder(model, d), wrist(model, d), c); st != IkStatus::Ok) return st;
  if (c.radius < kStretched * L.d3_mm) return IkStatus::ArmStretched;
  const Vec3 e = elbow(model, d) - c.C;
  psi = std::atan2(-e.dot(c.v), e.dot(c.u));
  return IkStatus::Ok;
}

}  // namespace phri::kin
