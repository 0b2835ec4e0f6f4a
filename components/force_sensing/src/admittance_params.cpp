#include "phri/force_sensing/admittance_params.hpp"

namespace phri::force {

int twistAxisIndex(const std::string& a) {
  static constexpr const char* kAxes[6] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int i = 0; i < 6; ++i)
    if (a == kAxes[i]) return i;
  return -1;
}

template <class A>
void AdmittanceParams::fields(A& r) {
  r.optional("axes", axes);
  r.optional("deadband_n", deadband_n);
  r.optional("deadband_nm", deadband_nm);
  r.optional("gain_mm_s_per_n", gain_mm_s_per_n);
  r.optional("gain_rad_s_per_nm", gain_rad_s_per_nm);
  r.optional("max_speed_mm_s", max_speed_mm_s);
  r.optional("max_rate_rad_s", max_rate_rad_s);
  r.optional("time_constant_s", time_constant_s);
  r.optional("limit_gain_scale", limit_gain_scale);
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
    requireThat(is, twistAxisIndex(axes[i]) >= 0, "axes",
                "entry " + std::to_string(i) + ": expected one of vx vy vz wx wy wz, got '" + axes[i] + "'");
  requireThat(is, deadband_n >= 0 && deadband_nm >= 0, "deadband_n", "expected deadbands >= 0");
  requireThat(is, gain_mm_s_per_n >= 0 && gain_rad_s_per_nm >= 0, "gain_mm_s_per_n", "expected gains >= 0");
  requireThat(is, max_speed_mm_s > 0 && max_rate_rad_s > 0, "max_speed_mm_s", "expected limits > 0");
  requireThat(is, time_constant_s >= 0, "time_constant_s", "expected >= 0, got " + formatNumber(time_constant_s));
  requireThat(is, limit_gain_scale > 0 && limit_gain_scale <= 1, "limit_gain_scale",
              "expected in (0, 1], got " + formatNumber(limit_gain_scale));
  requireThat(is, force_axis.empty() || force_axis == "fx" || force_axis == "fy" || force_axis == "fz", "force_axis",
              "expected fx, fy, fz or empty, got '" + force_axis + "'");
  requireThat(is, force_max_speed_mm_s > 0, "force_max_speed_mm_s", "expected > 0, got " + formatNumber(force_max_speed_mm_s));
  return is;
}

PHRI_CONFIG_FIELDS(AdmittanceParams)

}  // namespace phri::force
