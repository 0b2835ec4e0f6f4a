#include "phri/base_control/ves_params.hpp"

namespace phri::base {

using config::formatNumber;
using config::requireThat;

template <class A>
void SpringParams::fields(A& r) {
  r.required("min", min);
  r.required("max", max);
  r.required("rest", rest);
  r.optional("sigma_f", sigma_f);
  r.optional("lambda_e", lambda_e);
  r.optional("kappa_e", kappa_e);
  r.optional("sigma_e", sigma_e);
  r.optional("lambda_m", lambda_m);
  r.optional("sigma_m", sigma_m);
  r.optional("low", low);
  r.optional("high", high);
}
config::Issues SpringParams::validate() const {
  config::Issues is;
  requireThat(is, min < rest && rest < max, "rest",
              "expected min < rest < max, got " + formatNumber(min) + ", " + formatNumber(rest) + ", " + formatNumber(max));
  requireThat(is, sigma_f > 0 && sigma_e > 0 && sigma_m > 0, "sigma_f", "expected sigma_f, sigma_e, sigma_m > 0");
  requireThat(is, lambda_e > 0 && kappa_e >= 0 && lambda_m > 0, "lambda_e", "expected lambda_e > 0, kappa_e >= 0, lambda_m > 0");
  requireThat(is, min <= low && low <= high && high <= max, "low", "expected min <= low <= high <= max");
  return is;
}

template <class A>
void DsParams::fields(A& r) {
  r.optional("sectors", sectors);
  r.optional("beta1", beta1);
  r.optional("beta2_mm", beta2_mm);
  r.optional("robot_radius_mm", robot_radius_mm);
  r.optional("kappa", kappa);
  r.optional("d_mm", d_mm);
  r.optional("delta_theta_rad", delta_theta_rad);
  r.optional("range_cutoff_mm", range_cutoff_mm);
}
config::Issues DsParams::validate() const {
  config::Issues is;
  requireThat(is, sectors >= 1 && sectors <= 4096, "sectors", "expected 1..4096, got " + std::to_string(sectors));
  requireThat(is, beta1 >= 0 && beta2_mm > 0 && kappa >= 0 && d_mm > 0, "beta2_mm",
              "expected beta1, kappa >= 0 and beta2_mm, d_mm > 0");
  requireThat(is, robot_radius_mm > 0, "robot_radius_mm", "expected > 0, got " + formatNumber(robot_radius_mm));
  return is;
}

template <class A>
void VesParams::fields(A& r) {
  r.optional("platform", platform);
  r.optional("shoulder_base_mm", shoulder_base_mm);
  r.optional("phi1", phi1);
  r.optional("l2", l2);
  r.optional("phi3", phi3);
  r.optional("ds", ds);
  r.optional("f2_high", f2_high);
  r.optional("max_speed_mm_s", max_speed_mm_s);
  r.optional("max_yaw_rate_rad_s", max_yaw_rate_rad_s);
  r.optional("max_acceleration_mm_s2", max_acceleration_mm_s2);
  r.optional("max_yaw_acceleration_rad_s2", max_yaw_acceleration_rad_s2);
  r.optional("scan_timeout_s", scan_timeout_s);
  r.optional("guard_margin_mm", guard_margin_mm);
  r.optional("stop_when_not_led", stop_when_not_led);
  r.optional("max_reverse_mm_s", max_reverse_mm_s);
}
config::Issues VesParams::validate() const {
  config::Issues is;
  requireThat(is, shoulder_base_mm > 0, "shoulder_base_mm", "expected > 0, got " + formatNumber(shoulder_base_mm));
  for (auto [key, s] : {std::pair<const char*, const SpringParams*>{"phi1", &phi1}, {"l2", &l2}, {"phi3", &phi3}})
    for (auto i : s->validate()) is.push_back({std::string(key) + "." + i.key, i.message});
  for (auto i : ds.validate()) is.push_back({"ds." + i.key, i.message});
  requireThat(is, max_speed_mm_s > 0 && max_yaw_rate_rad_s > 0 && max_acceleration_mm_s2 > 0 &&
                      max_yaw_acceleration_rad_s2 > 0, "max_speed_mm_s", "expected platform limits > 0");
  requireThat(is, scan_timeout_s > 0, "scan_timeout_s", "expected > 0, got " + formatNumber(scan_timeout_s));
  requireThat(is, guard_margin_mm >= 0, "guard_margin_mm", "expected >= 0, got " + formatNumber(guard_margin_mm));
  requireThat(is, max_reverse_mm_s >= 0, "max_reverse_mm_s", "expected >= 0, got " + formatNumber(max_reverse_mm_s));
  return is;
}

PHRI_CONFIG_FIELDS(SpringParams)
PHRI_CONFIG_FIELDS(DsParams)
PHRI_CONFIG_FIELDS(VesParams)

}  // namespace phri::base
