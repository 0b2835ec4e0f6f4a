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

VesController::VesController(const VesParams& p) : p_(p), memory_(p.memory) {}

void VesController::reset() {
  s1_ = s2_ = s3_ = {};
  cmd_ = {};
  follow_ = 1;
  walked_ = stood_ = false, still_for_s_ = walking_for_s_ = 0, was_led_ = true, beyond_for_s_ = 0, outwalked_until_s_ = -1;
  motion_.reset();
  memory_.reset();
  last_scan_ = 0;
}

void VesController::resumeFrom(double vx_mm_s, double vy_mm_s, double wz_rad_s) {
  cmd_.vx_mm_s = std::clamp(vx_mm_s, -p_.max_speed_mm_s, p_.max_speed_mm_s);
  cmd_.vy_mm_s = p_.holonomic() ? std::clamp(vy_mm_s, -p_.max_speed_mm_s, p_.max_speed_mm_s) : 0.0;
  cmd_.wz_rad_s = std::clamp(wz_rad_s, -p_.max_yaw_rate_rad_s, p_.max_yaw_rate_rad_s);
}

const BaseCommand& VesController::brakeStep(double dt) {
  const double lin = std::hypot(cmd_.vx_mm_s, cmd_.vy_mm_s), yaw = std::abs(cmd_.wz_rad_s);
  double drop = 1;  // the share of the command removed this step
  if (lin > 0) drop = std::min(drop, p_.max_acceleration_mm_s2 * dt / lin);
  if (yaw > 0) drop = std::min(drop, p_.max_yaw_acceleration_rad_s2 * dt / yaw);
  const double keep = std::isfinite(drop) && dt > 0 ? std::clamp(1 - drop, 0.0, 1.0) : 0.0;
  cmd_.vx_mm_s *= keep, cmd_.vy_mm_s *= keep, cmd_.wz_rad_s *= keep;
  cmd_.decoupling *= keep;
  cmd_.stopped = true;
  return cmd_;
}

bool VesController::personStopped(const ArmPoints& arm, double dt) {
  const PersonStopParams& p = p_.person_stop;
  if (arm.led && !was_led_) walked_ = stood_ = false, still_for_s_ = walking_for_s_ = 0;  // taken by the hand again
  was_led_ = arm.led;
  const double v = arm.led_speed_mm_s;
  state_.pull_in_place = false;
  if (!p.enabled || std::isnan(v)) return stood_ = false;
  const bool walks = !(v < p.walk_speed_mm_s);  // +inf too
  // The hand in the world: the person's own motion, not the platform's under a still person.
  const double c = std::cos(odo_.yaw_rad), s = std::sin(odo_.yaw_rad);
  const double hx = odo_.x_mm + c * arm.hand.x() - s * arm.hand.y(), hy = odo_.y_mm + s * arm.hand.x() + c * arm.hand.y();
  if (walks && walking_for_s_ == 0) walk_from_x_mm_ = hx, walk_from_y_mm_ = hy;
  walking_for_s_ = walks ? walking_for_s_ + std::max(dt, 0.0) : 0.0;
  const double moved_mm = std::hypot(hx - walk_from_x_mm_, hy - walk_from_y_mm_);
  const bool long_enough = walks && walking_for_s_ >= p.walk_s;
  walked_ = walked_ || (long_enough && moved_mm >= p.walk_mm);  // NaN: no walk
  state_.pull_in_place = long_enough && !walked_;
  state_.pull_s = walking_for_s_, state_.pull_moved_mm = moved_mm;
  still_for_s_ = v < p.still_speed_mm_s ? still_for_s_ + std::max(dt, 0.0) : 0.0;
  // Standing latches until they walk again: a hand drifting slower than a walk does not restart it.
  stood_ = !walks && (stood_ || (walked_ && still_for_s_ >= p.still_s));
  return stood_;
}

const BaseCommand& VesController::step(const ArmPoints& arm, const Ranges& scan, double dt) {
  const double L_SB = p_.shoulder_base_mm;
  const double phi1 = phi1Of(arm, L_SB), l2 = l2Of(arm, L_SB), phi3 = phi3Of(arm);
  const bool arm_ok = std::isfinite(phi1) && std::isfinite(l2) && std::isfinite(phi3) && arm.hand.allFinite();
  state_.scan_stale = !scan.fresh;
  if (scan.fresh) beams_.update(scan);  // once per step, for the repulsion and the hard stage
  // The platform's motion since the last step (its last command), then each new scan once.
  if (dt > 0) odo_.move(cmd_.vx_mm_s, cmd_.vy_mm_s, cmd_.wz_rad_s, dt), clock_s_ += dt;
  if (scan.fresh && scan.sequence != last_scan_) {
    last_scan_ = scan.sequence;
    if (p_.moving.enabled) motion_.update(scan, &beams_, p_.moving, clock_s_ - scan.age_s, odo_);
    state_.moving_points = static_cast<int>(motion_.moving().size());
    if (state_.moving_points > 0) moving_seen_s_ = clock_s_;
    if (p_.memory.enabled) {
      memory_.add(scan, &beams_, clock_s_ - scan.age_s, odo_);
      memory_.unseen(scan, clock_s_, odo_);
    }
  }
  double vx = 0, vy = 0, wz = 0;
  state_.held_for_arm = arm_ok && !arm.following;
  state_.not_led = arm_ok && !arm.led;
  state_.person_stopped = personStopped(arm, dt) && arm_ok;
  // Out-walked: the arm reports the led hand beyond its reach for after_s; it stays so for hold_s
  // after the last such report (the report flickers at the limit), not once nobody holds the hand.
  const bool beyond = arm_ok && arm.led && arm.beyond_reach;
  beyond_for_s_ = beyond ? beyond_for_s_ + std::max(dt, 0.0) : 0.0;
  if (p_.outwalked.enabled && beyond_for_s_ > 0 && beyond_for_s_ >= p_.outwalked.after_s) outwalked_until_s_ = clock_s_ + p_.outwalked.hold_s;
  state_.outwalked = arm_ok && arm.led && clock_s_ < outwalked_until_s_;
  if (!arm_ok || !scan.fresh || !(dt > 0)) {
    // Controlled stop: decelerate within the platform's limits, forget the VES velocities.
    s1_ = s2_ = s3_ = {};
    cmd_.stopped = true;
  } else if (state_.held_for_arm || state_.not_led || state_.person_stopped) {
    // The arm cannot hold the hand, nobody leads it, or the person stands: decelerate to rest (the
    // springs start again from rest); never drive from an arm that does not follow, nor on after
    // the person stops.
    s1_ = s2_ = s3_ = {};
    cmd_.stopped = false;
    state_.phi1 = phi1, state_.l2 = l2, state_.phi3 = phi3;
  } else {
    cmd_.stopped = false;
    const Repulsion rep = repulsion(p_.ds, L_SB, scan, &beams_, std::atan2(arm.hand.y(), arm.hand.x()));
    state_.invalid_ranges = rep.invalid;
    state_.m1 = p_.holonomic() ? 0.0 : rep.m1;  // Eq 6.31: no moment on a holonomic platform
    state_.f2 = rep.f2;
    state_.f_way = rep.f_way;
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
  // Out-walked: the springs' direction at the platform's top speed (the yaw rate scaled alike, within
  // its limit, so the path keeps its curvature). Only from a clear direction (> 10 mm/s), on open
  // floor (no repulsion, the guard did not limit the last step: near obstacles the VES's own speeds
  // hold) and while the person commands the hand faster than the platform goes (not once they slow).
  const double going = std::hypot(cmd_.vx_mm_s, cmd_.vy_mm_s);
  const bool open_floor = state_.m1 == 0 && state_.f2 == 0 && state_.f_lateral == 0 && !state_.guard_limited;
  if (state_.outwalked && p_.outwalked.top_speed && open_floor && arm.led_speed_mm_s > going) {
    const double v = std::hypot(vx, vy);
    if (v > 10) {
      double k = p_.max_speed_mm_s / v;
      if (std::abs(wz) > 0) k = std::min(k, p_.max_yaw_rate_rad_s / std::abs(wz));
      k = std::max(k, 1.0);
      vx *= k, vy *= k, wz *= k;
    }
  }
  // An arm that achieves only part of its task is dragged by the platform (its joints cannot cancel
  // the platform's share): slow down by as much, and speed up again only gradually.
  const double scale = std::isfinite(arm.platform_scale) ? std::clamp(arm.platform_scale, 0.0, 1.0) : 0.0;
  follow_ = dt > 0 ? std::min(scale, follow_ + p_.follow_recovery_1_s * dt) : follow_;
  state_.follow_scale = follow_;
  vx *= follow_, vy *= follow_, wz *= follow_;
  // Something moved near the platform lately: it may have walked into the blind zone behind the
  // laser unseen, so no backing up.
  const bool no_reverse = vx < 0 && clock_s_ - moving_seen_s_ < p_.moving.no_reverse_s;
  if (no_reverse) vx = 0, vy = p_.holonomic() ? 0.0 : vy;
  // The hard stage: speed along the motion within the braking distance to the corridor's nearest
  // point (held for one period, then braking at the platform's deceleration): the scan's points,
  // moving ones as far as they could reach, and what it saw where it cannot see now (a corridor
  // sideways or back reaches into the blind zone).
  const bool moves = std::abs(vx) + std::abs(vy) > 0;
  state_.guard_limited = no_reverse;
  state_.guard_limited |= scan.fresh && platformGuard(p_, scan, &beams_, dt, vx, vy, state_.free_ahead_mm,
                                                     p_.moving.enabled ? &motion_.moving() : nullptr,
                                                     p_.memory.enabled && moves ? &memory_.unseenAt(odo_) : nullptr);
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
  state_.past_limits = past;
  state_.advice = (near & kPhi1Low) && (near & kL2High) && strong   ? Advice::MoveRight
                  : (near & kPhi1High) && (near & kL2High) && strong ? Advice::MoveLeft
                  : past || state_.outwalked                         ? Advice::SlowDown
                                                                     : Advice::None;
  return cmd_;
}

}  // namespace phri::base
