#include "phri/arm_control/nearest_feasible_point.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace phri::arm {

const char* toString(NearestPointResult r) {
  switch (r) {
    case NearestPointResult::Solved: return "solved";
    case NearestPointResult::Infeasible: return "infeasible";
    case NearestPointResult::IterationLimit: return "iteration_limit";
  }
  return "unknown";
}

namespace {
// a^T b over L >= 1 entries in the order of Eigen's dynamic-size reduction on two-lane packets
// (two packet accumulators over blocks of four, a last packet, the lanes' sum, the odd tail).
inline double eigenDot(const double* a, const double* b, int L) {
  const int aligned = L / 2 * 2, aligned2 = L / 4 * 4;
  if (aligned == 0) return a[0] * b[0];
  double p0 = a[0] * b[0], q0 = a[1] * b[1];
  if (aligned > 2) {
    double p1 = a[2] * b[2], q1 = a[3] * b[3];
    for (int i = 4; i < aligned2; i += 4) {
      p0 += a[i] * b[i], q0 += a[i + 1] * b[i + 1];
      p1 += a[i + 2] * b[i + 2], q1 += a[i + 3] * b[i + 3];
    }
    p0 += p1, q0 += q1;
    if (aligned > aligned2) p0 += a[aligned2] * b[aligned2], q0 += a[aligned2 + 1] * b[aligned2 + 1];
  }
  double r = p0 + q0;
  for (int i = aligned; i < L; ++i) r += a[i] * b[i];
  return r;
}
}  // namespace

void smallCholeskySolve(const kin::JointMatrix& M, int k, const double* b, double* x) {
  double L[7][7];  // by column: L[j][i] is row i, column j (Eigen's column-major factor)
  for (int j = 0; j < k; ++j)
    for (int i = j; i < k; ++i) L[j][i] = M(i, j);
  // llt_inplace::unblocked: stops at the first pivot <= 0, leaving the rest as it was.
  for (int c = 0; c < k; ++c) {
    double d = L[c][c];
    if (c > 0) {
      double s = L[0][c] * L[0][c];  // the row's squared norm, in order (a strided row)
      for (int j = 1; j < c; ++j) s += L[j][c] * L[j][c];
      d -= s;
    }
    if (d <= 0) break;
    L[c][c] = d = std::sqrt(d);
    if (c > 0)
      for (int i = c + 1; i < k; ++i) {  // A21 -= A20 A10^T (a column-major gemv: each sum in order from 0)
        double acc = 0;
        for (int j = 0; j < c; ++j) acc += L[j][i] * L[j][c];
        L[c][i] = L[c][i] + acc * -1.0;
      }
    for (int i = c + 1; i < k; ++i) L[c][i] /= d;
  }
  for (int i = 0; i < k; ++i) x[i] = b[i];
  // L y = b (column-major, one panel): a zero entry neither divides nor updates.
  for (int i = 0; i < k; ++i) {
    if (x[i] == 0) continue;
    x[i] /= L[i][i];
    for (int t = i + 1; t < k; ++t) x[t] -= x[i] * L[i][t];
  }
  // L^T x = y (row-major view, one panel): each row's dot product with what is solved below it.
  for (int m = 0; m < k; ++m) {
    const int i = k - 1 - m;
    if (m > 0) x[i] -= eigenDot(&L[i][i + 1], &x[i + 1], m);
    if (x[i] != 0) x[i] /= L[i][i];
  }
}

NearestPointWorkspace::NearestPointWorkspace(int n)
    : u(n), r(n), rhs(n), M(n, n), z(n), llt(n) {}

namespace {
static_assert(NearestPointProblem::kMaxRows <= 64, "the active rows are a 64-bit mask");
// The helpers are inlined into nearestFeasiblePoint's copies (AVX2 and FMA where the CPU has them).

// The most violated row not active: its index (-1: none above tol) and its violation.
template <int N>
__attribute__((always_inline)) inline int mostViolated(const NearestPointProblem& p, const kin::JointVector& x, std::uint64_t active, double tol, double& worst) {
  worst = tol;
  int row = -1;
  const auto gx = [&](int i) { return N == 7 ? dot7(&p.G(i, 0), x.data()) : p.G.row(i).dot(x.transpose()); };
  const auto consider = [&](int i, double s) {  // without a branch: which row wins is unpredictable
    const bool better = (s > worst) & !(active >> i & 1u);
    worst = better ? s : worst, row = better ? i : row;
  };
  // A last row without its pair is scanned alone.
  const int pairs = std::max(0, std::min(p.pairs_from, p.rows));
  const int singles_end = p.rows - (p.rows - pairs) % 2;
  for (int i = 0; i < pairs; ++i) consider(i, gx(i) - p.h[i]);
  // A pair (g, -g): -g x is -(g x) exactly (rounding is symmetric in sign).
  for (int i = pairs; i < singles_end; i += 2) {
    const double g = gx(i);
    consider(i, g - p.h[i]);
    consider(i + 1, -g - p.h[i + 1]);
  }
  if (singles_end < p.rows) consider(p.rows - 1, gx(p.rows - 1) - p.h[p.rows - 1]);
  return row;
}

// a^T b over the n unknowns (dot7 for the arm's 7: the same number).
__attribute__((always_inline)) inline double dotN(const double* a, const double* b, int n) {
  if (n == 7) return dot7(a, b);
  using V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 1>>;
  return V(a, n).dot(V(b, n));
}

// The active rows' Gram matrix's Cholesky factor, kept as rows join (one new row: O(k^2)) and
// refactored from a dropped row on; false where a pivot is not positive (the caller then solves
// as Eigen's LLT would, with the factor as far as it got).
__attribute__((always_inline)) inline bool factorActive(NearestPointWorkspace& ws) {
  const int k = ws.active_count;
  auto& L = ws.L;  // by column: L[j][i] is row i, column j
  for (int i = ws.factored; i < k; ++i) {
    for (int c = 0; c < i; ++c) {
      double acc = ws.M(i, c);
      for (int j = 0; j < c; ++j) acc -= L[j][i] * L[j][c];
      L[c][i] = acc * ws.L_inv[c];
    }
    double d = ws.M(i, i);
    for (int j = 0; j < i; ++j) d -= L[j][i] * L[j][i];
    if (!(d > 0)) {
      ws.factored = i;
      return false;
    }
    L[i][i] = std::sqrt(d);
    ws.L_inv[i] = 1.0 / L[i][i];
    ws.factored = i + 1;
  }
  return true;
}

// x = M^-1 b with the kept factor: L y = b, L^T x = y.
__attribute__((always_inline)) inline void solveFactored(const NearestPointWorkspace& ws, const double* b, double* x) {
  const int k = ws.active_count;
  const auto& L = ws.L;
  for (int i = 0; i < k; ++i) {
    double v = b[i];
    for (int j = 0; j < i; ++j) v -= L[j][i] * x[j];
    x[i] = v * ws.L_inv[i];
  }
  for (int i = k - 1; i >= 0; --i) {
    double v = x[i];
    for (int j = i + 1; j < k; ++j) v -= L[i][j] * x[j];
    x[i] = v * ws.L_inv[i];
  }
}

// r = M^-1 G_A g_p and z = g_p - G_A^T r for the active set (z: g_p's part in the active rows' nullspace).
// M, the active rows' Gram matrix, is kept as rows join and leave (its entries are the same dot products).
__attribute__((always_inline)) inline void directions(const NearestPointProblem& p, int row, NearestPointWorkspace& ws) {
  const int k = ws.active_count;
  const auto g = p.G.row(row).transpose();
  ws.z = g;
  if (k == 0) return;
  ws.rhs.resize(k);
  const int n = static_cast<int>(p.G.cols());
  for (int i = 0; i < k; ++i) ws.rhs[i] = dotN(&p.G(ws.active[static_cast<std::size_t>(i)], 0), &p.G(row, 0), n);
  ws.r.resize(k);
  if (k <= 7 && factorActive(ws)) {
    solveFactored(ws, ws.rhs.data(), ws.r.data());
  } else if (k <= 7) {
    smallCholeskySolve(ws.M, k, ws.rhs.data(), ws.r.data());
  } else {
    ws.llt.compute(ws.M.topLeftCorner(k, k));
    ws.r = ws.llt.solve(ws.rhs);
  }
  for (int i = 0; i < k; ++i) ws.z -= ws.r[i] * p.G.row(ws.active[static_cast<std::size_t>(i)]).transpose();
}

// Row `row` joins the active set at its end: its row and column of M.
__attribute__((always_inline)) inline void join(const NearestPointProblem& p, int row, double u, NearestPointWorkspace& ws) {
  const int k = ws.active_count;
  const int n = static_cast<int>(p.G.cols());
  for (int j = 0; j < k; ++j) ws.M(k, j) = ws.M(j, k) = dotN(&p.G(row, 0), &p.G(ws.active[static_cast<std::size_t>(j)], 0), n);
  ws.M(k, k) = dotN(&p.G(row, 0), &p.G(row, 0), n);
  ws.active[static_cast<std::size_t>(k)] = row;
  ws.u[k] = u;
  ++ws.active_count;
}

__attribute__((always_inline)) inline void drop(NearestPointWorkspace& ws, int at) {
  const int k = ws.active_count;
  for (int i = at; i + 1 < k; ++i) {
    ws.active[static_cast<std::size_t>(i)] = ws.active[static_cast<std::size_t>(i + 1)];
    ws.u[i] = ws.u[i + 1];
  }
  // M without row and column `at`, the rest in order.
  for (int i = 0, ri = 0; i < k; ++i) {
    if (i == at) continue;
    for (int j = 0, rj = 0; j < k; ++j) {
      if (j == at) continue;
      ws.M(ri, rj++) = ws.M(i, j);
    }
    ++ri;
  }
  --ws.active_count;
  ws.factored = std::min(ws.factored, at);  // the rows before `at` keep their factor
}
}  // namespace

PHRI_MULTIVERSION NearestPointResult nearestFeasiblePoint(const NearestPointProblem& p, const kin::JointVector& x0, kin::JointVector& x,
                                        NearestPointWorkspace& ws, double tol) {
  const int n = static_cast<int>(x0.size());
  x = x0;
  ws.active_count = 0;
  ws.factored = 0;
  ws.u.resize(n);
  ws.M.resize(n, n);
  std::uint64_t active = 0;  // the active rows' mask
  const int max_iterations = 4 * (p.rows + n) + 8;
  for (int it = 0; it < max_iterations;) {
    // The most violated row not active (active rows hold with equality).
    double worst = tol;
    const int row = n == 7 ? mostViolated<7>(p, x, active, tol, worst) : mostViolated<Eigen::Dynamic>(p, x, active, tol, worst);
    if (row < 0) return NearestPointResult::Solved;
    double u_p = 0;
    for (bool first = true;; ++it, first = false) {
      if (it >= max_iterations) return NearestPointResult::IterationLimit;
      directions(p, row, ws);
      ++ws.steps;
      // The row's violation: the scan's number until x moves.
      const double s = first ? worst : dotN(&p.G(row, 0), x.data(), n) - p.h[row];
      const double zz = dotN(ws.z.data(), ws.z.data(), n);
      const double g2 = dotN(&p.G(row, 0), &p.G(row, 0), n);
      // Partial step: the first active multiplier that reaches zero.
      double t_partial = std::numeric_limits<double>::infinity();
      int blocking = -1;
      for (int a = 0; a < ws.active_count; ++a)
        if (ws.r[a] > 1e-12 && ws.u[a] / ws.r[a] < t_partial) t_partial = ws.u[a] / ws.r[a], blocking = a;
      const bool dependent = zz <= 1e-12 * std::max(g2, 1e-300);
      const double t_full = dependent ? std::numeric_limits<double>::infinity() : s / zz;
      if (dependent && blocking < 0) return NearestPointResult::Infeasible;
      const double t = std::min(t_partial, t_full);
      if (!dependent) x -= t * ws.z;
      for (int a = 0; a < ws.active_count; ++a) ws.u[a] -= t * ws.r[a];
      u_p += t;
      if (t_full <= t_partial) {  // the row is met: it joins the active set
        if (ws.active_count >= n) return NearestPointResult::Infeasible;  // cannot happen for independent rows
        join(p, row, u_p, ws);
        active |= std::uint64_t{1} << row;
        ++it;
        break;
      }
      active &= ~(std::uint64_t{1} << ws.active[static_cast<std::size_t>(blocking)]);
      drop(ws, blocking);
    }
  }
  return NearestPointResult::IterationLimit;
}

}  // namespace phri::arm
