#include "phri/scenario/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <optional>
#include <fstream>
#include <limits>
#include <random>
#include <set>

namespace phri::scenario {
namespace fs = std::filesystem;
using config::formatNumber;
using config::requireThat;
using kin::kDeg;

template <class A>
void Obstacle::fields(A& r) {
  r.optional("name", name);
  r.required("position_mm", position_mm);
  r.optional("velocity_mm_s", velocity_mm_s);
  r.required("radius_mm", radius_mm);
  r.optional("appear_s", appear_s);
  r.optional("vanish_s", vanish_s);
}
config::Issues Obstacle::validate() const {
  config::Issues is;
  requireThat(is, radius_mm >= 0, "radius_mm", "expected >= 0, got " + formatNumber(radius_mm));
  requireThat(is, vanish_s > appear_s, "vanish_s",
              "expected after appear_s (" + formatNumber(appear_s) + "), got " + formatNumber(vanish_s));
  return is;
}

template <class A>
void HandStart::fields(A& r) {
  r.required("position_mm", position_mm);
  r.required("rpy_deg", rpy_deg);
  r.required("psi_deg", psi_deg);
  r.optional("branch", branch);
}

template <class A>
void InitialState::fields(A& r) {
  r.optional("q_deg", q_deg);
  r.optional("hand", hand);
  if (q_deg.empty() == !hand.has_value()) r.fail("q_deg", "give exactly one of q_deg and hand");
}

template <class A>
void TwistProfile::fields(A& r) {
  r.optional("kind", kind);
  r.optional("linear_mm_s", linear_mm_s);
  r.optional("angular_rad_s", angular_rad_s);
  r.optional("ax_mm_s", ax_mm_s);
  r.optional("ay_mm_s", ay_mm_s);
  r.optional("omega_rad_s", omega_rad_s);
}

template <class A>
void TargetPath::fields(A& r) {
  r.required("start_mm", start_mm);
  r.optional("velocity_mm_s", velocity_mm_s);
  r.optional("circle_radius_mm", circle_radius_mm);
  r.optional("circle_omega_rad_s", circle_omega_rad_s);
}

template <class A>
void TaskSpec::fields(A& r) {
  r.required("mode", mode);
  r.optional("axes", axes);
  r.optional("twist", twist);
  if (mode == Mode::TargetTracking) r.required("target", target);
  else r.optional("target", target);
  r.optional("joint_target_deg", joint_target_deg);
  r.optional("supervisor", supervisor);
}
template <class A>
void SupervisorTaskSpec::fields(A& r) {
  r.required("task", task);
  r.optional("parameters", parameters);
}
template <class A>
void NoiseSpec::fields(A& r) {
  r.optional("amplitude_mm", amplitude_mm);
  r.optional("dropout", dropout);
  r.optional("seed", seed);
}
config::Issues NoiseSpec::validate() const {
  config::Issues is;
  requireThat(is, amplitude_mm >= 0, "amplitude_mm", "expected >= 0, got " + formatNumber(amplitude_mm));
  requireThat(is, dropout >= 0 && dropout < 1, "dropout", "expected a value in [0, 1), got " + formatNumber(dropout));
  return is;
}

template <class A>
void SimSpec::fields(A& r) {
  r.optional("rate_hz", rate_hz);
  r.optional("joint_state_rate_hz", joint_state_rate_hz);
  r.optional("controller_rate_hz", controller_rate_hz);
  r.optional("obstacle_rate_hz", obstacle_rate_hz);
  r.optional("task_rate_hz", task_rate_hz);
  r.optional("odom_rate_hz", odom_rate_hz);
  r.optional("ft_sensor", ft_sensor);
  r.optional("arm_obstacles_from", arm_obstacles_from);
  r.optional("task_object_from", task_object_from);
  r.optional("start_waits_for_inputs", start_waits_for_inputs);
  r.optional("arm_device", arm_device);
  r.optional("laser_device", laser_device);
  r.optional("ft_device", ft_device);
  r.optional("base_device", base_device);
  r.optional("hand_device", hand_device);
  r.optional("neck", neck);
}
config::Issues SimSpec::validate() const {
  config::Issues is;
  for (auto [key, v] : {std::pair{"rate_hz", rate_hz}, std::pair{"joint_state_rate_hz", joint_state_rate_hz},
                        std::pair{"controller_rate_hz", controller_rate_hz}, std::pair{"obstacle_rate_hz", obstacle_rate_hz},
                        std::pair{"task_rate_hz", task_rate_hz}, std::pair{"odom_rate_hz", odom_rate_hz}})
    requireThat(is, v > 0 && v <= 5000, key, "expected a value in (0, 5000], got " + formatNumber(v));
  requireThat(is, joint_state_rate_hz <= rate_hz, "joint_state_rate_hz", "expected <= rate_hz");
  return is;
}

template <class A>
void Bound::fields(A& r) {
  r.optional("min", min);
  r.optional("max", max);
}

const std::set<std::string>& armMetricNames() {
  static const std::set<std::string> names{
      "max_joint_velocity_ratio", "max_joint_acceleration_ratio", "joint_position_violations",
      "min_obstacle_clearance_mm", "max_tracking_error_mm", "rms_tracking_error_mm", "task_infeasible_steps",
      "peak_joint_velocity_deg_s", "hard_stage_clip_steps", "hard_stage_max_clip_deg_s", "max_orientation_error_rad",
      "final_target_distance_mm", "min_manipulability", "steps", "max_joint_position_excess_deg",
      "contact_force_min_n", "contact_force_max_n", "uncompensated_contact_force_min_n",
      "uncompensated_contact_force_max_n", "contact_force_level_min_n", "contact_force_level_max_n",
      "contact_force_tilted_min_n", "contact_force_tilted_max_n", "uncompensated_contact_force_level_min_n",
      "uncompensated_contact_force_level_max_n", "uncompensated_contact_force_tilted_min_n",
      "uncompensated_contact_force_tilted_max_n", "force_offgrid_max_n", "torque_offgrid_max_nm", "max_tilt_deg", "force_residual_max_n", "torque_residual_max_nm",
      "min_pull_direction_cos", "min_pull_displacement_mm", "max_idle_hand_speed_mm_s", "input_rejected_steps",
      "clearance_nullspace_steps", "task_yield_steps", "clearance_unmet_steps",
      "first_clearance_unmet_s", "first_contact_s"};
  return names;
}

template <class A>
void Pull::fields(A& r) {
  r.required("force_n", force_n);
  r.required("from_s", from_s);
  r.required("to_s", to_s);
}

template <class A>
void GraspSpec::fields(A& r) {
  r.optional("object_diameter_mm", object_diameter_mm);
  r.optional("object_mass_kg", object_mass_kg);
  r.optional("capture_mm", capture_mm);
  r.optional("gripper", gripper);
}
config::Issues GraspSpec::validate() const {
  config::Issues is;
  requireThat(is, object_diameter_mm > 0 && object_diameter_mm < gripper.open_diameter_mm, "object_diameter_mm",
              "expected in (0, gripper.open_diameter_mm = " + formatNumber(gripper.open_diameter_mm) + "), got " +
                  formatNumber(object_diameter_mm));
  requireThat(is, object_mass_kg >= 0 && object_mass_kg <= 5, "object_mass_kg", "expected in [0, 5], got " + formatNumber(object_mass_kg));
  requireThat(is, capture_mm > 0, "capture_mm", "expected > 0, got " + formatNumber(capture_mm));
  return is;
}
PHRI_CONFIG_FIELDS(GraspSpec)

template <class A>
void ContactSpec::fields(A& r) {
  r.optional("surface_z_mm", surface_z_mm);
  r.optional("pulls", pulls);
  r.optional("stiffness_n_mm", stiffness_n_mm);
  r.optional("compensation", compensation);
  r.optional("degree", degree);
  r.optional("grid", grid);
  r.optional("grid_roll_deg", grid_roll_deg);
  r.optional("grid_pitch_deg", grid_pitch_deg);
  r.optional("sensor", sensor);
  r.required("admittance", admittance);
  r.optional("settle_s", settle_s);
  r.optional("compare_uncompensated", compare_uncompensated);
  r.optional("zero_at_start", zero_at_start);
}
config::Issues ContactSpec::validate() const {
  config::Issues is;
  requireThat(is, stiffness_n_mm > 0, "stiffness_n_mm", "expected > 0, got " + formatNumber(stiffness_n_mm));
  requireThat(is, grid[0] >= 2 && grid[1] >= 2, "grid", "expected at least 2 x 2");
  requireThat(is, grid_roll_deg.empty() == grid_pitch_deg.empty(), grid_roll_deg.empty() ? "grid_roll_deg" : "grid_pitch_deg",
              "expected both grid_roll_deg and grid_pitch_deg, or neither");
  if (!grid_roll_deg.empty() && !grid_pitch_deg.empty()) {
    requireThat(is, grid_roll_deg.size() >= 2 && grid_pitch_deg.size() >= 2, "grid_roll_deg",
                "expected at least 2 roll and 2 pitch angles, got " + std::to_string(grid_roll_deg.size()) + " and " +
                    std::to_string(grid_pitch_deg.size()));
    for (double a : grid_roll_deg)
      requireThat(is, a >= -180 && a <= 180, "grid_roll_deg", "expected angles in [-180, 180], got " + formatNumber(a));
    for (double b : grid_pitch_deg)
      requireThat(is, b >= -90 && b <= 90, "grid_pitch_deg", "expected angles in [-90, 90], got " + formatNumber(b));
  }
  if (surface_z_mm)
    requireThat(is, admittance.force_axis == "fz", "admittance.force_axis",
                "expected fz (the surface is horizontal), got '" + admittance.force_axis + "'");
  for (std::size_t i = 0; i < pulls.size(); ++i)
    requireThat(is, pulls[i].to_s > pulls[i].from_s, "pulls[" + std::to_string(i) + "].to_s",
                "expected after from_s (" + formatNumber(pulls[i].from_s) + "), got " + formatNumber(pulls[i].to_s));
  return is;
}

template <class A>
void PlatformStart::fields(A& r) {
  r.optional("x_mm", x_mm);
  r.optional("y_mm", y_mm);
  r.optional("yaw_deg", yaw_deg);
}

template <class A>
void GraspObject::fields(A& r) {
  r.optional("name", name);
  r.required("handle_mm", handle_mm);
  r.optional("appear_s", appear_s);
  r.optional("vanish_s", vanish_s);
}

template <class A>
void PlatformSpec::fields(A& r) {
  r.optional("start", start);
  r.optional("arm_base_height_mm", arm_base_height_mm);
  r.optional("arm_mount_rpy_deg", arm_mount_rpy_deg);
  r.optional("control_rate_hz", control_rate_hz);
  r.optional("hand_axes", hand_axes);
  r.optional("base", base);
  r.optional("laser", laser);
  r.optional("ves", ves);
  r.optional("ground_obstacles", ground_obstacles);
  r.optional("human", human);
  r.optional("objects", objects);
  r.optional("admittance", admittance);
  r.optional("ft_sensor", ft_sensor);
  r.optional("speech", speech);
  r.optional("pass_x_mm", pass_x_mm);
  r.optional("supervisor_task", supervisor_task);
  r.optional("transport", transport);
  r.optional("seed", seed);
}

config::Issues PlatformSpec::validate() const {
  config::Issues is;
  requireThat(is, control_rate_hz > 0 && control_rate_hz <= 1000, "control_rate_hz",
              "expected a value in (0, 1000], got " + formatNumber(control_rate_hz));
  for (std::size_t i = 0; i < objects.size(); ++i)
    requireThat(is, objects[i].vanish_s > objects[i].appear_s, "objects[" + std::to_string(i) + "].vanish_s",
                "expected after appear_s (" + formatNumber(objects[i].appear_s) + "), got " + formatNumber(objects[i].vanish_s));
  requireThat(is, ves.holonomic() == base.holonomic(), "ves.platform",
              std::string("expected the simulated platform's kind (") + config::enumName(base.kind) + "), got " +
                  config::enumName(ves.platform));
  return is;
}

template <class A>
void Scenario::fields(A& r) {
  r.required("name", name);
  r.optional("description", description);
  r.required("robot", robot);
  r.optional("dt_s", dt_s);
  r.required("duration_s", duration_s);
  r.optional("baseline", baseline);
  r.optional("link_radius_mm", link_radius_mm);
  r.required("initial", initial);
  r.optional("controller", controller);
  const bool with_platform = config::present(r, "platform", platform);
  if (with_platform || config::listsAll(r)) {  // a mobile scenario: the arm's task comes from the person's pull
    r.optional("arm_obstacles", arm_obstacles);
    r.required("platform", platform);
    r.optional("sim", sim);
    r.optional("grasp", grasp);  // platform.transport's handle and BH8
  }
  if (!with_platform || config::listsAll(r)) {
    r.required("task", task);
    r.optional("obstacles", obstacles);
    r.optional("noise", noise);
    r.optional("sim", sim);
    r.optional("contact", contact);
    if (!config::listsAll(r)) r.optional("grasp", grasp);
  }
  r.optional("expect", expect);
}
config::Issues Scenario::validate() const {
  config::Issues is;
  const double max_dt = mobile() ? 0.05 : 0.1;
  requireThat(is, dt_s > 0 && dt_s <= max_dt, "dt_s",
              "expected a value in (0, " + formatNumber(max_dt) + "], got " + formatNumber(dt_s));
  // An hour at most: a run that the simulator would otherwise play until killed (1e9 s).
  requireThat(is, duration_s > 0 && duration_s <= 3600, "duration_s",
              "expected a value in (0, 3600], got " + formatNumber(duration_s));
  if (!mobile())
    requireThat(is, link_radius_mm >= 0, "link_radius_mm", "expected >= 0, got " + formatNumber(link_radius_mm));
  if (grasp && !mobile()) {
    requireThat(is, task.mode == arm::Mode::TargetTracking, "grasp",
                std::string("expected task.mode target_tracking (the object moves on task.target), got ") + arm::toString(task.mode));
    requireThat(is, task.supervisor && task.supervisor->task == "track_grasp_drop", "grasp",
                "expected task.supervisor.task track_grasp_drop (what to do with the object)");
    if (task.supervisor)
      for (const char* k : {"goal_x_mm", "goal_y_mm", "goal_z_mm"})
        requireThat(is, task.supervisor->parameters.count(k) == 1, "task.supervisor.parameters",
                    std::string("expected ") + k + " (where the object goes: the run judges it)");
  }
  if (mobile() && platform->transport) {
    requireThat(is, platform->human.has_value(), "platform.transport", "expected platform.human (who leads the robot to the object)");
    requireThat(is, platform->objects.size() == 1, "platform.objects",
                "expected 1 object (what is carried), got " + std::to_string(platform->objects.size()));
    requireThat(is, grasp.has_value(), "platform.transport", "expected grasp (the handle and the BH8)");
    requireThat(is, platform->supervisor_task && platform->supervisor_task->task == "joint_transportation", "platform.supervisor_task",
                "expected task joint_transportation (what the robot does with the object)");
  }
  if (grasp && mobile())
    requireThat(is, platform->transport.has_value(), "grasp", "expected platform.transport (a mobile scenario grasps only to carry)");
  requireThat(is, sim.task_object_from == ObstacleSource::Truth || grasp.has_value(), "sim.task_object_from",
              "expected truth without grasp: (no object to see)");
  // One source for what the cameras see: phri-perception publishes the arm's obstacles too.
  requireThat(is, sim.task_object_from == ObstacleSource::Truth || sim.arm_obstacles_from == ObstacleSource::Images,
              "sim.arm_obstacles_from", "expected images with task_object_from: images (phri-perception sees both)");
  const auto& names = mobile() ? mobileMetricNames() : armMetricNames();
  for (const auto& [k, b] : expect) {
    requireThat(is, names.count(k) == 1, "expect." + k, "unknown metric");
    requireThat(is, b.min || b.max, "expect." + k, "expected min or max");
    requireThat(is, !(b.min && b.max && *b.min > *b.max), "expect." + k,
                "expected min <= max, got min " + formatNumber(b.min.value_or(0)) + " > max " + formatNumber(b.max.value_or(0)));
  }
  return is;
}

const std::set<std::string>& mobileMetricNames() {
  static const std::set<std::string> names = {
      "max_joint_velocity_ratio", "max_joint_acceleration_ratio", "joint_position_violations",
      "min_obstacle_clearance_mm", "task_infeasible_steps", "platform_collisions", "min_platform_clearance_mm",
      "ves_limit_violations", "hand_disturbance_rms_mm_s", "platform_faults", "advice_move_right_steps",
      "advice_move_left_steps", "advice_slow_down_steps", "said_move_right", "said_move_left", "said_proceed",
      "said_pull_hard", "said_push_hard", "said_too_fast", "first_direction_advice_s", "advice_after_blocking_s",
      "person_stepped_aside_s", "passed_s", "passed_after_stepping_aside_s", "max_hand_lag_mm", "platform_travel_mm", "min_phi1_deg", "max_phi1_deg", "min_phi3_deg", "max_phi3_deg", "final_phi3_deg", "min_l2_mm",
      "max_l2_mm", "final_phi1_deg", "final_l2_mm", "max_platform_x_mm", "min_platform_x_mm", "max_platform_y_mm", "min_platform_y_mm",
      "platform_travel_after_person_stopped_mm", "input_rejected_steps", "task_yield_steps",
      "min_arm_ground_clearance_mm", "person_let_go_s", "platform_held_for_arm_steps",
      "ves_limit_steps_without_advice", "platform_collisions_driving", "platform_collisions_struck",
      "max_collision_approach_mm_s", "platform_speed_at_person_stop_mm_s", "platform_rest_gap_at_person_stop_mm",
      "final_platform_speed_mm_s", "max_platform_speed_mm_s", "object_to_destination_mm", "object_lifted_s",
      "object_released_s", "transport_done", "person_took_object_s"};
  return names;
}

Scenario loadScenario(const std::string& file) {
  Scenario s = config::loadFile<Scenario>(file);
  s.file = file;
  // The initial pose is checked at load, with the line of its key: an unreachable hand pose or a
  // joint outside its limits is a configuration error, not a run-time one.
  // The robot file's problems are the scenario's `robot:` key's: a missing file or a bad one is
  // reported at that key's line, with the file it resolved to.
  auto keyLine = [&](const char* key) {
    const YAML::Node n = config::parseFile(file)[key];
    return std::to_string(n && n.IsDefined() ? n.Mark().line + 1 : 1);
  };
  const std::string robot_file = (fs::path(file).parent_path() / s.robot).string();
  std::error_code ec;
  if (!fs::is_regular_file(robot_file, ec))
    throw config::Error(file + ":" + keyLine("robot") + ": robot: cannot open '" + robot_file + "' (relative to the scenario file)");
  std::optional<kin::ChainModel> loaded;
  try {
    loaded.emplace(scenarioRobot(s));
  } catch (const config::Error& e) {
    throw config::Error(file + ":" + keyLine("robot") + ": robot: in '" + robot_file + "': " + e.what());
  }
  const kin::ChainModel& model = *loaded;
  try {
    initialConfiguration(s, model);
  } catch (const config::Error& e) {
    const YAML::Node root = config::parseFile(file);
    const YAML::Node initial = root["initial"];
    const YAML::Node key = initial && initial["hand"] ? initial["hand"] : initial ? initial["q_deg"] : YAML::Node();
    if (!key || !key.IsDefined()) throw;
    std::string what = e.what();
    const std::string prefix = file + ": ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    throw config::Error(file + ":" + std::to_string(key.Mark().line + 1) + ": " + what);
  }
  return s;
}

namespace {
double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 1e-12 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::uint8_t maskOf(const std::vector<TaskAxis>& axes) {
  std::uint8_t m = 0;
  for (const TaskAxis a : axes) m |= static_cast<std::uint8_t>(1u << static_cast<int>(a));
  return m;
}


Twist twistAt(const TwistProfile& p, double t) {
  Twist v = Twist::Zero();
  if (p.kind == TwistKind::Ellipse) {
    v[0] = p.ax_mm_s * std::cos(p.omega_rad_s * t - M_PI / 2);   // Eq 4.33
    v[1] = -p.ay_mm_s * std::sin(p.omega_rad_s * t - M_PI / 2);
  } else {
    for (int i = 0; i < 3; ++i) {
      v[i] = p.linear_mm_s[static_cast<std::size_t>(i)];
      v[3 + i] = p.angular_rad_s[static_cast<std::size_t>(i)];
    }
  }
  return v;
}

Vec3 targetAt(const TargetPath& p, double t) {
  Vec3 x(p.start_mm[0] + p.velocity_mm_s[0] * t, p.start_mm[1] + p.velocity_mm_s[1] * t,
         p.start_mm[2] + p.velocity_mm_s[2] * t);
  if (p.circle_radius_mm > 0) {
    x.x() += p.circle_radius_mm * (std::cos(p.circle_omega_rad_s * t) - 1);
    x.y() += p.circle_radius_mm * std::sin(p.circle_omega_rad_s * t);
  }
  return x;
}

Vec3 obstacleAt(const Obstacle& o, double t) {
  return Vec3(o.position_mm[0], o.position_mm[1], o.position_mm[2]) +
         Vec3(o.velocity_mm_s[0], o.velocity_mm_s[1], o.velocity_mm_s[2]) * (t - o.appear_s);
}

double linkClearance(const Vec3& S, const Vec3& E, const Vec3& W, const Vec3& H, const Vec3& c, double link_radius,
                     double obstacle_radius) {
  return std::min({segmentDistance(S, E, c), segmentDistance(E, W, c), segmentDistance(W, H, c)}) - link_radius -
         obstacle_radius;
}

kin::ChainModel scenarioRobot(const Scenario& sc) {
  return kin::ChainModel::fromYamlFile((fs::path(sc.file).parent_path() / sc.robot).string());
}

arm::ControllerParams controllerParams(const Scenario& sc, const kin::ChainModel& model) {
  arm::ControllerParams p = sc.controller;
  if (!sc.mobile()) return p;
  p.reach.enabled = true;
  p.reach.max_fraction = std::clamp((sc.platform->ves.l2.max - 4.0) / kin::fullStretchMm(model), 0.51, 0.99);
  return p;
}

kin::JointVector initialConfiguration(const Scenario& sc, const kin::ChainModel& model) {
  const int n = model.nq();
  const std::string where = sc.file.empty() ? sc.name : sc.file;
  JointVector q(n);
  if (sc.initial.hand) {
    const auto& h = *sc.initial.hand;
    const auto st = kin::inverseKinematics(
        model, Vec3(h.position_mm[0], h.position_mm[1], h.position_mm[2]),
        kin::rotationFromRpy(h.rpy_deg[0] * kDeg, h.rpy_deg[1] * kDeg, h.rpy_deg[2] * kDeg), h.psi_deg * kDeg,
        {h.branch[0], h.branch[1], h.branch[2]}, q);
    if (st != kin::IkStatus::Ok) throw config::Error(where + ": initial.hand: " + kin::toString(st));
  } else {
    if (static_cast<int>(sc.initial.q_deg.size()) != n)
      throw config::Error(where + ": initial.q_deg: expected " + std::to_string(n) + " values, got " +
                          std::to_string(sc.initial.q_deg.size()));
    for (int i = 0; i < n; ++i) q[i] = sc.initial.q_deg[static_cast<std::size_t>(i)] * kDeg;
  }
  for (int i = 0; i < n; ++i) {
    const auto& l = model.limits()[static_cast<std::size_t>(i)];
    if (q[i] < l.min_rad || q[i] > l.max_rad)
      throw config::Error(where + ": initial configuration: joint " + std::to_string(i + 1) + " at " +
                          formatNumber(q[i] / kDeg) + " deg is outside its limits");
  }
  return q;
}

PHRI_CONFIG_FIELDS(Obstacle)
PHRI_CONFIG_FIELDS(HandStart)
PHRI_CONFIG_FIELDS(InitialState)
PHRI_CONFIG_FIELDS(TwistProfile)
PHRI_CONFIG_FIELDS(TargetPath)
PHRI_CONFIG_FIELDS(TaskSpec)
PHRI_CONFIG_FIELDS(SupervisorTaskSpec)
PHRI_CONFIG_FIELDS(NoiseSpec)
PHRI_CONFIG_FIELDS(SimSpec)
PHRI_CONFIG_FIELDS(Bound)
PHRI_CONFIG_FIELDS(Pull)
PHRI_CONFIG_FIELDS(ContactSpec)
PHRI_CONFIG_FIELDS(PlatformStart)
PHRI_CONFIG_FIELDS(GraspObject)
PHRI_CONFIG_FIELDS(PlatformSpec)
PHRI_CONFIG_FIELDS(Scenario)

}  // namespace phri::scenario
