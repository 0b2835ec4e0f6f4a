#include "phri/base_control/ves.hpp"
#include "phri/base_control/decoupling_twist.hpp"
#include "phri/base_control/platform_guard.hpp"
#include "phri/base_control/ves_springs.hpp"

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
    case Advice::SlowDown: return "slow_down";
  }
  return "?";
}









VesController::VesController(const VesParams& p) : p_(p) {}

void VesController::reset() {
  s1_ = s2_ = s3_ = {};
  cmd_ = {};
}

void VesController::resumeFrom(double vx_mm_s, double vy_mm_s, double wz_rad_s) {
  cmd_.vx_mm_s = std::clamp(vx_mm_s, -p_.max_speed_mm_s, p_.max_speed_mm_s);
  cmd_.vy_mm_s = p_.holonomic() ? std::clamp(vy_mm_s, -p_.max_speed_mm_s, p_.max_speed_mm_s) : 0.0;
  cmd_.wz_rad_s = std::clamp(wz_rad_s, -p_.max_yaw_rate_rad_s, p_.max_yaw_rate_rad_s);
}


const BaseCommand& VesController::step(const ArmPoints& arm, const Ranges& scan, double dt) {
  const double L_SB = p_.shoulder_base_mm;
  const double phi1 = phi1Of(arm, L_SB), l2 = l2Of(arm, L_SB), phi3 = phi3Of(arm);
  const bool arm_ok = std::isfinite(phi1) && std::isfinite(l2) && std::isfinite(phi3) && arm.hand.allFinite();
  state_.scan_stale = !scan.fresh;
  if (scan.fresh) beams_.update(scan);  // once per step, for the repulsion and the hard stage
  double vx = 0, vy = 0, wz = 0;
  state_.held_for_arm = arm_ok && !arm.following;
  state_.not_led = arm_ok && !arm.led;
  if (!arm_ok || !scan.fresh || !(dt > 0)) {
    // Controlled stop: decelerate within the platform's limits, forget the VES velocities.
    s1_ = s2_ = s3_ = {};
    cmd_.stopped = true;
  } else if (state_.held_for_arm || state_.not_led) {
    // The arm cannot hold the hand, or nobody leads it: decelerate to rest (the springs start again
    // from rest); never drive from an arm that does not follow, nor on after the person stops.
    s1_ = s2_ = s3_ = {};
    cmd_.stopped = false;
    state_.phi1 = phi1, state_.l2 = l2, state_.phi3 = phi3;
  } else {
    cmd_.stopped = false;
    const Repulsion rep = repulsion(p_.ds, L_SB, scan, &beams_);
    state_.invalid_ranges = rep.invalid;
    state_.m1 = p_.holonomic() ? 0.0 : rep.m1;  // Eq 6.31: no moment on a holonomic platform
    state_.f2 = rep.f2;
    state_.f_lateral = rep.fy;
    state_.phi1 = phi1, state_.l2 = l2, state_.phi3 = phi3;
    state_.phi1_rate = vesSpringStep(p_.phi1, phi1, state_.m1, s1_.rate, dt, state_.phi1_steady);
    state_.l2_rate = vesSpringStep(p_.l2, l2, rep.f2, s2_.rate, dt, state_.l2_steady);
    wz = state_.phi1_rate;  // Eq 6.19 / 6.35
    if (p_.holonomic()) {
      // Eq 6.33 with the lateral force scaled into radians (phi3 moves by about y / x_W).
      const double arm_x = std::max(std::abs(arm.wrist.x()), 100.0);
      state_.phi3_rate = vesSpringStep(p_.phi3, phi3, rep.fy / arm_x, s3_.rate, dt, state_.phi3_steady);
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
  state_.guard_limited = scan.fresh && platformGuard(p_, scan, &beams_, dt, vx, vy, state_.free_ahead_mm);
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
  decouplingTwist(cmd_.vx_mm_s, cmd_.vy_mm_s, cmd_.wz_rad_s, arm.hand, cmd_.decoupling);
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
  const bool past = arm_ok && (phi1 < p_.phi1.min || phi1 > p_.phi1.max || l2 < p_.l2.min || l2 > p_.l2.max);
  state_.advice = (near & kPhi1Low) && (near & kL2High) && strong   ? Advice::MoveRight
                  : (near & kPhi1High) && (near & kL2High) && strong ? Advice::MoveLeft
                  : past                                             ? Advice::SlowDown
                                                                     : Advice::None;
  return cmd_;
}

}  // namespace phri::base
