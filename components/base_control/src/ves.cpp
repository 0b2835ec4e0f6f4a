#include "phri/base_control/ves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {

using config::formatNumber;
using config::requireThat;

const char* toString(Advice a) {
  switch (a) {
    case Advice::None: return "none";
    case Advice::MoveRight: return "move_right";
    case Advice::MoveLeft: return "move_left";
  }
  return "?";
}


double phi1Of(const ArmPoints& p, double L_SB) {
  // Eq 6.5-6.6: the angle at S between SB = (0, L_SB, 0) and SE.
  const Vec3 se = p.elbow - Vec3(0, -L_SB, 0);
  const double n = se.norm();
  if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double a = std::acos(std::clamp(se.y() / n, -1.0, 1.0));
  return p.elbow.x() >= 0 ? a : 2 * M_PI - a;
}

double l2Of(const ArmPoints& p, double L_SB) { return (p.wrist - Vec3(0, -L_SB, 0)).norm(); }  // Eq 6.13

double phi3Of(const ArmPoints& p) {
  // Eq 6.34 with the errata: arccos of the normalised dot product, side from (WE x WH)_z.
  const Vec3 we = p.elbow - p.wrist, wh = p.hand - p.wrist;
  const double n = we.norm() * wh.norm();
  if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double a = std::acos(std::clamp(we.dot(wh) / n, -1.0, 1.0));
  return we.cross(wh).z() >= 0 ? a : 2 * M_PI - a;
}

const BeamTable& BeamTable::update(const Ranges& scan) {
  if (count == scan.count && angle_min == scan.angle_min_rad && increment == scan.angle_increment_rad &&
      yaw == scan.mount[2])
    return *this;
  count = scan.count, angle_min = scan.angle_min_rad, increment = scan.angle_increment_rad, yaw = scan.mount[2];
  cos.resize(static_cast<std::size_t>(std::max(0, count)));
  sin.resize(cos.size());
  for (int b = 0; b < count; ++b) {
    const double a = angle_min + b * increment + yaw;
    cos[static_cast<std::size_t>(b)] = std::cos(a), sin[static_cast<std::size_t>(b)] = std::sin(a);
  }
  return *this;
}

namespace {
// Beam b's reading as a point in the platform frame; false for no usable reading.
inline bool beamPoint(const Ranges& scan, const BeamTable* t, int b, double& x, double& y) {
  double r = scan.ranges_mm[b];
  if (std::isnan(r) || r == 0.0 || r == std::numeric_limits<double>::infinity() || (std::isfinite(r) && r < 0))
    return false;
  if (r == -std::numeric_limits<double>::infinity()) r = 0;  // closer than range_min: at the laser
  double c, s;
  if (t) {
    c = t->cos[static_cast<std::size_t>(b)], s = t->sin[static_cast<std::size_t>(b)];
  } else {
    const double a = scan.angle_min_rad + b * scan.angle_increment_rad + scan.mount[2];
    c = std::cos(a), s = std::sin(a);
  }
  x = scan.mount[0] + r * c, y = scan.mount[1] + r * s;
  return true;
}
}  // namespace

Repulsion repulsion(const DsParams& p, double L_SB, const Ranges& scan, const BeamTable* table) {
  Repulsion out;
  if (scan.count <= 0 || !scan.ranges_mm) return out;
  const int sectors = std::min(p.sectors, scan.count);
  for (int s = 0; s < sectors; ++s) {
    const int b0 = s * scan.count / sectors, b1 = (s + 1) * scan.count / sectors;
    // The sector's nearest valid reading, as a point in the platform frame.
    double best = std::numeric_limits<double>::infinity();
    double bx = 0, by = 0;
    for (int b = b0; b < b1; ++b) {
      const double r = scan.ranges_mm[b];
      if (std::isnan(r) || r == 0.0 || (std::isfinite(r) && r < 0)) {
        ++out.invalid;  // no meaning: ignored (and counted)
        continue;
      }
      double x, y;
      if (!beamPoint(scan, table, b, x, y)) continue;  // +inf: no return within range
      const double d = x * x + y * y;
      if (d < best) best = d, bx = x, by = y;
    }
    best = std::sqrt(best);
    if (!std::isfinite(best)) continue;
    const double theta = std::atan2(by, bx);                // Eq 6.23: phi - psi_i = -theta_i
    const double d = std::max(0.0, best - p.robot_radius_mm);  // from the platform's edge
    if (d > p.range_cutoff_mm) continue;
    const double lambda = p.beta1 * std::exp(-d / p.beta2_mm);  // Eq 6.24
    const double reach = theta > 0 ? p.robot_radius_mm : L_SB;  // Eq 6.25: the shoulder on the right
    const double sigma = std::atan(std::tan(0.5 * p.delta_theta_rad) + reach / std::max(d, 1.0));
    out.m1 += lambda * (-theta) * std::exp(-theta * theta / (2 * sigma * sigma));  // Eq 6.22
    const double push = p.kappa * std::exp(-d / p.d_mm);
    out.f2 += push * std::cos(theta);  // Eq 6.26, positive = pushed back (see docs/thesis-notes.md)
    out.fy -= push * std::sin(theta);  // Eq 6.29, y
  }
  return out;
}

double freeTravel(const Ranges& scan, double radius, double dx, double dy, const BeamTable* table) {
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < scan.count; ++b) {
    double x, y;
    if (!beamPoint(scan, table, b, x, y)) continue;
    const double along = x * dx + y * dy, across = -x * dy + y * dx;
    if (std::abs(across) >= radius) continue;
    const double travel = along - std::sqrt(radius * radius - across * across);
    if (along > 0 || travel > -radius) best = std::min(best, std::max(0.0, travel));
  }
  return best;
}

VesController::VesController(const VesParams& p) : p_(p) {}

void VesController::reset() {
  s1_ = s2_ = s3_ = {};
  cmd_ = {};
}

double VesController::springStep(const SpringParams& p, double v, double force, Spring& s, double dt, double& steady) {
  const auto sig = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  const double kf = sig((v - p.min) / p.sigma_f) + sig((p.max - v) / p.sigma_f) - 1.0;  // Eq 6.8, 6.15
  const double ke = p.lambda_e + p.kappa_e * (sig((v - p.min) / p.sigma_e) + sig((p.max - v) / p.sigma_e) - 1.0);  // 6.9
  steady = kf * force / ke + p.rest;                             // Eq 6.7, 6.14
  const double km = p.lambda_m + std::abs(v - steady) / p.sigma_m;  // Eq 6.10, 6.17 (errata: lambda_m2)
  const double kv = 2.0 * std::sqrt(ke * km);                    // Eq 6.11, 6.18: critically damped
  // Eq 6.3 / 6.12, semi-implicit in the damping so any dt stays stable.
  s.rate = (s.rate + dt * (kf * force - ke * (v - p.rest)) / km) / (1.0 + dt * kv / km);
  return s.rate;
}

const BaseCommand& VesController::step(const ArmPoints& arm, const Ranges& scan, double dt) {
  const double L_SB = p_.shoulder_base_mm;
  const double phi1 = phi1Of(arm, L_SB), l2 = l2Of(arm, L_SB), phi3 = phi3Of(arm);
  const bool arm_ok = std::isfinite(phi1) && std::isfinite(l2) && std::isfinite(phi3) && arm.hand.allFinite();
  state_.scan_stale = !scan.fresh;
  if (scan.fresh) beams_.update(scan);  // once per step, for the repulsion and the hard stage
  double vx = 0, vy = 0, wz = 0;
  if (!arm_ok || !scan.fresh || !(dt > 0)) {
    // Controlled stop: decelerate within the platform's limits, forget the VES velocities.
    s1_ = s2_ = s3_ = {};
    cmd_.stopped = true;
  } else {
    cmd_.stopped = false;
    const Repulsion rep = repulsion(p_.ds, L_SB, scan, &beams_);
    state_.invalid_ranges = rep.invalid;
    state_.m1 = p_.holonomic() ? 0.0 : rep.m1;  // Eq 6.31: no moment on a holonomic platform
    state_.f2 = rep.f2;
    state_.f_lateral = rep.fy;
    state_.phi1 = phi1, state_.l2 = l2, state_.phi3 = phi3;
    state_.phi1_rate = springStep(p_.phi1, phi1, state_.m1, s1_, dt, state_.phi1_steady);
    state_.l2_rate = springStep(p_.l2, l2, rep.f2, s2_, dt, state_.l2_steady);
    wz = state_.phi1_rate;  // Eq 6.19 / 6.35
    if (p_.holonomic()) {
      // Eq 6.33 with the lateral force scaled into radians (phi3 moves by about y / x_W).
      const double arm_x = std::max(std::abs(arm.wrist.x()), 100.0);
      state_.phi3_rate = springStep(p_.phi3, phi3, rep.fy / arm_x, s3_, dt, state_.phi3_steady);
      vx = -state_.l2_rate;  // Eq 6.36
      // Eq 6.37 (errata: V_y = -phi3' x_W) with the sign reversed: with phi3 oriented by Eq 6.34's
      // (WE x WH)_z, a platform moving left raises phi3, so only +phi3' x_W closes the loop
      // (docs/thesis-notes.md).
      vy = state_.phi3_rate * arm.wrist.x();
    } else {
      state_.phi3_rate = 0, state_.phi3_steady = phi3;
      vx = -state_.l2_rate * arm.wrist.x() / l2;  // Eq 6.20
    }
  }
  // The hard stage: speed along the motion within the braking distance to the corridor's nearest
  // point (held for one period, then braking at the platform's deceleration).
  state_.guard_limited = false;
  const double speed = std::hypot(vx, vy);
  if (scan.fresh && speed > 1e-9) {
    const double free =
        freeTravel(scan, p_.ds.robot_radius_mm + p_.guard_margin_mm, vx / speed, vy / speed, &beams_);
    state_.free_ahead_mm = free;
    const double a = p_.max_acceleration_mm_s2, T = dt;
    const double vmax = std::isfinite(free) ? std::max(0.0, a * (-T + std::sqrt(T * T + 2.0 * free / a))) : speed;
    double cap = std::min(speed, vmax);
    if (vx < 0 && !p_.holonomic()) cap = std::min(cap, p_.max_reverse_mm_s);
    if (cap < speed) {
      vx *= cap / speed, vy *= cap / speed;
      state_.guard_limited = true;
    }
  }
  // The platform's limits: speed, then acceleration from the last command.
  const auto limit = [dt](double target, double last, double vmax, double amax) {
    const double v = std::clamp(target, -vmax, vmax);
    const double step = dt > 0 ? amax * dt : 0.0;
    return std::clamp(v, last - step, last + step);
  };
  cmd_.vx_mm_s = limit(vx, cmd_.vx_mm_s, p_.max_speed_mm_s, p_.max_acceleration_mm_s2);
  cmd_.vy_mm_s = p_.holonomic() ? limit(vy, cmd_.vy_mm_s, p_.max_speed_mm_s, p_.max_acceleration_mm_s2) : 0.0;
  cmd_.wz_rad_s = limit(wz, cmd_.wz_rad_s, p_.max_yaw_rate_rad_s, p_.max_yaw_acceleration_rad_s2);
  // Eq 6.21: the hand's velocity caused by the platform, in {0}, for the arm controller to subtract.
  cmd_.decoupling.setZero();
  if (arm.hand.allFinite()) {
    cmd_.decoupling[0] = cmd_.vx_mm_s - cmd_.wz_rad_s * arm.hand.y();
    cmd_.decoupling[1] = cmd_.vy_mm_s + cmd_.wz_rad_s * arm.hand.x();
    cmd_.decoupling[5] = cmd_.wz_rad_s;
  }
  // Limits and advice for the speech rules (Eq 6.27-6.28).
  std::uint32_t near = 0;
  if (arm_ok) {
    if (phi1 < p_.phi1.low) near |= kPhi1Low;
    if (phi1 > p_.phi1.high) near |= kPhi1High;
    if (l2 < p_.l2.low) near |= kL2Low;
    if (l2 > p_.l2.high) near |= kL2High;
    if (phi3 < p_.phi3.low) near |= kPhi3Low;
    if (phi3 > p_.phi3.high) near |= kPhi3High;
  }
  state_.near_limits = near;
  const bool strong = state_.f2 > p_.f2_high;
  state_.advice = (near & kPhi1Low) && (near & kL2High) && strong   ? Advice::MoveRight
                  : (near & kPhi1High) && (near & kL2High) && strong ? Advice::MoveLeft
                                                                     : Advice::None;
  return cmd_;
}

}  // namespace phri::base
