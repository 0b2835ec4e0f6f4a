// Clearance as a hard constraint (ClearanceParams), after the hard stage: a velocity damper per
// link segment and nearby obstacle,
//   d/dt g >= -approach (g - margin) / (influence - margin),   g = |closest - o| - r_o - r_link,
// with d/dt g = n^T J_p qdot (n: unit vector from the obstacle to the segment's closest point, J_p
// that point's Jacobian, (1 - t) J_a + t J_b). Rows a qdot <= b with a = -n^T J_p. The command is
// moved to the nearest point that meets every row within the hard stage's box: first in the
// task's nullspace (the task whole), then in joint space (the task yields), else the rows alone
// clipped to the box (the arm moves away as fast as its limits allow).
#include "phri/arm_control/controller.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::arm {

const char* toString(ClearanceOutcome c) {
  switch (c) {
    case ClearanceOutcome::Inactive: return "inactive";
    case ClearanceOutcome::Met: return "met";
    case ClearanceOutcome::Nullspace: return "nullspace";
    case ClearanceOutcome::TaskYield: return "task_yield";
    case ClearanceOutcome::Unmet: return "unmet";
  }
  return "unknown";
}

__attribute__((always_inline)) inline void ArmController::keepNearest(double gap, int index, std::array<ClearanceCandidate, 4>& near) const {
  // The four nearest so far, in order, by swapping the new one through them without branches (the
  // gaps' order is unpredictable); it goes after equal ones. The first obstacles_per_segment count.
  double g = gap;
  int at = index;
  for (auto& slot : near) {
    const bool before = g < slot.gap;
    const double slot_gap = slot.gap;
    const int slot_index = slot.index;
    slot.gap = before ? g : slot_gap, slot.index = before ? at : slot_index;
    g = before ? slot_gap : g, at = before ? slot_index : at;
  }
}

void ArmController::nearestToSegment(const ArmInput& in, const Vec3& a, const Vec3& ab, double inv_l2,
                                     std::array<ClearanceCandidate, 4>& near) {
  // Without the soft stage's columns: each point in double, its gap rounded to float as the
  // packed path's.
  const auto& cp = params_.clearance;
  for (int j = 0; j < in.obstacle_count; ++j) {
    const auto& o = in.obstacles[static_cast<std::size_t>(j)];
    const Vec3 ao = o.position_mm - a;
    const double t = std::clamp(ao.dot(ab) * inv_l2, 0.0, 1.0);
    seg_gap_[j] = static_cast<float>((t * ab - ao).norm() - o.radius_mm - cp.link_radius_mm);
  }
  const float influence = static_cast<float>(cp.influence_mm);
  for (int j = 0; j < in.obstacle_count; ++j)
    if (seg_gap_[j] < influence) keepNearest(seg_gap_[j], j, near);
}

__attribute__((always_inline)) inline void ArmController::nearestFromGaps(int segment, std::array<ClearanceCandidate, 4>& near) const {
  // The points within the influence distance in index order (the bits), as the scan over all.
  const auto& gaps = segment_gaps_.gap_mm[static_cast<std::size_t>(segment)];
  const auto& within = segment_gaps_.within[static_cast<std::size_t>(segment)];
  for (int w = 0; w < SegmentGaps::kWords; ++w) {
    for (std::uint64_t m = within[static_cast<std::size_t>(w)]; m != 0; m &= m - 1) {
      const int j = 64 * w + __builtin_ctzll(m);
      keepNearest(gaps[static_cast<std::size_t>(j)], j, near);
    }
  }
}

PHRI_MULTIVERSION int ArmController::clearanceRows(const ArmInput& in, double dt) {
  const auto& cp = params_.clearance;
  const Vec3& S = kin::shoulder(model_, data_);
  const Vec3& E = kin::elbow(model_, data_);
  const Vec3& W = kin::wrist(model_, data_);
  const Vec3& H = kin::hand(model_, data_);
  const Vec3 ends[4] = {S, E, W, H};
  const double inv_span = 1.0 / (cp.influence_mm - cp.safety_margin_mm);
  const double alpha = cp.filter_time_s > 0 ? dt / (cp.filter_time_s + dt) : 1.0;
  const double beta = cp.filter_time_s > 0 ? alpha * alpha / (2.0 - alpha) : 0.0;
  const auto& previous_all = tracked_[static_cast<std::size_t>(tracked_current_)];
  auto& next = tracked_[static_cast<std::size_t>(1 - tracked_current_)];
  for (auto& seg : next)
    for (auto& tp : seg) tp.valid = false;
  const kin::PointJacobian* Ja[3] = {nullptr, nullptr, nullptr};
  const kin::PointJacobian* Jb[3] = {nullptr, nullptr, nullptr};
  Vec3 abs[3];
  double inv_l2s[3];
  SegmentInputs si{};
  for (int k = 0; k < 3; ++k) {
    // The soft stage's nearest skeleton gap rules a segment out cheaply (float kernel: 1 mm slack).
    si.on[k] = !(segment_gap_valid_ && segment_gap_[static_cast<std::size_t>(k)] - cp.link_radius_mm > cp.influence_mm + 1.0);
    const Vec3& a = ends[k];
    abs[k] = ends[k + 1] - a;
    const Vec3& ab = abs[k];
    const double l2 = ab.squaredNorm();
    inv_l2s[k] = l2 > 1e-12 ? 1.0 / l2 : 0.0;
    si.ax[k] = static_cast<float>(a.x()), si.ay[k] = static_cast<float>(a.y()), si.az[k] = static_cast<float>(a.z());
    si.bx[k] = static_cast<float>(ab.x()), si.by[k] = static_cast<float>(ab.y()), si.bz[k] = static_cast<float>(ab.z());
    si.inv_l2[k] = static_cast<float>(inv_l2s[k]);
  }
  // With the soft stage's float columns: every point's gap to all three segments in one pass.
  if (segment_gap_valid_) {
    si.link_mm = static_cast<float>(cp.link_radius_mm), si.influence_mm = static_cast<float>(cp.influence_mm);
    segmentGaps(si, columns_, segment_gaps_, kernel_);
  }
  // Three passes: the candidates and their closest points, the distances (independent square roots
  // and divisions, which then overlap), the rows in the same order as the candidates.
  int count = 0;
  for (int k = 0; k < 3; ++k) {
    if (!si.on[k]) continue;
    const Vec3& a = ends[k];
    const Vec3& ab = abs[k];
    const double inv_l2 = inv_l2s[k];
    std::array<ClearanceCandidate, 4> near{};
    if (segment_gap_valid_) nearestFromGaps(k, near);
    else nearestToSegment(in, a, ab, inv_l2, near);
    if (!std::isfinite(near[0].gap)) continue;
    Ja[k] = k == 0 ? &shoulderJacobian() : k == 1 ? &data_.J_elbow : &data_.J_wrist;
    if (k == 2) J_hand_lin_ = data_.J.topRows<3>();
    Jb[k] = k == 0 ? &data_.J_elbow : k == 1 ? &data_.J_wrist : &J_hand_lin_;
    const auto& previous = previous_all[static_cast<std::size_t>(k)];
    // Last step's points of this segment, predicted to now (once per segment, not per candidate).
    Vec3 predicted[4];
    for (int j = 0; j < 4; ++j)
      predicted[j] = previous[static_cast<std::size_t>(j)].position_mm + previous[static_cast<std::size_t>(j)].velocity_mm_s * dt;
    const int keep = cp.obstacles_per_segment;
    for (int c = 0; c < keep && std::isfinite(near[static_cast<std::size_t>(c)].gap); ++c) {
      const auto& o = in.obstacles[static_cast<std::size_t>(near[static_cast<std::size_t>(c)].index)];
      // Tracked: the first nearest prediction within 60 mm, chosen without branches (the order of
      // the points makes them unpredictable).
      double best = 60.0 * 60.0;
      int from = -1;
      for (int j = 0; j < 4; ++j) {
        const double e2 = (predicted[j] - o.position_mm).squaredNorm();
        const bool nearer = previous[static_cast<std::size_t>(j)].valid & (e2 < best);
        best = nearer ? e2 : best;
        from = nearer ? j : from;
      }
      TrackedPoint& tp = next[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)];
      tp.valid = true;
      if (from < 0) {
        tp.position_mm = o.position_mm, tp.velocity_mm_s.setZero();
      } else {
        const Vec3 residual = o.position_mm - predicted[from];
        tp.position_mm = predicted[from] + alpha * residual;
        tp.velocity_mm_s = previous[static_cast<std::size_t>(from)].velocity_mm_s + (beta / dt) * residual;
      }
      // The point of the segment nearest to the tracked point: t, and e from the point to it.
      RowCandidate& rc = row_candidates_[static_cast<std::size_t>(count++)];
      const Vec3 ao = tp.position_mm - a;
      rc.t = std::clamp(ao.dot(ab) * inv_l2, 0.0, 1.0);
      rc.e = rc.t * ab - ao;
      rc.segment = k;
      rc.radius_mm = o.radius_mm;
      rc.velocity_mm_s = tp.velocity_mm_s;
    }
  }
  for (int i = 0; i < count; ++i) {
    RowCandidate& rc = row_candidates_[static_cast<std::size_t>(i)];
    rc.d = rc.e.norm();
    rc.n = rc.d > 1e-6 ? Vec3(rc.e / rc.d) : Vec3::Zero();
  }
  int rows = 0;
  for (int i = 0; i < count; ++i) {
    const RowCandidate& rc = row_candidates_[static_cast<std::size_t>(i)];
    if (rc.d <= 1e-6) continue;
    const double gap = rc.d - rc.radius_mm - cp.link_radius_mm;
    clearanceRow(*Ja[rc.segment], *Jb[rc.segment], rc.t, rc.n, rows);
    // d/dt g = n^T (J_p qdot - v_o): an obstacle coming closer tightens the row by its speed.
    qp_.h[rows] = cp.approach_speed_mm_s * (gap - cp.safety_margin_mm) * inv_span - std::max(0.0, rc.n.dot(rc.velocity_mm_s));
    cmd_.min_link_gap_mm = std::min(cmd_.min_link_gap_mm, gap);
    ++rows;
  }
  return rows;
}

__attribute__((always_inline)) inline void ArmController::clearanceRow(const kin::PointJacobian& Ja, const kin::PointJacobian& Jb, double t, const Vec3& n, int row) {
  // -n^T ((1 - t) J_a + t J_b): fixed-size for the 7 joints of the arm (the common case).
  if (n_ == 7) {
    using Jac = Eigen::Map<const Eigen::Matrix<double, 3, 7>>;
    Eigen::Map<Eigen::Matrix<double, 1, 7>> g(&qp_.G(row, 0));
    g.noalias() = -(n.transpose() * ((1.0 - t) * Jac(Ja.data()) + t * Jac(Jb.data())));
    return;
  }
  J_part_ = (1.0 - t) * Ja + t * Jb;
  qp_.G.row(row) = -(n.transpose() * J_part_);
}

__attribute__((always_inline)) inline NearestPointResult ArmController::nullspaceCorrection(int rows, int box_from) {
  if (ws_.nullity_one) return nullspaceInterval(rows, box_from);
  // x = x0 + N z: rows G N z <= h - G x0, the nearest z (N is the task's nullspace projector).
  qp_null_.rows = rows;
  qp_null_.pairs_from = box_from;
  if (n_ == 7) {
    // The same numbers as the dynamic-size products below (dot7), without their size tests.
    for (int r = 0; r < box_from; ++r) {
      const double* g = &qp_.G(r, 0);
      for (int c = 0; c < 7; ++c) qp_null_.G(r, c) = dot7(g, &N_(0, c));
      qp_null_.h[r] = qp_.h[r] - dot7(g, qp_x0_.data());
    }
  } else {
    qp_null_.G.topRows(box_from).noalias() = qp_.G.topRows(box_from).lazyProduct(N_);  // small: no GEMM blocking
    qp_null_.h.head(box_from) = qp_.h.head(box_from) - qp_.G.topRows(box_from) * qp_x0_;
  }
  // The box's rows +-e_i: their products are N's rows and x0's entries (the same numbers).
  for (int i = 0, m = box_from; m + 1 < rows; ++i, m += 2) {
    qp_null_.G.row(m) = N_.row(i), qp_null_.h[m] = qp_.h[m] - qp_x0_[i];
    qp_null_.G.row(m + 1) = -N_.row(i), qp_null_.h[m + 1] = qp_.h[m + 1] + qp_x0_[i];
  }
  tmp_.setZero(n_);
  const NearestPointResult r = nearestFeasiblePoint(qp_null_, tmp_, qp_x_, qp_ws_);
  if (r == NearestPointResult::Solved) qp_x_ = qp_x0_ + N_ * qp_x_;
  return r;
}

__attribute__((always_inline)) inline NearestPointResult ArmController::nullspaceInterval(int rows, int box_from) {
  // One redundant joint: the nullspace is the line x = x0 + s u (N = u u^T), so every row
  // g x <= h bounds s on one side, (g u) s <= h - g x0, and the nearest point is the s of the
  // interval nearest to 0. Exact in one pass, with no active set for rounding to choose (the
  // rows of G N are all parallel, which the 7D solver sees as nearly dependent).
  constexpr double kTol = 1e-9;  // as the solver: a row is violated by more than this
  const auto along = [&](int r, double& a, double& b) {  // (g u) and h - g x0 of row r
    const double* g = &qp_.G(r, 0);
    a = n_ == 7 ? dot7(g, ws_.null_vector.data()) : qp_.G.row(r).dot(ws_.null_vector.transpose());
    b = qp_.h[r] - (n_ == 7 ? dot7(g, qp_x0_.data()) : qp_.G.row(r).dot(qp_x0_.transpose()));
  };
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity(), a_max = 0;
  bool across = false;  // a row across the line, violated all along it
  const auto bound = [&](double a, double b) {
    a_max = std::max(a_max, std::abs(a));
    if (a > 1e-12) hi = std::min(hi, b / a);
    else if (a < -1e-12) lo = std::max(lo, b / a);
    else across = across || b < -kTol;
  };
  for (int r = 0; r < box_from; ++r) {
    double a, b;
    along(r, a, b);
    bound(a, b);
  }
  // The box's pairs +-e_i: g u is +-u_i, g x0 is +-x0_i.
  for (int i = 0, m = box_from; m + 1 < rows; ++i, m += 2) {
    bound(ws_.null_vector[i], qp_.h[m] - qp_x0_[i]);
    bound(-ws_.null_vector[i], qp_.h[m + 1] + qp_x0_[i]);
  }
  if (across) return NearestPointResult::Infeasible;
  // Empty by more than rounding: the middle of [hi, lo] violates a bounding row by (lo - hi) |a| / 2.
  if (lo > hi && !(0.5 * (lo - hi) * a_max <= kTol)) return NearestPointResult::Infeasible;
  const double s = lo <= hi ? std::clamp(0.0, lo, hi) : 0.5 * (lo + hi);
  qp_x_ = qp_x0_ + s * ws_.null_vector;
  return NearestPointResult::Solved;
}

int ArmController::reachRow(int row) {
  // d L2 / dt = u^T (J_W - J_S) qdot <= gain (L2_max - L2), u the unit vector from S to W.
  const auto& rp = params_.reach;
  const Vec3 sw = kin::wrist(model_, data_) - kin::shoulder(model_, data_);
  const double l2 = sw.norm();
  if (l2 < reach_max_mm_ - rp.influence_mm || l2 < 1e-6) return row;
  J_part_ = data_.J_wrist - shoulderJacobian();
  qp_.G.row(row) = (sw / l2).transpose() * J_part_;
  qp_.h[row] = rp.gain_1_s * (reach_max_mm_ - l2);
  cmd_.reach_limited = true;
  return row + 1;
}

__attribute__((always_inline)) inline bool ArmController::boxCannotMeetARow(int rows) const {
  // A row whose least value over the box exceeds its bound (by more than the solver's tolerance
  // can move it) makes every problem with the box infeasible: those solves are skipped, with the
  // same outcome (an obstacle faster than the arm can move away: the rows alone, Unmet).
  for (int r = 0; r < rows; ++r) {
    double least = 0, size = 1 + std::abs(qp_.h[r]);
    for (int i = 0; i < n_; ++i) {
      const double g = qp_.G(r, i);
      least += std::min(g * box_lo_[i], g * box_hi_[i]), size += std::abs(g);
    }
    if (least > qp_.h[r] + 1e-6 * size) return true;
  }
  return false;
}

PHRI_MULTIVERSION void ArmController::clearanceStage(const ArmInput& in, bool task_mode, double dt) {
  const bool obstacles = params_.clearance.enabled && in.obstacle_count > 0;
  int rows = obstacles ? clearanceRows(in, dt) : 0;
  if (obstacles) tracked_current_ = 1 - tracked_current_;  // this step's points are the next step's previous
  else forgetTracked();
  cmd_.obstacle_rows = rows;
  if (params_.reach.enabled) rows = reachRow(rows);
  cmd_.clearance_rows = rows;
  if (rows == 0) return;
  qp_x0_ = cmd_.qdot;
  constexpr double kTol = 1e-9;
  bool met = true;
  if (n_ == 7) {
    for (int r = 0; r < rows && met; ++r) met = dot7(&qp_.G(r, 0), qp_x0_.data()) <= qp_.h[r] + kTol;
  } else {
    met = ((qp_.G.topRows(rows) * qp_x0_).array() <= qp_.h.head(rows).array() + kTol).all();
  }
  if (met) {
    cmd_.clearance = ClearanceOutcome::Met;
    return;
  }
  // The hard stage's box as rows: x_i <= hi_i, -x_i <= -lo_i.
  int m = rows;
  for (int i = 0; i < n_; ++i) {
    qp_.G.row(m).setZero(), qp_.G(m, i) = 1, qp_.h[m++] = box_hi_[i];
    qp_.G.row(m).setZero(), qp_.G(m, i) = -1, qp_.h[m++] = -box_lo_[i];
  }
  const bool box_infeasible = boxCannotMeetARow(rows);
  if (task_mode && !box_infeasible && nullspaceCorrection(m, rows) == NearestPointResult::Solved) {
    cmd_.clearance = ClearanceOutcome::Nullspace;
  } else {
    qp_.rows = m;
    qp_.pairs_from = rows;
    if (!box_infeasible && nearestFeasiblePoint(qp_, qp_x0_, qp_x_, qp_ws_) == NearestPointResult::Solved) {
      cmd_.clearance = task_mode ? ClearanceOutcome::TaskYield : ClearanceOutcome::Nullspace;
    } else {
      // Not within the limits: the rows alone, then the box (moving away as fast as allowed).
      qp_.rows = rows;
      qp_.pairs_from = rows;
      nearestFeasiblePoint(qp_, qp_x0_, qp_x_, qp_ws_);
      cmd_.clearance = ClearanceOutcome::Unmet;
    }
  }
  for (int i = 0; i < n_; ++i) qp_x_[i] = std::clamp(qp_x_[i], box_lo_[i], box_hi_[i]);
  if (!qp_x_.allFinite()) return;  // keep the hard stage's command
  cmd_.max_clip_rad_s = std::max(cmd_.max_clip_rad_s, (qp_x_ - qp_x0_).cwiseAbs().maxCoeff());
  cmd_.qdot = qp_x_;
}

}  // namespace phri::arm
