#include "phri/sim/bh8.hpp"

#include <algorithm>
#include <cmath>

namespace phri::sim {

template <class A>
void Bh8Params::fields(A& r) {
  r.optional("finger_max_rad", finger_max_rad);
  r.optional("close_speed_rad_s", close_speed_rad_s);
  r.optional("open_speed_rad_s", open_speed_rad_s);
  r.optional("spread_max_rad", spread_max_rad);
  r.optional("spread_speed_rad_s", spread_speed_rad_s);
  r.optional("contact_stiffness_per_rad", contact_stiffness_per_rad);
  r.optional("stall_strain", stall_strain);
  r.optional("open_diameter_mm", open_diameter_mm);
}

config::Issues Bh8Params::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, finger_max_rad > 0 && finger_max_rad <= 3.2, "finger_max_rad", "expected in (0, 3.2], got " + formatNumber(finger_max_rad));
  requireThat(is, close_speed_rad_s > 0 && open_speed_rad_s > 0 && spread_speed_rad_s > 0, "close_speed_rad_s",
              "expected speeds > 0");
  requireThat(is, spread_max_rad > 0 && spread_max_rad <= 3.2, "spread_max_rad", "expected in (0, 3.2], got " + formatNumber(spread_max_rad));
  requireThat(is, contact_stiffness_per_rad > 0, "contact_stiffness_per_rad", "expected > 0");
  requireThat(is, stall_strain > 0 && stall_strain <= 1, "stall_strain", "expected in (0, 1], got " + formatNumber(stall_strain));
  requireThat(is, open_diameter_mm > 0, "open_diameter_mm", "expected > 0");
  return is;
}
PHRI_CONFIG_FIELDS(Bh8Params)

void Bh8Sim::command(GripperAction a, double spread_rad) {
  if (a == GripperAction::Spread) {
    spread_target_ = std::clamp(std::isfinite(spread_rad) ? spread_rad : s_.spread_rad, 0.0, p_.spread_max_rad);
    return;
  }
  action_ = a;
  if (a == GripperAction::Open) s_.stalled = {}, s_.grasped = false;
  if (a == GripperAction::Stop) spread_target_.reset();
}

double Bh8Sim::contactAngle(double diameter_mm) const {
  return p_.finger_max_rad * std::clamp(1.0 - diameter_mm / p_.open_diameter_mm, 0.0, 1.0);
}

void Bh8Sim::step(double dt, std::optional<double> handle_diameter_mm) {
  if (!(dt > 0)) return;
  const std::optional<double> contact = handle_diameter_mm ? std::optional<double>(contactAngle(*handle_diameter_mm)) : std::nullopt;
  bool moving = false;
  for (std::size_t i = 0; i < 3; ++i) {
    double& q = s_.finger_rad[i];
    const double before = q;
    if (action_ == GripperAction::Close && !s_.stalled[i]) q = std::min(p_.finger_max_rad, q + p_.close_speed_rad_s * dt);
    if (action_ == GripperAction::Open) q = std::max(0.0, q - p_.open_speed_rad_s * dt);
    // Against the handle: the finger cannot pass it by more than the stall deflection.
    const double strain = contact ? std::max(0.0, q - *contact) * p_.contact_stiffness_per_rad : 0.0;
    if (contact && strain >= p_.stall_strain) {
      q = *contact + p_.stall_strain / p_.contact_stiffness_per_rad;
      s_.stalled[i] = action_ == GripperAction::Close || s_.stalled[i];
    }
    if (!contact) s_.stalled[i] = false;
    s_.strain[i] = contact ? std::min(1.0, std::max(0.0, q - *contact) * p_.contact_stiffness_per_rad) : 0.0;
    moving |= q != before;
  }
  if (spread_target_) {
    const double d = *spread_target_ - s_.spread_rad, step = p_.spread_speed_rad_s * dt;
    s_.spread_rad = std::abs(d) <= step ? *spread_target_ : s_.spread_rad + std::copysign(step, d);
    moving |= d != 0;
    if (s_.spread_rad == *spread_target_) spread_target_.reset();
  }
  s_.grasped = contact && s_.stalled[0] && s_.stalled[1] && s_.stalled[2];
  s_.moving = moving;
}

}  // namespace phri::sim
