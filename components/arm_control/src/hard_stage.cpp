// The hard stage: whatever the task and the behaviours ask, every joint's command stays within its
// velocity limit, its acceleration limit from the last command, and the speed it can still brake
// from before its position limit. The task is kept whole with as much of the nullspace as fits;
// when even the task does not fit it is scaled along its direction.
#include "phri/arm_control/controller.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <algorithm>
#include <cmath>

namespace phri::arm {

PHRI_MULTIVERSION void ArmController::hardStage(const JointVector& q, double dt) {
  const auto& limits = model_.limits();
  // A hair inside every limit, so rounding never shows a limit exceeded.
  constexpr double kInside = 1.0 - 1e-9;
  tmp_ = qdot_ + qdot_null_;  // what the task and the behaviours asked for
  // Braking bounds toward each limit: the largest speed toward a limit d away that can still stop
  // in time at deceleration a, for a command held until the drives brake on its deadline (distance
  // covered: v^2 / (2a) + v h, h = kCommandHoldPeriods dt): a (sqrt(h^2 + 2 d / a) - h), 0 at or
  // past the limit. All joints in
  // packets (the joints past n_ are padding).
  JointArray qa = jl_center_;  // padding past n_: any finite value (a copy, not a memset)
  qa.head(n_) = q.array();
  const JointArray d_hi = limit_max_ - qa, d_lo = qa - limit_min_;
  const double h = kCommandHoldPeriods * dt, c = h * h;
  const JointArray b_hi = limit_acc_ * ((c + 2.0 * d_hi.max(0.0) * limit_inv_acc_).sqrt() - h);
  const JointArray b_lo = limit_acc_ * ((c + 2.0 * d_lo.max(0.0) * limit_inv_acc_).sqrt() - h);
  const JointArray pos_hi = (d_hi > 0.0).select(b_hi, 0.0), pos_lo = (d_lo > 0.0).select(-b_lo, 0.0);
  // Per joint: velocity limit, braking distance to the position limits, acceleration from the last command.
  double beta_lo = 0.0, beta_hi = 1.0;  // feasible fraction of the nullspace part, task kept whole
  for (int i = 0; i < n_; ++i) {
    const auto& l = limits[static_cast<std::size_t>(i)];
    const double vmax = kInside * l.max_velocity_rad_s, dv = kInside * l.max_acceleration_rad_s2 * dt;
    const double hi = std::min({vmax, pos_hi[i], prev_qdot_[i] + dv});
    const double lo = std::max({-vmax, pos_lo[i], prev_qdot_[i] - dv});
    const double t = qdot_[i], nv = qdot_null_[i];
    if (std::abs(nv) < 1e-15) {
      if (t > hi || t < lo) beta_hi = -1.0;  // the task alone does not fit
    } else {
      const double inv_nv = 1.0 / nv;
      const double b1 = (lo - t) * inv_nv, b2 = (hi - t) * inv_nv;
      beta_lo = std::max(beta_lo, std::min(b1, b2));
      beta_hi = std::min(beta_hi, std::max(b1, b2));
    }
  }
  bool task_met = beta_hi >= beta_lo && beta_hi >= 0.0;
  double s = 1.0, tau = 1.0;
  if (task_met) {
    // 1) The task whole, as much of the avoidance behaviours as fits (saturation in the nullspace).
    cmd_.nullspace_scale = beta_hi;
    qdot_ += beta_hi * qdot_null_;
  } else {
    // 2) Infeasible: drop the behaviours, scale the task keeping its direction to the velocity and
    //    position limits, then move from the last command toward it as fast as the acceleration allows.
    cmd_.nullspace_scale = 0;
    for (int i = 0; i < n_; ++i) {
      const auto& l = limits[static_cast<std::size_t>(i)];
      const double vmax = kInside * l.max_velocity_rad_s;
      const double hi = std::min(vmax, pos_hi[i]);
      const double lo = std::max(-vmax, pos_lo[i]);
      if (qdot_[i] > hi) s = std::min(s, std::max(0.0, hi) / qdot_[i]);
      if (qdot_[i] < lo) s = std::min(s, std::min(0.0, lo) / qdot_[i]);
    }
    for (int i = 0; i < n_; ++i) {
      const double dv = std::abs(s * qdot_[i] - prev_qdot_[i]);
      const double dv_max = kInside * limits[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * dt;
      if (dv > dv_max) tau = std::min(tau, dv_max / dv);
    }
    for (int i = 0; i < n_; ++i) qdot_[i] = prev_qdot_[i] + tau * (s * qdot_[i] - prev_qdot_[i]);
  }
  cmd_.scale = task_met ? 1.0 : s * tau;
  // 3) Per joint, the guarantees whatever happened before (rounding, a limit reached mid-way).
  double max_clip = 0;
  bool changed = false;
  for (int i = 0; i < n_; ++i) {
    const auto& l = limits[static_cast<std::size_t>(i)];
    const double dv_max = kInside * l.max_acceleration_rad_s2 * dt, vmax = kInside * l.max_velocity_rad_s;
    const double acc_lo = prev_qdot_[i] - dv_max, acc_hi = prev_qdot_[i] + dv_max;
    double v = std::clamp(qdot_[i], std::max(acc_lo, -vmax), std::min(acc_hi, vmax));
    const double hi = pos_hi[i], lo = pos_lo[i];
    if (v > hi) v = std::max(hi, acc_lo);
    if (v < lo) v = std::min(lo, acc_hi);
    changed = changed || std::abs(v - qdot_[i]) > 1e-12;
    cmd_.qdot[i] = v;
    // The box the clearance stage may move within (where the bounds conflict, this command only).
    const double box_lo = std::max({acc_lo, -vmax, lo}), box_hi = std::min({acc_hi, vmax, hi});
    box_lo_[i] = box_lo <= box_hi ? box_lo : v;
    box_hi_[i] = box_lo <= box_hi ? box_hi : v;
  }
  for (int i = 0; i < n_; ++i) max_clip = std::max(max_clip, std::abs(cmd_.qdot[i] - tmp_[i]));
  cmd_.max_clip_rad_s = max_clip;
  cmd_.clipped = !task_met || changed || beta_hi < 1.0 - 1e-12;
  if (!task_met || changed) cmd_.status = StepStatus::Infeasible;
}

}  // namespace phri::arm
