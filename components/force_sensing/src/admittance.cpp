#include "phri/force_sensing/admittance.hpp"

#include <algorithm>
#include <cmath>

namespace phri::force {

namespace {
constexpr const char* kAxes[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
int axisIndex(const std::string& a) {
  for (int i = 0; i < 6; ++i)
    if (a == kAxes[i]) return i;
  return -1;
}
double deadband(double x, double band) { return std::copysign(std::max(0.0, std::abs(x) - band), x); }
}  // namespace

void AdmittanceParams::read(config::Reader& r) {
  r.optional("axes", axes);
  r.optional("deadband_n", deadband_n);
  r.optional("deadband_nm", deadband_nm);
  r.optional("gain_mm_s_per_n", gain_mm_s_per_n);
  r.optional("gain_rad_s_per_nm", gain_rad_s_per_nm);
  r.optional("max_speed_mm_s", max_speed_mm_s);
  r.optional("max_rate_rad_s", max_rate_rad_s);
  r.optional("time_constant_s", time_constant_s);
  r.optional("force_axis", force_axis);
  r.optional("force_setpoint_n", force_setpoint_n);
  r.optional("force_gain_mm_s_per_n", force_gain_mm_s_per_n);
  r.optional("force_max_speed_mm_s", force_max_speed_mm_s);
}

config::Issues AdmittanceParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  for (std::size_t i = 0; i < axes.size(); ++i)
    requireThat(is, axisIndex(axes[i]) >= 0, "axes",
                "entry " + std::to_string(i) + ": expected one of vx vy vz wx wy wz, got '" + axes[i] + "'");
  requireThat(is, deadband_n >= 0 && deadband_nm >= 0, "deadband_n", "expected deadbands >= 0");
  requireThat(is, gain_mm_s_per_n >= 0 && gain_rad_s_per_nm >= 0, "gain_mm_s_per_n", "expected gains >= 0");
  requireThat(is, max_speed_mm_s > 0 && max_rate_rad_s > 0, "max_speed_mm_s", "expected limits > 0");
  requireThat(is, time_constant_s >= 0, "time_constant_s", "expected >= 0, got " + formatNumber(time_constant_s));
  requireThat(is, force_axis.empty() || force_axis == "fx" || force_axis == "fy" || force_axis == "fz", "force_axis",
              "expected fx, fy, fz or empty, got '" + force_axis + "'");
  requireThat(is, force_max_speed_mm_s > 0, "force_max_speed_mm_s", "expected > 0, got " + formatNumber(force_max_speed_mm_s));
  return is;
}

Admittance::Admittance(const AdmittanceParams& p) : p_(p) {
  for (const auto& a : p_.axes) {
    const int i = axisIndex(a);
    if (i >= 0) mask_ |= static_cast<std::uint8_t>(1u << i);
  }
  if (!p_.force_axis.empty()) {
    force_axis_ = p_.force_axis[1] - 'x';
    mask_ |= static_cast<std::uint8_t>(1u << force_axis_);
  }
}

const Twist& Admittance::step(const Wrench& w, bool fresh, double dt) {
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
      target[i] = std::clamp(p_.gain_mm_s_per_n * deadband(w[i], p_.deadband_n), -p_.max_speed_mm_s, p_.max_speed_mm_s);
    } else {
      target[i] =
          std::clamp(p_.gain_rad_s_per_nm * deadband(w[i], p_.deadband_nm), -p_.max_rate_rad_s, p_.max_rate_rad_s);
    }
  }
  // Virtual mass: first-order lag toward the damper's velocity (exact discretisation).
  const double a = p_.time_constant_s > 0 ? 1.0 - std::exp(-dt / p_.time_constant_s) : 1.0;
  v_ += a * (target - v_);
  for (int i = 0; i < 6; ++i)
    if (!(mask_ & (1u << i))) v_[i] = 0;
  return v_;
}

}  // namespace phri::force
