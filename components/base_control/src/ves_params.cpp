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
  r.optional("moving", moving);
  r.optional("memory", memory);
  r.optional("stop_when_not_led", stop_when_not_led);
  r.optional("person_stop", person_stop);
  r.optional("outwalked", outwalked);
  r.optional("follow_recovery_1_s", follow_recovery_1_s);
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
  for (auto i : moving.validate()) is.push_back({"moving." + i.key, i.message});
  for (auto i : memory.validate()) is.push_back({"memory." + i.key, i.message});
  requireThat(is, follow_recovery_1_s > 0, "follow_recovery_1_s", "expected > 0, got " + formatNumber(follow_recovery_1_s));
  for (auto i : person_stop.validate()) is.push_back({"person_stop." + i.key, i.message});
  for (auto i : outwalked.validate()) is.push_back({"outwalked." + i.key, i.message});
  requireThat(is, max_reverse_mm_s >= 0, "max_reverse_mm_s", "expected >= 0, got " + formatNumber(max_reverse_mm_s));
  return is;
}

template <class A>
void ScanMotionParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("baseline_s", baseline_s);
  r.optional("static_mm", static_mm);
  r.optional("max_speed_mm_s", max_speed_mm_s);
  r.optional("search_beams", search_beams);
  r.optional("segment_mm", segment_mm);
  r.optional("range_mm", range_mm);
  r.optional("no_reverse_s", no_reverse_s);
  r.optional("assumed_speed_mm_s", assumed_speed_mm_s);
}

config::Issues ScanMotionParams::validate() const {
  config::Issues is;
  requireThat(is, baseline_s > 0 && baseline_s <= 1, "baseline_s", "expected in (0, 1], got " + formatNumber(baseline_s));
  requireThat(is, static_mm > 0, "static_mm", "expected > 0, got " + formatNumber(static_mm));
  requireThat(is, max_speed_mm_s * baseline_s > static_mm, "max_speed_mm_s",
              "expected max_speed_mm_s * baseline_s > static_mm (" + formatNumber(static_mm) + "), got " +
                  formatNumber(max_speed_mm_s * baseline_s));
  requireThat(is, search_beams >= 1 && search_beams <= 100, "search_beams", "expected in [1, 100], got " + std::to_string(search_beams));
  requireThat(is, range_mm > 0, "range_mm", "expected > 0, got " + formatNumber(range_mm));
  requireThat(is, segment_mm >= 0, "segment_mm", "expected >= 0, got " + formatNumber(segment_mm));
  requireThat(is, assumed_speed_mm_s >= 0, "assumed_speed_mm_s", "expected >= 0, got " + formatNumber(assumed_speed_mm_s));
  requireThat(is, no_reverse_s >= 0, "no_reverse_s", "expected >= 0, got " + formatNumber(no_reverse_s));
  return is;
}

template <class A>
void ScanMemoryParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("range_mm", range_mm);
  r.optional("keep_s", keep_s);
  r.optional("cell_mm", cell_mm);
}

config::Issues ScanMemoryParams::validate() const {
  config::Issues is;
  requireThat(is, range_mm > 0, "range_mm", "expected > 0, got " + formatNumber(range_mm));
  requireThat(is, keep_s > 0, "keep_s", "expected > 0, got " + formatNumber(keep_s));
  requireThat(is, cell_mm >= 10 && cell_mm <= range_mm / 2, "cell_mm",
              "expected in [10, range_mm / 2], got " + formatNumber(cell_mm));
  return is;
}

template <class A>
void PersonStopParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("still_speed_mm_s", still_speed_mm_s);
  r.optional("still_s", still_s);
  r.optional("walk_speed_mm_s", walk_speed_mm_s);
  r.optional("walk_s", walk_s);
  r.optional("walk_mm", walk_mm);
}

config::Issues PersonStopParams::validate() const {
  config::Issues is;
  requireThat(is, still_speed_mm_s > 0, "still_speed_mm_s", "expected > 0, got " + formatNumber(still_speed_mm_s));
  requireThat(is, walk_speed_mm_s > still_speed_mm_s, "walk_speed_mm_s",
              "expected > still_speed_mm_s (" + formatNumber(still_speed_mm_s) + "), got " + formatNumber(walk_speed_mm_s));
  requireThat(is, still_s >= 0 && still_s <= 5, "still_s", "expected in [0, 5], got " + formatNumber(still_s));
  requireThat(is, walk_s >= 0 && walk_s <= 5, "walk_s", "expected in [0, 5], got " + formatNumber(walk_s));
  requireThat(is, walk_mm >= 0 && walk_mm <= 1000, "walk_mm", "expected in [0, 1000], got " + formatNumber(walk_mm));
  return is;
}

template <class A>
void OutwalkedParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("after_s", after_s);
  r.optional("hold_s", hold_s);
  r.optional("top_speed", top_speed);
}

config::Issues OutwalkedParams::validate() const {
  config::Issues is;
  requireThat(is, after_s >= 0 && after_s <= 5, "after_s", "expected in [0, 5], got " + formatNumber(after_s));
  requireThat(is, hold_s >= 0 && hold_s <= 10, "hold_s", "expected in [0, 10], got " + formatNumber(hold_s));
  return is;
}

PHRI_CONFIG_FIELDS(SpringParams)
PHRI_CONFIG_FIELDS(DsParams)
PHRI_CONFIG_FIELDS(ScanMotionParams)
PHRI_CONFIG_FIELDS(ScanMemoryParams)
PHRI_CONFIG_FIELDS(PersonStopParams)
PHRI_CONFIG_FIELDS(OutwalkedParams)
PHRI_CONFIG_FIELDS(VesParams)

}  // namespace phri::base
