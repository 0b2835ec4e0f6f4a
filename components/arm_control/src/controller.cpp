#include "phri/arm_control/controller.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::arm {

const char* toString(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::Infeasible: return "infeasible";
    case StepStatus::Held: return "held";
    case StepStatus::BadInput: return "bad_input";
  }
  return "unknown";
}

bool drivesFollowRecentCommands(const kin::ChainModel& model, const JointVector& measured_qdot,
                                const JointVector* recent, std::size_t count, double dt) {
  const int n = model.nq();
  if (measured_qdot.size() != n) return false;
  for (std::size_t c = 0; c < count; ++c) {
    if (recent[c].size() != n) continue;
    bool near = true;
    for (int i = 0; i < n && near; ++i)  // written so that NaN is never near
      near = std::abs(measured_qdot[i] - recent[c][i]) <= model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * dt;
    if (near) return true;
  }
  return false;
}

JointVector brakingContinuation(const kin::ChainModel& model, const JointVector& measured_qdot, double horizon_s) {
  JointVector v = measured_qdot;
  for (int i = 0; i < v.size() && i < model.nq(); ++i) {
    const double dv = model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * std::max(0.0, horizon_s);
    v[i] = std::abs(v[i]) <= dv ? 0.0 : v[i] - std::copysign(dv, v[i]);
  }
  return v;
}

std::uint32_t activeBehaviours(const ControllerParams& p) {
  return (p.joint_limits.enabled ? 0x1u : 0u) | (p.singularity.enabled ? 0x2u : 0u) |
         (p.obstacles.enabled ? 0x4u : 0u) | (p.obstacle_filter.enabled ? 0x8u : 0u) |
         (p.hard_limits.enabled ? 0x10u : 0u);
}

namespace {
// A twist is absurd past the task's speed bounds (squared: no sqrt per message); NaN fails too.
bool twistOk(const Twist& v, const TaskParams& task) {
  return v.head<3>().squaredNorm() <= task.hand_max_speed_mm_s * task.hand_max_speed_mm_s &&
         v.tail<3>().squaredNorm() <= task.hand_max_rate_rad_s * task.hand_max_rate_rad_s;
}
}  // namespace

const char* checkInput(const ArmInput& in, int nq, const TaskParams& task) {
  if (in.q.size() != nq || !(in.q.array().abs() <= 4 * M_PI).all()) return "q";  // NaN fails the bound
  if (!twistOk(in.hand_twist, task)) return "hand_twist";
  if (!twistOk(in.force_twist, task)) return "force_twist";
  if (!twistOk(in.decoupling_twist, task)) return "decoupling_twist";
  if (in.axis_mask > 0x3F) return "axis_mask";
  if (!(in.target_mm.squaredNorm() <= 1e10)) return "target_mm";
  if (in.mode == Mode::JointMove && (in.joint_target.size() != nq || !in.joint_target.allFinite()))
    return "joint_target";
  if (in.obstacle_count < 0 || in.obstacle_count > kMaxObstacles) return "obstacle_count";
  // One pass over the obstacles, then the field of the first bad one: the bounds also reject NaN
  // (every comparison with NaN is false) and +-inf.
  bool all_ok = true;
  for (int j = 0; j < in.obstacle_count; ++j) {
    const auto& o = in.obstacles[static_cast<std::size_t>(j)];
    all_ok &= o.position_mm.squaredNorm() <= 1e10 && o.radius_mm >= 0 && o.radius_mm <= 1e4;
  }
  if (!all_ok) {
    for (int j = 0; j < in.obstacle_count; ++j) {
      const auto& o = in.obstacles[static_cast<std::size_t>(j)];
      if (!(o.position_mm.squaredNorm() <= 1e10)) return "obstacles.position_mm";
      if (!(o.radius_mm >= 0 && o.radius_mm <= 1e4)) return "obstacles.effective_radius_mm";
    }
  }
  return nullptr;
}

ArmController::ArmController(const kin::ChainModel& model, const ControllerParams& params)
    : model_(model),
      params_(params),
      pinv_(model.pinv()),
      n_(model.nq()),
      data_(model),
      ws_(model.nq()),
      J_task_(6, model.nq()),
      J_pinv_(model.nq(), 6),
      N_(model.nq(), model.nq()),
      J_hand_lin_(3, model.nq()),
      J_shoulder_(3, model.nq()),
      G_(model.nq(), kQueue),
      NG_(model.nq(), kQueue) {
  if (!params_.damped_pseudo_inverse) pinv_.max_damping = 0;
  pinv_.report_sigma_min = false;  // the step reads only log(mu)
  log_length_scale_ = std::log(pinv_.length_scale_mm);
  qdot_.setZero(n_);
  qdot_null_.setZero(n_);
  prev_qdot_.setZero(n_);
  grad_.setZero(n_);
  tmp_.setZero(n_);
  for (auto& g : obstacle_grad_) g.setZero(n_);
  for (auto& g : obstacle_grad_filtered_) g.setZero(n_);
  cmd_.qdot.setZero(n_);
  last_q_.setZero(n_);
  G_.setZero();  // the projection reads all its columns
  gain_.setZero();
  inv_rate_.setZero();
  jl_center_.setZero();
  jl_inv_range_.setZero();
  limit_max_.setConstant(1.0), limit_min_.setConstant(-1.0), limit_acc_.setOnes(), limit_inv_acc_.setOnes();
  for (int i = 0; i < n_; ++i) {
    const auto& l = model.limits()[static_cast<std::size_t>(i)];
    jl_center_[i] = 0.5 * (l.max_rad + l.min_rad);
    jl_inv_range_[i] = 1.0 / (l.max_rad - l.min_rad);
    limit_max_[i] = l.max_rad, limit_min_[i] = l.min_rad;
    limit_acc_[i] = l.max_acceleration_rad_s2, limit_inv_acc_[i] = 1.0 / l.max_acceleration_rad_s2;
  }
}

void ArmController::resume(const JointVector& measured_qdot, double gap_s) {
  // The task goes on: its reference pose advances over the gap with the last commanded twist, so a
  // short gap neither shifts the rest of the hand's path nor is forgotten.
  if (std::isfinite(gap_s) && gap_s > 0) advanceReference(gap_s);
  if (measured_qdot.size() == n_ && measured_qdot.allFinite()) prev_qdot_ = measured_qdot;
  else prev_qdot_.setZero(n_);
  for (auto& g : obstacle_grad_filtered_) g.setZero(n_);
}

void ArmController::advanceReference(double extra_s) {
  if (!ref_valid_ || !std::isfinite(extra_s) || extra_s == 0) return;
  ref_position_ += last_v_.head<3>() * extra_s;
  const Vec3 w = last_v_.tail<3>();
  const double wn = w.norm();
  if (wn > 0) ref_rotation_ = Eigen::AngleAxisd(wn * extra_s, w / wn).toRotationMatrix() * ref_rotation_;
}

void ArmController::reset() {
  prev_qdot_.setZero(n_);
  ref_valid_ = false;
  for (auto& g : obstacle_grad_filtered_) g.setZero(n_);
}

void ArmController::desiredTwist(const ArmInput& in, Twist& v, std::uint8_t& mask) const {
  if (in.mode == Mode::TargetTracking) {
    // Saturated proportional control of the hand position toward the target (section 4.5).
    Vec3 e = params_.task.target_gain_1_s * (in.target_mm - kin::hand(model_, data_));
    const double norm = e.norm();
    if (norm > params_.task.target_max_speed_mm_s) e *= params_.task.target_max_speed_mm_s / norm;
    v.head<3>() = e;
    v.tail<3>().setZero();
    mask = kin::kLinear;
  } else {
    v = in.hand_twist;
    mask = in.axis_mask;
  }
  v += in.force_twist - in.decoupling_twist;
}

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
  NG.noalias() = Np.lazyProduct(G);
  // Eq 4.7 / 4.11: each projected gradient's largest speed m grows toward k_max, never beyond:
  // alpha = sign k_max (1 - e^(-m / k_rate)) / (m + epsilon), the exponentials in one packet.
  const Eigen::Array<double, 1, kQueue> m = NG.cwiseAbs().colwise().maxCoeff();
  Eigen::Array<double, 1, kQueue> e = (-(m * inv_rate_).min(40.0)).exp();
  e = (e < 4.3e-18).select(0.0, e);  // e^-40: the speed is k_max
  const Eigen::Matrix<double, kQueue, 1> alpha = (gain_ * (1.0 - e) / (m + params_.epsilon)).matrix().transpose();
  Eigen::Map<Eigen::Matrix<double, N, 1>>(qdot_null_.data(), n).noalias() += NG * alpha;
}

PHRI_MULTIVERSION void ArmController::flushNullspace() {
  if (behaviours_ == 0) return;
  for (int k = behaviours_; k < kQueue; ++k) G_.col(k).setZero(), gain_[k] = 0, inv_rate_[k] = 0;
  if (n_ == 7) flushNullspace<7>();
  else flushNullspace<Eigen::Dynamic>();
  behaviours_ = 0;
}

PHRI_MULTIVERSION void ArmController::obstacleGradients(const ArmInput& in, double dt) {
  const auto& op = params_.obstacles;
  const Vec3& S = kin::shoulder(model_, data_);
  const Vec3& E = kin::elbow(model_, data_);
  const Vec3& W = kin::wrist(model_, data_);
  const Vec3& H = kin::hand(model_, data_);
  kin::pointJacobian(model_, data_, model_.keyFrames().shoulder, S, J_shoulder_);  // fixed for the LWA, not in general
  J_hand_lin_ = data_.J.topRows<3>();
  const LinkJacobians parts[kLinkParts] = {{&J_shoulder_, &data_.J_elbow, op.segment_se},
                                            {&data_.J_elbow, &data_.J_wrist, op.segment_ew},
                                            {&data_.J_wrist, &J_hand_lin_, op.segment_wh},
                                            {&data_.J_elbow, &data_.J_elbow, op.point_e},
                                            {&data_.J_wrist, &data_.J_wrist, op.point_w}};
  // Per part, the pull on each end point summed over the obstacles first (3-vectors), projected
  // through the Jacobians once: grad_k = J_a^T on_a + J_b^T on_b. Without obstacles, no pull.
  columns_.assign(in.obstacles, in.obstacle_count);
  std::array<PartPull, kLinkParts> pulls{};
  double nearest = std::numeric_limits<double>::infinity();
  if (columns_.count > 0) {
    const std::array<LinkPart, kLinkParts> link{LinkPart{S, E}, LinkPart{E, W}, LinkPart{W, H}, LinkPart{E, E},
                                               LinkPart{W, W}};
    obstaclePulls(link, op, columns_, pulls, kernel_);
    for (std::size_t k = 0; k < kLinkParts; ++k)
      if (parts[k].on) nearest = std::min(nearest, pulls[k].nearest_gap_mm);
  }
  cmd_.nearest_obstacle_mm = nearest;
  if (n_ == 7) projectObstaclePulls<7>(parts, pulls, dt);
  else projectObstaclePulls<Eigen::Dynamic>(parts, pulls, dt);
}

template <int N>
void ArmController::projectObstaclePulls(const LinkJacobians (&parts)[kLinkParts],
                                         const std::array<PartPull, kLinkParts>& pulls, double dt) {
  using Col = Eigen::Map<Eigen::Matrix<double, N, 1>>;
  using Jac = Eigen::Map<const Eigen::Matrix<double, 3, N>>;
  const int n = n_;
  const auto& fp = params_.obstacle_filter;
  Eigen::Array<double, 5, 1> change;
  for (std::size_t k = 0; k < 5; ++k) {
    Col g(obstacle_grad_[k].data(), n);
    // grad xi = -c grad d = c ((1-t) J_a^T u + t J_b^T u)
    if (parts[k].on)
      g.noalias() = Jac(parts[k].ja->data(), 3, n).transpose() * pulls[k].on_a +
                    Jac(parts[k].jb->data(), 3, n).transpose() * pulls[k].on_b;
    else g.setZero();
    change[static_cast<Eigen::Index>(k)] = (g - Col(obstacle_grad_filtered_[k].data(), n)).cwiseAbs().maxCoeff();
  }
  if (!fp.enabled) {
    for (std::size_t k = 0; k < 5; ++k) Col(obstacle_grad_filtered_[k].data(), n) = Col(obstacle_grad_[k].data(), n);
    return;
  }
  // Eq 4.34-4.37: beta = dt / (dt + K_f1 (1 - e^(-mf / K_f2))), mf the largest change.
  const Eigen::Array<double, 5, 1> beta = dt / (dt + fp.k_f1_s * (1.0 - (-change / fp.k_f2).exp()));
  for (std::size_t k = 0; k < 5; ++k) {
    const double bk = beta[static_cast<Eigen::Index>(k)];
    Col f(obstacle_grad_filtered_[k].data(), n);
    f = bk * Col(obstacle_grad_[k].data(), n) + (1.0 - bk) * f;  // Eq 4.34
  }
}

PHRI_MULTIVERSION void ArmController::hardStage(const JointVector& q, double dt) {
  const auto& limits = model_.limits();
  // A hair inside every limit, so rounding never shows a limit exceeded.
  constexpr double kInside = 1.0 - 1e-9;
  tmp_ = qdot_ + qdot_null_;  // what the task and the behaviours asked for
  // Braking bounds toward each limit: the largest speed toward a limit d away that can still stop
  // in time at deceleration a, for commands held over dt (distance covered: v^2 / (2a) + 1.5 v dt,
  // conservative): a (sqrt(2.25 dt^2 + 2 d / a) - 1.5 dt), 0 at or past the limit. All joints in
  // packets (the joints past n_ are padding).
  JointArray qa = jl_center_;  // padding past n_: any finite value (a copy, not a memset)
  qa.head(n_) = q.array();
  const JointArray d_hi = limit_max_ - qa, d_lo = qa - limit_min_;
  const double c = 2.25 * dt * dt, h = 1.5 * dt;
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
  }
  for (int i = 0; i < n_; ++i) max_clip = std::max(max_clip, std::abs(cmd_.qdot[i] - tmp_[i]));
  cmd_.max_clip_rad_s = max_clip;
  cmd_.clipped = !task_met || changed || beta_hi < 1.0 - 1e-12;
  if (!task_met || changed) cmd_.status = StepStatus::Infeasible;
}

PHRI_MULTIVERSION void ArmController::trackingCorrection(const Twist& v, std::uint8_t mask, Mode mode, double dt, Twist& v_out) {
  const Vec3& p = kin::hand(model_, data_);
  const kin::Mat3& R = kin::handRotation(model_, data_);
  if (!ref_valid_ || mode != ref_mode_ || mask != ref_mask_) {
    ref_position_ = p;
    ref_rotation_ = R;
    ref_valid_ = true;
    ref_mode_ = mode;
    ref_mask_ = mask;
  }
  v_out = v;
  const double k = params_.task.tracking_gain_1_s;
  if (k > 0 && mode == Mode::HandVelocity) {
    const Vec3 ep = ref_position_ - p;
    const Vec3 eo = kin::rotationLog(ref_rotation_ * R.transpose());
    for (int c = 0; c < 3; ++c) {
      if (mask & (1u << c)) v_out[c] += k * ep[c];
      if (mask & (8u << c)) v_out[3 + c] += k * eo[c];
    }
  }
  // Advance the reference by the commanded twist (what the hand should have done over dt).
  last_v_ = v;
  ref_position_ += v.head<3>() * dt;
  const Vec3 w = v.tail<3>();
  const double wn = w.norm();
  if (wn > 0) ref_rotation_ = Eigen::AngleAxisd(wn * dt, w / wn).toRotationMatrix() * ref_rotation_;
}

const ArmCommand& ArmController::step(const ArmInput& in, double dt) {
  cmd_.status = StepStatus::Ok;
  cmd_.scale = 1;
  cmd_.clipped = false;
  cmd_.max_clip_rad_s = 0;
  cmd_.nearest_obstacle_mm = std::numeric_limits<double>::infinity();
  const bool q_ok = in.q.size() == n_ && (in.q.array().abs() <= 4 * M_PI).all() && dt > 0 && std::isfinite(dt);
  const bool bad = !q_ok || checkInput(in, n_, params_.task) != nullptr;
  qdot_.setZero(n_);
  qdot_null_.setZero(n_);
  cmd_.nullspace_scale = 1;
  if (q_ok) {
    last_q_ = in.q;
    has_q_ = true;
  } else if (has_q_ && dt > 0 && std::isfinite(dt)) {
    last_q_ += prev_qdot_ * dt;  // no measurement: predict from our own commands
  }
  if (!bad) {
    kin::forwardKinematics(model_, data_, in.q);
    kin::computeJacobian(model_, data_);
    if (params_.obstacles.enabled) kin::computeKeyPointJacobians(model_, data_);  // only obstacles use them
    const bool task_mode = in.mode == Mode::HandVelocity || in.mode == Mode::TargetTracking;
    if (in.mode == Mode::JointMove) {
      const auto& limits = model_.limits();
      for (int i = 0; i < n_; ++i) {
        const double vmax = params_.task.joint_move_speed_fraction * limits[static_cast<std::size_t>(i)].max_velocity_rad_s;
        qdot_[i] = std::clamp(params_.task.joint_move_gain_1_s * (in.joint_target[i] - in.q[i]), -vmax, vmax);
      }
    } else if (task_mode && in.task_fresh) {
      Twist v, v_cmd;
      std::uint8_t mask = 0;
      desiredTwist(in, v_cmd, mask);
      trackingCorrection(v_cmd, mask, in.mode, dt, v);
      kin::selectRows(data_.J, mask, J_task_);
      kin::TaskVector v_task(kin::taskRows(mask));
      for (int i = 0, r = 0; i < 6; ++i)
        if (mask & (1u << i)) v_task[r++] = v[i];
      const kin::PinvResult pr = kin::pseudoInverse(J_task_, mask, pinv_, ws_, J_pinv_, N_);
      // mu of the task rows in mm units (Eq 4.9), from the pseudo-inverse's factorisation.
      cmd_.manipulability = std::exp(pr.log_mu + kin::taskRows(mask & kin::kLinear) * log_length_scale_);
      qdot_.noalias() = J_pinv_ * v_task;  // Eq 3.53, first term
      // The behaviours accumulate into qdot_null_ (addScaledNullspace), kept apart for the hard stage.
      if (params_.joint_limits.enabled) {
        // Eq 4.5-4.6, with |d| in the exponential (errata): amplified near both limits.
        const auto& jl = params_.joint_limits;
        auto d = jl_d_.head(n_);
        d = (in.q.array() - jl_center_.head(n_)) * jl_inv_range_.head(n_);
        grad_.array() = d * (1.0 + ((d.abs() - jl.k_j1) * (1.0 / jl.k_j2)).exp());
        addScaledNullspace(grad_, jl.k_j3_rad_s, jl.k_j4, -1.0);
      }
      if (params_.singularity.enabled && std::isfinite(pr.log_mu)) {
        // Gradient of log(mu) (unit-free), exact, from the same factorisation.
        kin::logManipulabilityGradient(model_, data_, ws_, mask, pinv_, grad_);
        addScaledNullspace(grad_, params_.singularity.k_s1_rad_s, params_.singularity.k_s2, +1.0);
      }
      if (params_.obstacles.enabled) {
        obstacleGradients(in, dt);
        for (const auto& g : obstacle_grad_filtered_)
          addScaledNullspace(g, params_.obstacles.k_o3_rad_s, params_.obstacles.k_o4, -1.0);
      }
      flushNullspace();
    }
    if (!task_mode || !in.task_fresh) {
      ref_valid_ = false;  // a new task starts from where the hand is
      if (in.mode != Mode::JointMove) cmd_.status = StepStatus::Held;
    }
  } else {
    cmd_.status = StepStatus::BadInput;
  }
  if (!qdot_.allFinite() || !qdot_null_.allFinite()) {
    qdot_.setZero(n_);
    qdot_null_.setZero(n_);
    cmd_.status = StepStatus::BadInput;
  }
  if (!has_q_ || !(dt > 0) || !std::isfinite(dt)) {
    cmd_.qdot.setZero(n_);  // never had a position: nothing to brake from
  } else if (params_.hard_limits.enabled) {
    const StepStatus before = cmd_.status;
    // A bad q: brake against the predicted one. A bad task field: brake (qdot_ = 0) against the measured q.
    hardStage(last_q_, dt);
    if (before != StepStatus::Ok && cmd_.status == StepStatus::Infeasible) cmd_.status = before;
  } else {
    cmd_.qdot = qdot_ + qdot_null_;
  }
  prev_qdot_ = cmd_.qdot;
  return cmd_;
}

}  // namespace phri::arm
