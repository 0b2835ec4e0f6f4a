// YAML sections of the arm controller: every key optional (defaults in code, Table C.1 where
// they work), every value range-checked.
#include "phri/arm_control/params.hpp"

namespace phri::arm {
const char* toString(Mode m) {
  switch (m) {
    case Mode::Hold: return "hold";
    case Mode::HandVelocity: return "hand_velocity";
    case Mode::TargetTracking: return "target_tracking";
    case Mode::JointMove: return "joint_move";
  }
  return "unknown";
}

using config::formatNumber;
using config::requireThat;

namespace {
void positive(config::Issues& is, double v, const char* key) {
  requireThat(is, v > 0, key, "expected > 0, got " + formatNumber(v));
}
}  // namespace

template <class A>
void JointLimitParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("k_j1", k_j1);
  r.optional("k_j2", k_j2);
  r.optional("k_j3_rad_s", k_j3_rad_s);
  r.optional("k_j4", k_j4);
  r.optional("mid_range_weight", mid_range_weight);
}
config::Issues JointLimitParams::validate() const {
  config::Issues is;
  // A negative gain drives the joints into their limits (-0.4 took Fig 4.8's clearance to -64 mm).
  requireThat(is, k_j1 >= 0, "k_j1", "expected >= 0, got " + formatNumber(k_j1));
  positive(is, k_j2, "k_j2");
  positive(is, k_j3_rad_s, "k_j3_rad_s");
  positive(is, k_j4, "k_j4");
  requireThat(is, mid_range_weight >= 0 && mid_range_weight <= 1, "mid_range_weight",
              "expected a value in [0, 1], got " + formatNumber(mid_range_weight));
  return is;
}

template <class A>
void SingularityParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("k_s1_rad_s", k_s1_rad_s);
  r.optional("k_s2", k_s2);
}
config::Issues SingularityParams::validate() const {
  config::Issues is;
  positive(is, k_s1_rad_s, "k_s1_rad_s");
  positive(is, k_s2, "k_s2");
  return is;
}

template <class A>
void ObstacleParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("k_off_mm", k_off_mm);
  r.optional("k_r1", k_r1);
  r.optional("k_r2_mm", k_r2_mm);
  r.optional("k_o3_rad_s", k_o3_rad_s);
  r.optional("k_o4", k_o4);
  r.optional("segment_se", segment_se);
  r.optional("segment_ew", segment_ew);
  r.optional("segment_wh", segment_wh);
  r.optional("point_e", point_e);
  r.optional("point_w", point_w);
  r.optional("priority", priority);
  r.optional("infinite_line", infinite_line);
  r.optional("printed_eq_4_32", printed_eq_4_32);
}
config::Issues ObstacleParams::validate() const {
  config::Issues is;
  positive(is, k_off_mm, "k_off_mm");
  positive(is, k_r1, "k_r1");
  positive(is, k_r2_mm, "k_r2_mm");
  positive(is, k_o3_rad_s, "k_o3_rad_s");
  positive(is, k_o4, "k_o4");
  return is;
}

template <class A>
void ClearanceParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("link_radius_mm", link_radius_mm);
  r.optional("safety_margin_mm", safety_margin_mm);
  r.optional("influence_mm", influence_mm);
  r.optional("approach_speed_mm_s", approach_speed_mm_s);
  r.optional("obstacles_per_segment", obstacles_per_segment);
  r.optional("filter_time_s", filter_time_s);
}
config::Issues ClearanceParams::validate() const {
  config::Issues is;
  requireThat(is, link_radius_mm >= 0 && link_radius_mm <= 1000, "link_radius_mm",
              "expected a value in [0, 1000], got " + formatNumber(link_radius_mm));
  requireThat(is, safety_margin_mm >= 0 && safety_margin_mm <= 1000, "safety_margin_mm",
              "expected a value in [0, 1000], got " + formatNumber(safety_margin_mm));
  requireThat(is, influence_mm > safety_margin_mm && influence_mm <= 2000, "influence_mm",
              "expected a value in (safety_margin_mm, 2000], got " + formatNumber(influence_mm));
  requireThat(is, approach_speed_mm_s > 0 && approach_speed_mm_s <= 5000, "approach_speed_mm_s",
              "expected a value in (0, 5000], got " + formatNumber(approach_speed_mm_s));
  requireThat(is, obstacles_per_segment >= 1 && obstacles_per_segment <= 4, "obstacles_per_segment",
              "expected a value in [1, 4], got " + std::to_string(obstacles_per_segment));
  requireThat(is, filter_time_s >= 0 && filter_time_s <= 1, "filter_time_s",
              "expected a value in [0, 1], got " + formatNumber(filter_time_s));
  return is;
}

template <class A>
void ReachParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("max_fraction", max_fraction);
  r.optional("influence_mm", influence_mm);
  r.optional("gain_1_s", gain_1_s);
  r.optional("beyond_speed_mm_s", beyond_speed_mm_s);
}
config::Issues ReachParams::validate() const {
  config::Issues is;
  requireThat(is, max_fraction > 0.5 && max_fraction < 1, "max_fraction",
              "expected a value in (0.5, 1), got " + formatNumber(max_fraction));
  requireThat(is, influence_mm > 0 && influence_mm <= 500, "influence_mm",
              "expected a value in (0, 500], got " + formatNumber(influence_mm));
  requireThat(is, gain_1_s > 0 && gain_1_s <= 100, "gain_1_s", "expected a value in (0, 100], got " + formatNumber(gain_1_s));
  requireThat(is, beyond_speed_mm_s >= 0, "beyond_speed_mm_s", "expected >= 0, got " + formatNumber(beyond_speed_mm_s));
  return is;
}

template <class A>
void ObstacleFilterParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("k_f1_s", k_f1_s);
  r.optional("k_f2", k_f2);
}
config::Issues ObstacleFilterParams::validate() const {
  config::Issues is;
  requireThat(is, k_f1_s >= 0, "k_f1_s", "expected >= 0, got " + formatNumber(k_f1_s));
  positive(is, k_f2, "k_f2");
  return is;
}

template <class A>
void HardLimitParams::fields(A& r) {
  r.optional("enabled", enabled);
  r.optional("position_margin_rad", position_margin_rad);
}
config::Issues HardLimitParams::validate() const {
  config::Issues is;
  config::requireThat(is, position_margin_rad >= 0 && position_margin_rad <= 0.1, "position_margin_rad",
                      "expected 0 to 0.1, got " + config::formatNumber(position_margin_rad));
  return is;
}

template <class A>
void TaskParams::fields(A& r) {
  r.optional("target_gain_1_s", target_gain_1_s);
  r.optional("target_max_speed_mm_s", target_max_speed_mm_s);
  r.optional("joint_move_gain_1_s", joint_move_gain_1_s);
  r.optional("joint_move_speed_fraction", joint_move_speed_fraction);
  r.optional("tracking_gain_1_s", tracking_gain_1_s);
  r.optional("tracking_max_error_mm", tracking_max_error_mm);
  r.optional("tracking_max_error_rad", tracking_max_error_rad);
  r.optional("hand_max_speed_mm_s", hand_max_speed_mm_s);
  r.optional("hand_max_rate_rad_s", hand_max_rate_rad_s);
  r.optional("absurd_speed_mm_s", absurd_speed_mm_s);
  r.optional("absurd_rate_rad_s", absurd_rate_rad_s);
}
config::Issues TaskParams::validate() const {
  config::Issues is;
  positive(is, target_gain_1_s, "target_gain_1_s");
  positive(is, target_max_speed_mm_s, "target_max_speed_mm_s");
  positive(is, joint_move_gain_1_s, "joint_move_gain_1_s");
  requireThat(is, joint_move_speed_fraction > 0 && joint_move_speed_fraction <= 1, "joint_move_speed_fraction",
              "expected a value in (0, 1], got " + formatNumber(joint_move_speed_fraction));
  requireThat(is, tracking_gain_1_s >= 0, "tracking_gain_1_s", "expected >= 0, got " + formatNumber(tracking_gain_1_s));
  requireThat(is, tracking_max_error_mm > 0, "tracking_max_error_mm", "expected > 0, got " + formatNumber(tracking_max_error_mm));
  requireThat(is, tracking_max_error_rad > 0 && tracking_max_error_rad <= 3.14159, "tracking_max_error_rad",
              "expected a value in (0, pi], got " + formatNumber(tracking_max_error_rad));
  positive(is, hand_max_speed_mm_s, "hand_max_speed_mm_s");
  positive(is, hand_max_rate_rad_s, "hand_max_rate_rad_s");
  requireThat(is, absurd_speed_mm_s > hand_max_speed_mm_s, "absurd_speed_mm_s",
              "expected more than hand_max_speed_mm_s (" + formatNumber(hand_max_speed_mm_s) + "), got " +
                  formatNumber(absurd_speed_mm_s));
  requireThat(is, absurd_rate_rad_s > hand_max_rate_rad_s, "absurd_rate_rad_s",
              "expected more than hand_max_rate_rad_s (" + formatNumber(hand_max_rate_rad_s) + "), got " +
                  formatNumber(absurd_rate_rad_s));
  return is;
}

template <class A>
void ControllerParams::fields(A& r) {
  r.optional("joint_limits", joint_limits);
  r.optional("singularity", singularity);
  r.optional("obstacles", obstacles);
  r.optional("obstacle_filter", obstacle_filter);
  r.optional("clearance", clearance);
  r.optional("reach", reach);
  r.optional("hard_limits", hard_limits);
  r.optional("task", task);
  r.optional("damped_pseudo_inverse", damped_pseudo_inverse);
  r.optional("epsilon", epsilon);
}
config::Issues ControllerParams::validate() const {
  config::Issues is;
  positive(is, epsilon, "epsilon");
  return is;
}

PHRI_CONFIG_FIELDS(JointLimitParams)
PHRI_CONFIG_FIELDS(SingularityParams)
PHRI_CONFIG_FIELDS(ObstacleParams)
PHRI_CONFIG_FIELDS(ObstacleFilterParams)
PHRI_CONFIG_FIELDS(ClearanceParams)
PHRI_CONFIG_FIELDS(ReachParams)
PHRI_CONFIG_FIELDS(HardLimitParams)
PHRI_CONFIG_FIELDS(TaskParams)
PHRI_CONFIG_FIELDS(ControllerParams)

}  // namespace phri::arm
