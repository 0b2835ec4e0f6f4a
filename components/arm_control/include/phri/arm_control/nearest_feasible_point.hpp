// The point of a polyhedron {x : G x <= h} nearest to x0 (min 1/2 |x - x0|^2), by the dual
// active-set method of Goldfarb and Idnani for an identity Hessian: start at x0, add the most
// violated constraint, step along its projection onto the active rows' nullspace, drop an active
// constraint whose multiplier would turn negative. Exact in a finite number of steps; sized for
// the arm's clearance stage (up to kMaxJoints unknowns and kMaxRows rows), no allocation.
#pragma once

#include "phri/kinematics/model.hpp"

#include <Eigen/Cholesky>

#include <array>
#include <cstdint>

namespace phri::arm {

struct NearestPointProblem {
  static constexpr int kMaxRows = 48;
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxRows, kin::kMaxJoints>;
  using RowValues = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
  Rows G;        // m x n
  RowValues h;   // m
  int rows = 0;  // m (G and h hold at least this many)
  // Rows [pairs_from, rows) come in pairs (g, -g) (a box): one dot product per pair in the scans.
  int pairs_from = kMaxRows;
};

// a^T b for 7 entries in the order of Eigen's dynamic-size dot product and lazy product on
// two-lane packets (lanes (0, 2, 4) and (1, 3, 5), their sum, then the seventh product): the same
// number to the bit in the same instruction set (inlined into an x86-64-v3 copy its products fuse
// with the additions, as Eigen's would there), without the size tests of a dynamic-size reduction.
inline double dot7(const double* a, const double* b) {
  double l0 = a[0] * b[0], l1 = a[1] * b[1];
  l0 += a[2] * b[2], l1 += a[3] * b[3];
  l0 += a[4] * b[4], l1 += a[5] * b[5];
  return (l0 + l1) + a[6] * b[6];
}

// x = M^-1 b for k <= 7 (M: the top-left k x k), as Eigen's LLT computes and solves it, operation
// for operation (its unblocked factorisation, its triangular solves with their zero tests and
// dot products), without its dynamic-size set-up: the same numbers, also where M is not
// positive definite (Eigen then solves with the factor as far as it got).
void smallCholeskySolve(const kin::JointMatrix& M, int k, const double* b, double* x);

enum class NearestPointResult : std::uint8_t { Solved, Infeasible, IterationLimit };
const char* toString(NearestPointResult r);

// Preallocated workspace for up to n active constraints.
struct NearestPointWorkspace {
  explicit NearestPointWorkspace(int n);
  std::array<int, kin::kMaxJoints> active{};
  int active_count = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kin::kMaxJoints, 1> u, r, rhs;  // multipliers, dual step
  kin::JointMatrix M;  // the active rows' Gram matrix (top-left active_count square), kept as rows join and leave
  double L[kin::kMaxJoints][kin::kMaxJoints] = {};  // M's Cholesky factor by column, its first `factored` rows
  double L_inv[kin::kMaxJoints] = {};               // 1 / its diagonal
  int factored = 0;
  long steps = 0;  // dual steps taken, over every solve with this workspace (for benchmarks)
  kin::JointVector z;
  Eigen::LLT<kin::JointMatrix> llt;
};

// x (size of x0) is the nearest feasible point when Solved; otherwise the last iterate.
// tol: a row counts as violated when G_i x - h_i > tol.
NearestPointResult nearestFeasiblePoint(const NearestPointProblem& p, const kin::JointVector& x0, kin::JointVector& x,
                                        NearestPointWorkspace& ws, double tol = 1e-9);

}  // namespace phri::arm
