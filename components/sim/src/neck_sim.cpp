#include "phri/sim/neck_sim.hpp"

#include <algorithm>
#include <cmath>

namespace phri::sim {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

template <class A>
void NeckSimParams::fields(A& r) {
  r.optional("pan_min_deg", pan_min_deg);
  r.optional("pan_max_deg", pan_max_deg);
  r.optional("tilt_min_deg", tilt_min_deg);
  r.optional("tilt_max_deg", tilt_max_deg);
  r.optional("max_speed_deg_s", max_speed_deg_s);
  r.optional("max_accel_deg_s2", max_accel_deg_s2);
}

config::Issues NeckSimParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, pan_min_deg < pan_max_deg, "pan_max_deg",
              "expected > pan_min_deg (" + formatNumber(pan_min_deg) + "), got " + formatNumber(pan_max_deg));
  requireThat(is, tilt_min_deg < tilt_max_deg, "tilt_max_deg",
              "expected > tilt_min_deg (" + formatNumber(tilt_min_deg) + "), got " + formatNumber(tilt_max_deg));
  requireThat(is, max_speed_deg_s > 0 && max_speed_deg_s <= 1000, "max_speed_deg_s",
              "expected a value in (0, 1000], got " + formatNumber(max_speed_deg_s));
  requireThat(is, max_accel_deg_s2 > 0 && max_accel_deg_s2 <= 20000, "max_accel_deg_s2",
              "expected a value in (0, 20000], got " + formatNumber(max_accel_deg_s2));
  return is;
}
PHRI_CONFIG_FIELDS(NeckSimParams)

NeckJointState stepNeckJoint(const NeckJointState& s, double goal_rad, double max_speed_rad_s, double max_accel_rad_s2,
                             double dt) {
  if (!(dt > 0)) return s;
  const double e = goal_rad - s.angle_rad;
  // The fastest speed from which the joint still stops on the goal in whole steps of dt with the
  // acceleration limit (v dt + (v - a dt) dt + ... covers the rest), capped at max_speed and at
  // the rest of the way in one step.
  const double adt = max_accel_rad_s2 * dt;
  double want = adt * (std::sqrt(0.25 + 2.0 * std::abs(e) / (adt * dt)) - 0.5);
  want = std::min({want, max_speed_rad_s, std::abs(e) / dt});
  want = std::copysign(want, e);
  NeckJointState n;
  n.speed_rad_s = std::clamp(want, s.speed_rad_s - adt, s.speed_rad_s + adt);
  n.angle_rad = s.angle_rad + n.speed_rad_s * dt;
  return n;
}

NeckSim::NeckSim(const NeckSimParams& p)
    : p_(p),
      pan_lo_(p.pan_min_deg * kDeg),
      pan_hi_(p.pan_max_deg * kDeg),
      tilt_lo_(p.tilt_min_deg * kDeg),
      tilt_hi_(p.tilt_max_deg * kDeg) {
  reset(0, 0);  // at rest, looking straight ahead where the range allows
}

void NeckSim::reset(double pan_rad, double tilt_rad) {
  if (!std::isfinite(pan_rad) || !std::isfinite(tilt_rad)) return;
  s_.pan = {std::clamp(pan_rad, pan_lo_, pan_hi_), 0};
  s_.tilt = {std::clamp(tilt_rad, tilt_lo_, tilt_hi_), 0};
  goal_pan_ = s_.pan.angle_rad, goal_tilt_ = s_.tilt.angle_rad;
}

void NeckSim::command(double pan_rad, double tilt_rad) {
  if (!std::isfinite(pan_rad) || !std::isfinite(tilt_rad)) {
    ++s_.ignored_commands;
    // Brake at the acceleration limit: the goal becomes where each joint comes to rest.
    const double a = p_.max_accel_deg_s2 * kDeg;
    auto stop = [a](const NeckJointState& j) { return j.angle_rad + j.speed_rad_s * std::abs(j.speed_rad_s) / (2 * a); };
    goal_pan_ = std::clamp(stop(s_.pan), pan_lo_, pan_hi_);
    goal_tilt_ = std::clamp(stop(s_.tilt), tilt_lo_, tilt_hi_);
    return;
  }
  goal_pan_ = std::clamp(pan_rad, pan_lo_, pan_hi_);
  goal_tilt_ = std::clamp(tilt_rad, tilt_lo_, tilt_hi_);
  if (goal_pan_ != pan_rad || goal_tilt_ != tilt_rad) ++s_.clamped_commands;
}

void NeckSim::step(double dt) {
  const double v = p_.max_speed_deg_s * kDeg, a = p_.max_accel_deg_s2 * kDeg;
  s_.pan = stepNeckJoint(s_.pan, goal_pan_, v, a, dt);
  s_.tilt = stepNeckJoint(s_.tilt, goal_tilt_, v, a, dt);
}

}  // namespace phri::sim
