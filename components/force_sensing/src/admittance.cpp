#include "phri/force_sensing/admittance.hpp"

#include <algorithm>
#include <cmath>

namespace phri::force {

namespace {
double deadband(double x, double band) { return std::copysign(std::max(0.0, std::abs(x) - band), x); }
}  // namespace


Admittance::Admittance(const AdmittanceParams& p) : p_(p) {
  for (const auto& a : p_.axes) {
    const int i = twistAxisIndex(a);
    if (i >= 0) mask_ |= static_cast<std::uint8_t>(1u << i);
  }
  if (!p_.force_axis.empty()) {
    force_axis_ = p_.force_axis[1] - 'x';
    mask_ |= static_cast<std::uint8_t>(1u << force_axis_);
  }
}

const Twist& Admittance::step(const Wrench& w, bool fresh, double dt, bool at_limits) {
  if (!fresh || !w.allFinite() || !(dt > 0)) {
    v_.setZero();  // no trustworthy force: no force-derived motion
    return v_;
  }
  Twist target = Twist::Zero();
  for (int i = 0; i < 6; ++i) {
    if (!(mask_ & (1u << i))) continue;
    if (i == force_axis_) {
      // The surface pushes the tool along +axis with the contact force: below the setpoint, move
      // toward the surface (along -axis); above it, back off.
      target[i] = std::clamp(p_.force_gain_mm_s_per_n * (w[i] - p_.force_setpoint_n), -p_.force_max_speed_mm_s,
                             p_.force_max_speed_mm_s);
    } else if (i < 3) {
      target[i] = (at_limits ? p_.limit_gain_scale : 1.0) * p_.gain_mm_s_per_n * deadband(w[i], p_.deadband_n);
    } else {
      target[i] = p_.gain_rad_s_per_nm * deadband(w[i], p_.deadband_nm);
    }
  }
  // Saturation of the free axes by norm, not per axis (per axis, a diagonal pull reached sqrt(3)
  // times the limit): the direction of the person's pull is kept.
  const auto saturate = [&](int from, double max) {
    double n2 = 0;
    for (int i = from; i < from + 3; ++i)
      if ((mask_ & (1u << i)) && i != force_axis_) n2 += target[i] * target[i];
    if (n2 <= max * max) return;
    const double k = max / std::sqrt(n2);
    for (int i = from; i < from + 3; ++i)
      if (i != force_axis_) target[i] *= k;
  };
  saturate(0, p_.max_speed_mm_s);
  saturate(3, p_.max_rate_rad_s);
  // Virtual mass: first-order lag toward the damper's velocity (exact discretisation).
  const double a = p_.time_constant_s > 0 ? 1.0 - std::exp(-dt / p_.time_constant_s) : 1.0;
  v_ += a * (target - v_);
  for (int i = 0; i < 6; ++i)
    if (!(mask_ & (1u << i))) v_[i] = 0;
  return v_;
}

}  // namespace phri::force
