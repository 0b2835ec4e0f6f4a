#include "phri/base_control/input_gate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {

BaseInputGate::BaseInputGate(const kin::ChainModel& model, const BaseProcessParams& params)
    : model_(model), params_(params), data_(model) {
  q_.setZero(model_.nq());
  ranges_mm_.reserve(kMaxRanges);  // no allocation in the loop
  ranges_.mount = {params_.laser_mount_xy_yaw[0], params_.laser_mount_xy_yaw[1], params_.laser_mount_xy_yaw[2] * M_PI / 180};
}

const ArmPoints& BaseInputGate::arm(const JointPositions* js) {
  rejection_ = {};
  points_.hand.setConstant(std::numeric_limits<double>::quiet_NaN());  // the VES stops the platform
  if (!js || js->age_s >= params_.joint_state_timeout_s) return points_;
  if (js->count != static_cast<std::size_t>(model_.nq()) || js->position == nullptr) {
    rejection_ = {"joint_states.position", "wrong size"};
    return points_;
  }
  for (int i = 0; i < model_.nq(); ++i) q_[i] = js->position[i];
  if (!q_.allFinite()) {
    rejection_ = {"joint_states.position", "non-finite value"};
    return points_;
  }
  kin::forwardKinematics(model_, data_, q_);
  points_ = {kin::elbow(model_, data_), kin::wrist(model_, data_), kin::hand(model_, data_)};
  return points_;
}

const ArmPoints& BaseInputGate::armStatus(const ArmStatusSample* s) {
  points_.following = s && s->age_s <= params_.arm_status_timeout_s && s->following;
  points_.platform_scale = points_.following && std::isfinite(s->platform_scale) ? std::clamp(s->platform_scale, 0.0, 1.0) : 0.0;
  points_.beyond_reach = points_.following && s->beyond_reach;
  // NaN: the arm is not led by velocity (no stop to detect); Inf or an old status: a hand at rest.
  // An arm outside hand-velocity mode (target tracking, holding) is led by nobody: a platform does
  // not drive on to relax its springs while the robot moves its own hand (a grasp) or holds it.
  points_.led = !(s && std::isnan(s->led_speed_mm_s));
  if (!s) {
    points_.led_speed_mm_s = std::numeric_limits<double>::quiet_NaN();
  } else if (std::isnan(s->led_speed_mm_s)) {
    points_.led_speed_mm_s = s->led_speed_mm_s;
  } else {
    points_.led_speed_mm_s = std::isfinite(s->led_speed_mm_s) && s->age_s <= params_.arm_status_timeout_s ? s->led_speed_mm_s : 0.0;
  }
  return points_;
}

const Ranges& BaseInputGate::scan(const ScanSample* s) {
  rejection_ = {};
  ranges_.fresh = false;
  if (!s) return ranges_;
  const std::size_t n = std::min(s->count, kMaxRanges);
  ranges_mm_.resize(n);
  for (std::size_t i = 0; i < n; ++i) ranges_mm_[i] = s->ranges_m[i] * 1000.0f;  // ROS metres; NaN and inf pass
  ranges_.ranges_mm = ranges_mm_.data();
  ranges_.count = static_cast<int>(n);
  ranges_.angle_min_rad = s->angle_min_rad;
  ranges_.angle_increment_rad = s->angle_increment_rad;
  const bool sane = std::isfinite(s->angle_min_rad) && std::isfinite(s->angle_increment_rad) && s->angle_increment_rad > 0 &&
                    n > 0 && s->count <= kMaxRanges;
  if (!sane && s->sequence != rejected_sequence_) {
    rejected_sequence_ = s->sequence;
    rejection_ = {s->count > kMaxRanges ? "scan.ranges" : "scan.angle_increment",
                  s->count > kMaxRanges ? "more than 4096 ranges" : "non-finite or non-positive scan geometry"};
  }
  ranges_.fresh = sane && s->age_s < params_.ves.scan_timeout_s;
  ranges_.sequence = s->sequence, ranges_.age_s = s->age_s;
  return ranges_;
}

void BaseInputGate::odometry(const OdometrySample& s) {
  if (odom_[0].valid && s.sequence == odom_[0].sequence) {
    odom_[0].received_age = s.age_s, odom_[0].written_age = s.written_age_s;
    return;
  }
  odom_[1] = odom_[0];
  odom_[0] = {s.stamp_s, s.x_m * 1000.0, s.y_m * 1000.0, 2 * std::atan2(s.qz, s.qw), s.age_s, s.written_age_s, s.sequence, true};
}

bool BaseInputGate::measuredVelocity(double max_age_s, double max_span_s, PlatformVelocity& out) const {
  const Pose &a = odom_[1], &b = odom_[0];
  if (!a.valid || !b.valid || b.received_age > max_age_s || !(b.written_age <= max_age_s)) return false;
  const double dt = b.t - a.t;
  if (!(dt > 0) || dt > max_span_s || !std::isfinite(b.x + b.y + b.yaw + a.x + a.y + a.yaw)) return false;
  const double dx = b.x - a.x, dy = b.y - a.y, c = std::cos(b.yaw), s = std::sin(b.yaw);
  out = {(c * dx + s * dy) / dt, (-s * dx + c * dy) / dt, std::remainder(b.yaw - a.yaw, 2 * M_PI) / dt};
  return true;
}

}  // namespace phri::base
