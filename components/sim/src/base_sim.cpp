#include "phri/sim/base_sim.hpp"

#include <cmath>
#include <cstdio>

namespace phri::sim {

template <class A>
void BaseParams::fields(A& r) {
  r.optional("kind", kind);
  r.optional("footprint_radius_mm", footprint_radius_mm);
  r.optional("wheel_radius_mm", wheel_radius_mm);
  r.optional("track_mm", track_mm);
  r.optional("max_wheel_speed_rad_s", max_wheel_speed_rad_s);
  r.optional("max_wheel_acceleration_rad_s2", max_wheel_acceleration_rad_s2);
  r.optional("max_speed_mm_s", max_speed_mm_s);
  r.optional("max_yaw_rate_rad_s", max_yaw_rate_rad_s);
  r.optional("max_acceleration_mm_s2", max_acceleration_mm_s2);
  r.optional("max_yaw_acceleration_rad_s2", max_yaw_acceleration_rad_s2);
  r.optional("command_period_s", command_period_s);
  r.optional("command_deadline_s", command_deadline_s);
  r.optional("odometry_slip", odometry_slip);
}

config::Issues BaseParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  const std::pair<const char*, double> positive[] = {
      {"footprint_radius_mm", footprint_radius_mm}, {"wheel_radius_mm", wheel_radius_mm},
      {"track_mm", track_mm}, {"max_wheel_speed_rad_s", max_wheel_speed_rad_s},
      {"max_wheel_acceleration_rad_s2", max_wheel_acceleration_rad_s2}, {"max_speed_mm_s", max_speed_mm_s},
      {"max_yaw_rate_rad_s", max_yaw_rate_rad_s}, {"max_acceleration_mm_s2", max_acceleration_mm_s2},
      {"max_yaw_acceleration_rad_s2", max_yaw_acceleration_rad_s2}, {"command_period_s", command_period_s}};
  for (const auto& [key, v] : positive) requireThat(is, v > 0, key, "expected > 0, got " + formatNumber(v));
  requireThat(is, command_deadline_s >= command_period_s, "command_deadline_s",
              "expected >= command_period_s (" + formatNumber(command_period_s) + "), got " +
                  formatNumber(command_deadline_s));
  requireThat(is, odometry_slip >= 0 && odometry_slip < 0.5, "odometry_slip",
              "expected in [0, 0.5), got " + formatNumber(odometry_slip));
  return is;
}

BaseSim::BaseSim(const BaseParams& p, const Pose2& start, unsigned seed)
    : p_(p), pose_(start), odom_(start), rng_(seed) {
  if (p_.holonomic()) {
    speed_limit_ << p_.max_speed_mm_s, p_.max_speed_mm_s, p_.max_yaw_rate_rad_s;
    accel_limit_ << p_.max_acceleration_mm_s2, p_.max_acceleration_mm_s2, p_.max_yaw_acceleration_rad_s2;
  } else {
    speed_limit_ << p_.max_wheel_speed_rad_s, p_.max_wheel_speed_rad_s, 0;
    accel_limit_ << p_.max_wheel_acceleration_rad_s2, p_.max_wheel_acceleration_rad_s2, 0;
  }
}

Eigen::Vector3d BaseSim::toActuators(const PlatformTwist& v) const {
  if (p_.holonomic()) return {v.vx_mm_s, v.vy_mm_s, v.wz_rad_s};
  const double half = 0.5 * p_.track_mm;
  return {(v.vx_mm_s - half * v.wz_rad_s) / p_.wheel_radius_mm, (v.vx_mm_s + half * v.wz_rad_s) / p_.wheel_radius_mm,
          0};
}

PlatformTwist BaseSim::fromActuators(const Eigen::Vector3d& w) const {
  if (p_.holonomic()) return {w[0], w[1], w[2]};
  return {0.5 * p_.wheel_radius_mm * (w[0] + w[1]), 0, p_.wheel_radius_mm * (w[1] - w[0]) / p_.track_mm};
}

void BaseSim::fault(FaultKind k, int axis, double value, double limit, double t, std::string detail) {
  faults_.push_back({k, axis, value, limit, t, std::move(detail)});
  ++fault_count_;
}

std::vector<Fault> BaseSim::takeFaults() { return std::exchange(faults_, {}); }

bool BaseSim::command(const PlatformTwist& v, double t, double written_s) {
  if (!std::isfinite(v.vx_mm_s) || !std::isfinite(v.vy_mm_s) || !std::isfinite(v.wz_rad_s)) {
    fault(FaultKind::BadCommand, -1, 0, 0, t, "non-finite platform command");
    return false;
  }
  if (!p_.holonomic() && std::abs(v.vy_mm_s) > 1e-9) {
    fault(FaultKind::BadCommand, -1, v.vy_mm_s, 0, t, "lateral speed commanded to a differential drive");
    return false;
  }
  Eigen::Vector3d w = toActuators(v);
  const int axes = p_.holonomic() ? 3 : 2;
  // Judged over the time since the last command; the first command after braking on a deadline is
  // not judged: the drives ramp back to it at their limits (as they always follow their setpoint).
  double period = commanded_ ? std::max(p_.command_period_s, t - last_cmd_t_) : p_.command_period_s;
  if (commanded_ && written_s - last_written_s_ > period) period = written_s - last_written_s_;  // false for NaN
  for (int i = 0; i < axes; ++i) {
    const double tol = 1e-6 * speed_limit_[i];
    if (std::abs(w[i]) > speed_limit_[i] + tol) {
      fault(FaultKind::WheelVelocity, i, w[i], speed_limit_[i], t, "");
      w[i] = std::copysign(speed_limit_[i], w[i]);
    }
    const double dv = std::abs(w[i] - actuators_[i]);
    if (!braking_ && dv > accel_limit_[i] * period * (1 + 1e-6)) fault(FaultKind::WheelAcceleration, i, dv / period, accel_limit_[i], t, "");
  }
  setpoint_ = w;
  last_cmd_t_ = t;
  last_written_s_ = written_s;
  commanded_ = true;
  braking_ = false;
  return true;
}

void BaseSim::commandDeadlineMissed(double t, double deadline_s) {
  if (braking_ || (commanded_ && t - last_cmd_t_ <= 1.5 * p_.command_period_s)) return;  // stale (see ArmSim)
  braking_ = true;
  // The drives' watchdog fired deadline_s after the last command; a late step of this simulator
  // (the host held it up) may span that instant, and step() keeps the setpoint until it.
  brake_at_ = last_cmd_t_ + deadline_s;
  held_ = setpoint_;
  setpoint_.setZero();
  fault(FaultKind::CommandDeadline, -1, t - last_cmd_t_, deadline_s, t, "platform command stream silent");
}

void BaseSim::advance(const Eigen::Vector3d& setpoint, double dt) {
  // The drives follow their setpoint within the acceleration limit.
  for (int i = 0; i < 3; ++i) {
    const double dv = std::clamp(setpoint[i] - actuators_[i], -accel_limit_[i] * dt, accel_limit_[i] * dt);
    actuators_[i] += dv;
  }
  v_ = fromActuators(actuators_);
  auto integrate = [dt](Pose2& pose, const PlatformTwist& v) {
    // Exact for a constant twist over dt (arc), midpoint heading for the lateral part.
    const double th = pose.yaw_rad, dth = v.wz_rad_s * dt;
    double fx, fy;
    if (std::abs(dth) < 1e-9) {
      fx = v.vx_mm_s * dt, fy = v.vy_mm_s * dt;
    } else {
      const double k = std::sin(dth) / v.wz_rad_s, c = (1 - std::cos(dth)) / v.wz_rad_s;
      fx = v.vx_mm_s * k - v.vy_mm_s * c;
      fy = v.vx_mm_s * c + v.vy_mm_s * k;
    }
    pose.x_mm += std::cos(th) * fx - std::sin(th) * fy;
    pose.y_mm += std::sin(th) * fx + std::cos(th) * fy;
    pose.yaw_rad = std::remainder(th + dth, 2 * M_PI);
  };
  integrate(pose_, v_);
  Eigen::Vector3d w = actuators_;
  if (p_.odometry_slip > 0)
    for (int i = 0; i < 3; ++i) w[i] *= 1 + p_.odometry_slip * slip_(rng_);
  integrate(odom_, fromActuators(w));
}

void BaseSim::step(double dt, double t, const Primitives& world) {
  if (commanded_ && !braking_ && t - last_cmd_t_ > p_.command_deadline_s) commandDeadlineMissed(t, p_.command_deadline_s);
  // The part of this step before the watchdog fired (only a late step has one) at the old setpoint.
  const double before = braking_ ? beforeWatchdog(brake_at_, t, dt) : 0.0;
  if (before > 0) {
    advance(held_, before);
    advance(setpoint_, dt - before);
  } else {
    advance(setpoint_, dt);
  }
  int id = -1;
  clearance_ = signedDistance(world, pose_.position(), &id) - p_.footprint_radius_mm;
  const bool hit = clearance_ < 0;
  contact_approach_mm_s_ = 0;
  if (hit) {
    // The obstacle's outward normal at the platform's centre (central differences, 1 mm).
    const Vec2 at = pose_.position();
    const Vec2 n(signedDistance(world, at + Vec2(1, 0)) - signedDistance(world, at - Vec2(1, 0)),
                 signedDistance(world, at + Vec2(0, 1)) - signedDistance(world, at - Vec2(0, 1)));
    const double c = std::cos(pose_.yaw_rad), s = std::sin(pose_.yaw_rad);
    const Vec2 v_world(c * v_.vx_mm_s - s * v_.vy_mm_s, s * v_.vx_mm_s + c * v_.vy_mm_s);
    if (n.norm() > 1e-9) contact_approach_mm_s_ = -v_world.dot(n.normalized());
  }
  if (hit && !in_collision_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, " (the platform moving toward it at %.0f mm/s)", contact_approach_mm_s_);
    fault(FaultKind::PlatformCollision, id, clearance_, 0, t,
          "platform footprint touches ground obstacle " + std::to_string(id) + buf);
  }
  in_collision_ = hit;
}

PHRI_CONFIG_FIELDS(BaseParams)

}  // namespace phri::sim
