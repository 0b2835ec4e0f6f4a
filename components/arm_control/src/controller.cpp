#include "phri/arm_control/controller.hpp"
#include "phri/arm_control/joint_limit_avoidance.hpp"
#include "phri/arm_control/singularity_avoidance.hpp"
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



std::uint32_t activeBehaviours(const ControllerParams& p) {
  return (p.joint_limits.enabled ? 0x1u : 0u) | (p.singularity.enabled ? 0x2u : 0u) |
         (p.obstacles.enabled ? 0x4u : 0u) | (p.obstacle_filter.enabled ? 0x8u : 0u) |
         (p.hard_limits.enabled ? 0x10u : 0u);
}

namespace {
// A twist is absurd past the physical bounds (squared: no sqrt per message); NaN fails too.
bool twistOk(const Twist& v, const TaskParams& task) {
  return v.head<3>().squaredNorm() <= task.absurd_speed_mm_s * task.absurd_speed_mm_s &&
         v.tail<3>().squaredNorm() <= task.absurd_rate_rad_s * task.absurd_rate_rad_s;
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
      NG_(model.nq(), kQueue),
      qp_ws_(model.nq()),
      J_part_(3, model.nq()) {
  if (!params_.damped_pseudo_inverse) pinv_.max_damping = 0;
  pinv_.report_sigma_min = false;  // the step reads only log(mu)
  length_scale_mm_ = pinv_.length_scale_mm;
  track_trace_min_ = 1.0 + 2.0 * std::cos(params_.task.tracking_max_error_rad);  // trace(R) = 1 + 2 cos(angle)
  track_sin_max_ = std::sin(params_.task.tracking_max_error_rad);
  track_cos_max_ = std::cos(params_.task.tracking_max_error_rad);
  qdot_.setZero(n_);
  qdot_null_.setZero(n_);
  prev_qdot_.setZero(n_);
  grad_.setZero(n_);
  tmp_.setZero(n_);
  for (auto& g : obstacle_grad_) g.setZero(n_);
  for (auto& g : obstacle_grad_filtered_) g.setZero(n_);
  cmd_.qdot.setZero(n_);
  last_q_.setZero(n_);
  qp_.G.setZero(NearestPointProblem::kMaxRows, n_);
  qp_.h.setZero(NearestPointProblem::kMaxRows);
  qp_null_.G.setZero(NearestPointProblem::kMaxRows, n_);
  qp_null_.h.setZero(NearestPointProblem::kMaxRows);
  qp_x_.setZero(n_);
  qp_x0_.setZero(n_);
  box_lo_.setZero();
  box_hi_.setZero();
  reach_max_mm_ = params_.reach.max_fraction * kin::fullStretchMm(model);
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
    // Inside by the margin (at most a quarter of the range, for a joint with a tiny one).
    const double margin = params_.hard_limits.enabled ? std::min(params_.hard_limits.position_margin_rad, 0.25 * (l.max_rad - l.min_rad)) : 0.0;
    limit_max_[i] = l.max_rad - margin, limit_min_[i] = l.min_rad + margin;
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
  forgetTracked();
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
  // Saturated, direction kept (TaskParams): beyond what the arm follows, the hand lags.
  const double lin = v.head<3>().norm(), ang = v.tail<3>().norm();
  if (lin > params_.task.hand_max_speed_mm_s) v.head<3>() *= params_.task.hand_max_speed_mm_s / lin;
  if (ang > params_.task.hand_max_rate_rad_s) v.tail<3>() *= params_.task.hand_max_rate_rad_s / ang;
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
  limitReference(p, R);
}

// Anti-windup: the reference no farther from the hand than the tracking's bounds (the catch-up of
// a few scaled steps stays; seconds of a hand that cannot follow do not pile up). The tests are a
// squared norm and a trace; the corrections run only when a bound is passed.
void ArmController::limitReference(const Vec3& p, const kin::Mat3& R) {
  const double max_mm = params_.task.tracking_max_error_mm;
  const Vec3 d = ref_position_ - p;
  if (d.squaredNorm() > max_mm * max_mm) ref_position_ = p + d * (max_mm / d.norm());
  const double trace = (ref_rotation_.array() * R.array()).sum();  // trace(ref R^T) = 1 + 2 cos(angle)
  if (trace >= track_trace_min_) return;
  const kin::Mat3 D = ref_rotation_ * R.transpose();
  if (trace > 1.0) {
    // Below 90 degrees the axis is D's skew part normalised (no angle needed): the reference goes
    // back to the bound on it, by Rodrigues' formula with the bound's sine and cosine (constants).
    const Vec3 v(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
    const double vn = v.norm();
    if (!(vn > 0)) return;
    const Vec3 k = v / vn;
    kin::Mat3 K;
    K << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
    ref_rotation_ = (kin::Mat3::Identity() + track_sin_max_ * K + (1.0 - track_cos_max_) * (K * K)) * R;
    return;
  }
  const Vec3 e = kin::rotationLog(D);
  const double en = e.norm(), max_rad = params_.task.tracking_max_error_rad;
  if (en > max_rad) ref_rotation_ = Eigen::AngleAxisd(max_rad, e / en).toRotationMatrix() * R;
}

const ArmCommand& ArmController::step(const ArmInput& in, double dt) {
  cmd_.status = StepStatus::Ok;
  cmd_.scale = 1;
  cmd_.clipped = false;
  cmd_.max_clip_rad_s = 0;
  cmd_.nearest_obstacle_mm = std::numeric_limits<double>::infinity();
  cmd_.clearance = ClearanceOutcome::Inactive;
  cmd_.clearance_rows = 0;
  cmd_.reach_limited = false;
  cmd_.obstacle_rows = 0;
  cmd_.min_link_gap_mm = std::numeric_limits<double>::infinity();
  segment_gap_valid_ = false;
  shoulder_jacobian_ = false;
  bool task_step = false;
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
    if (params_.obstacles.enabled || params_.clearance.enabled || params_.reach.enabled)
      kin::computeKeyPointJacobians(model_, data_);  // obstacles and reach use them
    const bool task_mode = in.mode == Mode::HandVelocity || in.mode == Mode::TargetTracking;
    if (in.mode == Mode::JointMove) {
      const auto& limits = model_.limits();
      for (int i = 0; i < n_; ++i) {
        const double vmax = params_.task.joint_move_speed_fraction * limits[static_cast<std::size_t>(i)].max_velocity_rad_s;
        qdot_[i] = std::clamp(params_.task.joint_move_gain_1_s * (in.joint_target[i] - in.q[i]), -vmax, vmax);
      }
    } else if (task_mode && in.task_fresh) {
      task_step = true;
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
      cmd_.manipulability = pr.mu;
      for (int r = kin::taskRows(mask & kin::kLinear); r > 0; --r) cmd_.manipulability *= length_scale_mm_;
      qdot_.noalias() = J_pinv_ * v_task;  // Eq 3.53, first term
      // The behaviours accumulate into qdot_null_ (addScaledNullspace), kept apart for the hard stage.
      if (params_.joint_limits.enabled) {
        // Eq 4.5-4.6, with |d| in the exponential (errata): amplified near both limits.
        const auto& jl = params_.joint_limits;
        jointLimitGradient(jl, in.q, jl_center_, jl_inv_range_, jl_d_, grad_);
        addScaledNullspace(grad_, jl.k_j3_rad_s, jl.k_j4, -1.0);
      }
      if (params_.singularity.enabled && pr.mu > 0) {
        // Gradient of log(mu) (unit-free), exact, from the same factorisation.
        singularityGradient(model_, data_, ws_, mask, pinv_, grad_);
        addScaledNullspace(grad_, params_.singularity.k_s1_rad_s, params_.singularity.k_s2, +1.0);
      }
      if (params_.obstacles.enabled) {
        obstacleGradients(in, dt);
        if (params_.obstacles.priority) first_obstacle_ = behaviours_;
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
    if (!bad && ((params_.clearance.enabled && in.obstacle_count > 0) || params_.reach.enabled))
      clearanceStage(in, task_step, dt);
    else forgetTracked();
  } else {
    cmd_.qdot = qdot_ + qdot_null_;
  }
  cmd_.platform_scale = 1;
  cmd_.beyond_reach = false;
  if (in.mode == Mode::HandVelocity && cmd_.scale < 1) {
    const Vec3 d = in.decoupling_twist.head<3>(), h = (in.hand_twist + in.force_twist).head<3>();
    // A hand at its reach limit that the platform carries where the person pulls over the floor
    // (within 60 deg; frame {0}'s z is up): the person out-walks the arm, only the platform can
    // follow. Not a vertical pull the arm cannot reach (seed 442: a limit cycle after the stop).
    const Vec3 h_floor(h.x(), h.y(), 0);
    cmd_.beyond_reach = cmd_.reach_limited && h_floor.norm() > 0.5 * h.norm() &&
                        h_floor.norm() > params_.reach.beyond_speed_mm_s;
    const bool carries = cmd_.reach_limited && d.dot(h_floor) > 0.5 * d.norm() * h_floor.norm();
    if (!carries && d.dot(d - h) > 0) cmd_.platform_scale = cmd_.scale;
  }
  prev_qdot_ = cmd_.qdot;
  return cmd_;
}

}  // namespace phri::arm
