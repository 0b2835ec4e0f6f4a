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
};

enum class NearestPointResult : std::uint8_t { Solved, Infeasible, IterationLimit };
const char* toString(NearestPointResult r);

// Preallocated workspace for up to n active constraints.
struct NearestPointWorkspace {
  explicit NearestPointWorkspace(int n);
  std::array<int, kin::kMaxJoints> active{};
  int active_count = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kin::kMaxJoints, 1> u, r, rhs;  // multipliers, dual step
  kin::JointMatrix M;  // the active rows' Gram matrix (top-left active_count square), kept as rows join and leave
  kin::JointVector z;
  Eigen::LLT<kin::JointMatrix> llt;
};

// x (size of x0) is the nearest feasible point when Solved; otherwise the last iterate.
// tol: a row counts as violated when G_i x - h_i > tol.
NearestPointResult nearestFeasiblePoint(const NearestPointProblem& p, const kin::JointVector& x0, kin::JointVector& x,
                                        NearestPointWorkspace& ws, double tol = 1e-9);

}  // namespace phri::arm
