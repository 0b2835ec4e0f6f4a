#include "phri/arm_control/scenario.hpp"

#include "phri/arm_control/plot.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>

namespace phri::arm {
namespace fs = std::filesystem;
using config::formatNumber;
using config::requireThat;
constexpr double kDeg = M_PI / 180.0;

void ScenarioObstacle::read(config::Reader& r) {
  r.optional("name", name);
  r.required("position_mm", position_mm);
  r.optional("velocity_mm_s", velocity_mm_s);
  r.required("radius_mm", radius_mm);
  r.optional("appear_s", appear_s);
  r.optional("vanish_s", vanish_s);
}
config::Issues ScenarioObstacle::validate() const {
  config::Issues is;
  requireThat(is, radius_mm >= 0, "radius_mm", "expected >= 0, got " + formatNumber(radius_mm));
  requireThat(is, vanish_s > appear_s, "vanish_s",
              "expected after appear_s (" + formatNumber(appear_s) + "), got " + formatNumber(vanish_s));
  return is;
}

void HandStart::read(config::Reader& r) {
  r.required("position_mm", position_mm);
  r.required("rpy_deg", rpy_deg);
  r.required("psi_deg", psi_deg);
  r.optional("branch", branch);
}

void InitialState::read(config::Reader& r) {
  r.optional("q_deg", q_deg);
  r.optional("hand", hand);
  if (q_deg.empty() == !hand.has_value()) r.fail("q_deg", "give exactly one of q_deg and hand");
}

void TwistProfile::read(config::Reader& r) {
  r.optional("kind", kind);
  r.optional("linear_mm_s", linear_mm_s);
  r.optional("angular_rad_s", angular_rad_s);
  r.optional("ax_mm_s", ax_mm_s);
  r.optional("ay_mm_s", ay_mm_s);
  r.optional("omega_rad_s", omega_rad_s);
}
config::Issues TwistProfile::validate() const {
  config::Issues is;
  requireThat(is, kind == "constant" || kind == "ellipse", "kind", "expected constant or ellipse, got '" + kind + "'");
  return is;
}

void TargetPath::read(config::Reader& r) {
  r.required("start_mm", start_mm);
  r.optional("velocity_mm_s", velocity_mm_s);
  r.optional("circle_radius_mm", circle_radius_mm);
  r.optional("circle_omega_rad_s", circle_omega_rad_s);
}

void TaskSpec::read(config::Reader& r) {
  r.required("mode", mode);
  r.optional("axes", axes);
  r.optional("twist", twist);
  if (mode == "target_tracking") r.required("target", target);
  else r.optional("target", target);
  r.optional("joint_target_deg", joint_target_deg);
}
config::Issues TaskSpec::validate() const {
  config::Issues is;
  const std::set<std::string> modes{"hold", "hand_velocity", "target_tracking", "joint_move"};
  requireThat(is, modes.count(mode) == 1, "mode",
              "expected hold, hand_velocity, target_tracking or joint_move, got '" + mode + "'");
  const std::set<std::string> names{"vx", "vy", "vz", "wx", "wy", "wz"};
  for (std::size_t i = 0; i < axes.size(); ++i)
    requireThat(is, names.count(axes[i]) == 1, "axes[" + std::to_string(i) + "]",
                "expected one of vx, vy, vz, wx, wy, wz, got '" + axes[i] + "'");
  return is;
}

void NoiseSpec::read(config::Reader& r) {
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

void SimSpec::read(config::Reader& r) {
  r.optional("rate_hz", rate_hz);
  r.optional("joint_state_rate_hz", joint_state_rate_hz);
  r.optional("controller_rate_hz", controller_rate_hz);
  r.optional("obstacle_rate_hz", obstacle_rate_hz);
  r.optional("ft_sensor", ft_sensor);
}
config::Issues SimSpec::validate() const {
  config::Issues is;
  for (auto [key, v] : {std::pair{"rate_hz", rate_hz}, std::pair{"joint_state_rate_hz", joint_state_rate_hz},
                        std::pair{"controller_rate_hz", controller_rate_hz}, std::pair{"obstacle_rate_hz", obstacle_rate_hz}})
    requireThat(is, v > 0 && v <= 5000, key, "expected a value in (0, 5000], got " + formatNumber(v));
  requireThat(is, joint_state_rate_hz <= rate_hz, "joint_state_rate_hz", "expected <= rate_hz");
  return is;
}

void Bound::read(config::Reader& r) {
  r.optional("min", min);
  r.optional("max", max);
}

namespace {
const std::set<std::string>& metricNames() {
  static const std::set<std::string> names{
      "max_joint_velocity_ratio", "max_joint_acceleration_ratio", "joint_position_violations",
      "min_obstacle_clearance_mm", "max_tracking_error_mm", "rms_tracking_error_mm", "task_infeasible_steps",
      "peak_joint_velocity_deg_s", "hard_stage_clip_steps", "hard_stage_max_clip_deg_s", "max_orientation_error_rad",
      "final_target_distance_mm", "min_manipulability", "steps", "max_joint_position_excess_deg",
      "contact_force_min_n", "contact_force_max_n", "uncompensated_contact_force_min_n",
      "uncompensated_contact_force_max_n", "max_tilt_deg", "force_residual_max_n", "torque_residual_max_nm",
      "min_pull_direction_cos", "min_pull_displacement_mm", "max_idle_hand_speed_mm_s"};
  return names;
}
}  // namespace

void Pull::read(config::Reader& r) {
  r.required("force_n", force_n);
  r.required("from_s", from_s);
  r.required("to_s", to_s);
}

void ContactSpec::read(config::Reader& r) {
  r.optional("surface_z_mm", surface_z_mm);
  r.optional("pulls", pulls);
  r.optional("stiffness_n_mm", stiffness_n_mm);
  r.optional("compensation", compensation);
  r.optional("degree", degree);
  r.optional("grid", grid);
  r.optional("sensor", sensor);
  r.required("admittance", admittance);
  r.optional("settle_s", settle_s);
  r.optional("compare_uncompensated", compare_uncompensated);
}
config::Issues ContactSpec::validate() const {
  config::Issues is;
  requireThat(is, stiffness_n_mm > 0, "stiffness_n_mm", "expected > 0, got " + formatNumber(stiffness_n_mm));
  requireThat(is, compensation == "polynomial" || compensation == "mass_com" || compensation == "none", "compensation",
              "expected polynomial, mass_com or none, got '" + compensation + "'");
  requireThat(is, grid[0] >= 2 && grid[1] >= 2, "grid", "expected at least 2 x 2");
  if (surface_z_mm)
    requireThat(is, admittance.force_axis == "fz", "admittance.force_axis",
                "expected fz (the surface is horizontal), got '" + admittance.force_axis + "'");
  for (std::size_t i = 0; i < pulls.size(); ++i)
    requireThat(is, pulls[i].to_s > pulls[i].from_s, "pulls[" + std::to_string(i) + "].to_s",
                "expected after from_s (" + formatNumber(pulls[i].from_s) + "), got " + formatNumber(pulls[i].to_s));
  return is;
}

void Scenario::read(config::Reader& r) {
  r.required("name", name);
  r.optional("description", description);
  r.required("robot", robot);
  r.optional("dt_s", dt_s);
  r.required("duration_s", duration_s);
  r.optional("baseline", baseline);
  r.optional("link_radius_mm", link_radius_mm);
  r.required("initial", initial);
  r.optional("controller", controller);
  r.required("task", task);
  r.optional("obstacles", obstacles);
  r.optional("noise", noise);
  r.optional("sim", sim);
  r.optional("contact", contact);
  r.optional("expect", expect);
}
config::Issues Scenario::validate() const {
  config::Issues is;
  requireThat(is, dt_s > 0 && dt_s <= 0.1, "dt_s", "expected a value in (0, 0.1], got " + formatNumber(dt_s));
  requireThat(is, duration_s > 0, "duration_s", "expected > 0, got " + formatNumber(duration_s));
  requireThat(is, link_radius_mm >= 0, "link_radius_mm", "expected >= 0, got " + formatNumber(link_radius_mm));
  for (const auto& [k, b] : expect) {
    requireThat(is, metricNames().count(k) == 1, "expect." + k, "unknown metric");
    requireThat(is, b.min || b.max, "expect." + k, "expected min or max");
  }
  return is;
}

Scenario loadScenario(const std::string& file) {
  Scenario s = config::loadFile<Scenario>(file);
  s.file = file;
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

std::uint8_t maskOf(const std::vector<std::string>& axes) {
  static const char* names[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  std::uint8_t m = 0;
  for (const auto& a : axes)
    for (int i = 0; i < 6; ++i)
      if (a == names[i]) m |= static_cast<std::uint8_t>(1u << i);
  return m;
}

Mode modeOf(const std::string& s) {
  if (s == "hand_velocity") return Mode::HandVelocity;
  if (s == "target_tracking") return Mode::TargetTracking;
  if (s == "joint_move") return Mode::JointMove;
  return Mode::Hold;
}

Twist twistAt(const TwistProfile& p, double t) {
  Twist v = Twist::Zero();
  if (p.kind == "ellipse") {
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

Vec3 obstacleAt(const ScenarioObstacle& o, double t) {
  return Vec3(o.position_mm[0], o.position_mm[1], o.position_mm[2]) +
         Vec3(o.velocity_mm_s[0], o.velocity_mm_s[1], o.velocity_mm_s[2]) * (t - o.appear_s);
}

double linkClearance(const Vec3& S, const Vec3& E, const Vec3& W, const Vec3& H, const Vec3& c, double link_radius,
                     double obstacle_radius) {
  return std::min({segmentDistance(S, E, c), segmentDistance(E, W, c), segmentDistance(W, H, c)}) - link_radius -
         obstacle_radius;
}

void checkExpectations(const Metrics& metrics, const std::map<std::string, Bound>& expect,
                       std::vector<std::string>& failures) {
  for (const auto& [key, bound] : expect) {
    const auto it = metrics.values.find(key);
    if (it == metrics.values.end() || !it->second) {
      failures.push_back(key + ": expected a value, got null");
      continue;
    }
    const double v = *it->second;
    if (bound.min && !(v >= *bound.min))
      failures.push_back(key + ": expected >= " + formatNumber(*bound.min) + ", got " + formatNumber(v));
    if (bound.max && !(v <= *bound.max))
      failures.push_back(key + ": expected <= " + formatNumber(*bound.max) + ", got " + formatNumber(v));
  }
}

void checkArmSafety(double max_v, double max_a, long violations, std::optional<double> min_clear,
                    std::vector<std::string>& failures) {
  if (max_v > 1) failures.push_back("max_joint_velocity_ratio: expected <= 1 (not a baseline), got " + formatNumber(max_v));
  if (max_a > 1 + 1e-9) failures.push_back("max_joint_acceleration_ratio: expected <= 1 (not a baseline), got " + formatNumber(max_a));
  if (violations > 0) failures.push_back("joint_position_violations: expected 0 (not a baseline), got " + std::to_string(violations));
  if (min_clear && !(*min_clear > 0))
    failures.push_back("min_obstacle_clearance_mm: expected > 0 (not a baseline), got " + formatNumber(*min_clear));
}

kin::ChainModel scenarioRobot(const Scenario& sc) {
  return kin::ChainModel::fromYamlFile((fs::path(sc.file).parent_path() / sc.robot).string());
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

ScenarioResult runScenario(const Scenario& sc, const std::string& out_dir) {
  const kin::ChainModel model = scenarioRobot(sc);
  const int n = model.nq();
  const std::string where = sc.file.empty() ? sc.name : sc.file;

  JointVector q = initialConfiguration(sc, model);
  if (sc.task.mode == "joint_move" && static_cast<int>(sc.task.joint_target_deg.size()) != n)
    throw config::Error(where + ": task.joint_target_deg: expected " + std::to_string(n) + " values, got " +
                        std::to_string(sc.task.joint_target_deg.size()));

  ArmController ctl(model, sc.controller);
  kin::ChainData truth(model);
  ArmInput in;
  in.mode = modeOf(sc.task.mode);
  in.axis_mask = maskOf(sc.task.axes);
  in.joint_target.setZero(n);
  for (int i = 0; i < n && sc.task.mode == "joint_move"; ++i)
    in.joint_target[i] = sc.task.joint_target_deg[static_cast<std::size_t>(i)] * kDeg;
  std::mt19937 rng(sc.noise.seed);
  std::uniform_real_distribution<double> noise(-sc.noise.amplitude_mm, sc.noise.amplitude_mm);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  kin::forwardKinematics(model, truth, q);
  Vec3 p_ref = kin::hand(model, truth);
  kin::Mat3 R_ref = kin::handRotation(model, truth);
  const std::uint8_t lin_mask = in.mode == Mode::HandVelocity ? (in.axis_mask & kin::kLinear) : 0;
  const std::uint8_t ang_mask = in.mode == Mode::HandVelocity ? (in.axis_mask & kin::kAngular) : 0;

  // Contact (Fig 5.3-5.5): calibrate the sensor first, as `phri calibrate force` would.
  std::optional<sim::FtSensorSim> sensor;
  std::optional<force::Compensator> compensator;
  std::optional<force::Admittance> admittance;
  force::FitReport fit;
  if (sc.contact) {
    const auto& c = *sc.contact;
    sensor.emplace(c.sensor, sc.noise.seed + 5);
    std::vector<force::Sample> samples;
    std::mt19937 yaw_rng(sc.noise.seed + 6);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (const auto& [a, b] : force::sampleGrid(c.grid[0], c.grid[1])) {
      force::Sample smp;
      smp.R = kin::rotationFromRpy(a, b, yaw(yaw_rng));
      for (int k = 0; k < 50; ++k) smp.reading += sensor->read(smp.R, force::Wrench::Zero(), 0.01) / 50.0;
      samples.push_back(smp);
    }
    force::Calibration cal;
    cal.model = force::ModelKind::None;
    if (c.compensation == "polynomial") cal = force::fitPolynomial(samples, c.degree[0], c.degree[1], "tool");
    if (c.compensation == "mass_com") cal = force::fitMassCom(samples, "tool");
    fit = cal.report;
    compensator.emplace(cal);
    admittance.emplace(c.admittance);
  }
  double contact_min = std::numeric_limits<double>::infinity(), contact_max = 0, max_tilt = 0, max_idle_speed = 0;
  std::vector<std::optional<Vec3>> pull_start(sc.contact ? sc.contact->pulls.size() : 0);
  std::vector<Vec3> pull_end(pull_start.size(), Vec3::Zero());
  Vec3 last_hand = kin::hand(model, truth);
  ScenarioResult res;
  const kin::Mat3 R_start = kin::handRotation(model, truth);

  const int steps = static_cast<int>(std::llround(sc.duration_s / sc.dt_s));
  double max_v_ratio = 0, max_a_ratio = 0, peak_v = 0, max_err = 0, sum_err2 = 0, max_rot_err = 0;
  double min_clear = std::numeric_limits<double>::infinity(), max_clip = 0, min_mu = std::numeric_limits<double>::infinity();
  double max_excess = 0;
  long violations = 0, infeasible = 0, clip_steps = 0, err_samples = 0;
  bool any_obstacle = false;
  JointVector prev_qdot = JointVector::Zero(n);
  double final_target_distance = 0;

  std::ofstream trace;
  std::vector<double> ts;
  std::vector<std::vector<double>> qs(static_cast<std::size_t>(n)), vs(static_cast<std::size_t>(n));
  if (!out_dir.empty()) {
    fs::create_directories(out_dir);
    trace.open(fs::path(out_dir) / "trace.csv");
    trace << "t_s";
    for (int i = 0; i < n; ++i) trace << ",q" << i + 1 << "_rad";
    for (int i = 0; i < n; ++i) trace << ",qdot" << i + 1 << "_rad_s";
    trace << ",hand_x_mm,hand_y_mm,hand_z_mm,ref_x_mm,ref_y_mm,ref_z_mm,tracking_error_mm,clearance_mm,"
             "scale,nullspace_scale,nearest_seen_mm,status,obstacles_seen\n";
  }

  for (int k = 0; k < steps; ++k) {
    const double t = k * sc.dt_s;
    in.q = q;
    in.hand_twist = twistAt(sc.task.twist, t);
    in.target_mm = targetAt(sc.task.target, t);
    // Obstacles as the controller sees them: noisy, with dropouts.
    in.obstacle_count = 0;
    for (const auto& o : sc.obstacles) {
      if (t < o.appear_s || t >= o.vanish_s) continue;
      if (sc.noise.dropout > 0 && unit(rng) < sc.noise.dropout) continue;
      if (in.obstacle_count >= kMaxObstacles) break;
      auto& seen = in.obstacles[static_cast<std::size_t>(in.obstacle_count++)];
      seen.position_mm = obstacleAt(o, t);
      if (sc.noise.amplitude_mm > 0)
        for (int c = 0; c < 3; ++c) seen.position_mm[c] += noise(rng);
      seen.radius_mm = o.radius_mm;
    }
    double contact_n = 0;
    if (sc.contact) {
      // The surface pushes the tool up by its penetration; the sensor reads that plus its errors.
      const Vec3& H0 = kin::hand(model, truth);
      if (sc.contact->surface_z_mm) contact_n = sc.contact->stiffness_n_mm * std::max(0.0, *sc.contact->surface_z_mm - H0.z());
      force::Wrench ext = force::Wrench::Zero();
      ext[2] = contact_n;
      bool pulled = false, just_pulled = false;
      for (std::size_t i = 0; i < sc.contact->pulls.size(); ++i) {
        const auto& pl = sc.contact->pulls[i];
        if (t >= pl.from_s && t < pl.to_s) {
          ext.head<3>() += Vec3(pl.force_n[0], pl.force_n[1], pl.force_n[2]);
          pulled = true;
          if (!pull_start[i]) pull_start[i] = H0;
          pull_end[i] = H0;
        }
        just_pulled = just_pulled || (t >= pl.to_s && t < pl.to_s + 1.0);  // the admittance's lag settles
      }
      if (t >= sc.contact->settle_s && !pulled && !just_pulled && k > 0)
        max_idle_speed = std::max(max_idle_speed, (H0 - last_hand).norm() / sc.dt_s);
      last_hand = H0;
      const kin::Mat3& R = kin::handRotation(model, truth);
      const force::Wrench comp = compensator->compensate(sensor->read(R, ext, sc.dt_s), R);
      in.force_twist = admittance->step(comp, true, sc.dt_s);
      if (t >= sc.contact->settle_s) {
        contact_min = std::min(contact_min, contact_n);
        contact_max = std::max(contact_max, contact_n);
      }
      // Tilt: the tool axis against its start (a spin about it is no tilt).
      max_tilt = std::max(max_tilt, std::acos(std::clamp(R.col(2).dot(R_start.col(2)), -1.0, 1.0)));
      res.contact_trace.push_back({t, contact_n, comp[2]});
    }
    const ArmCommand& cmd = ctl.step(in, sc.dt_s);
    const JointVector qdot = cmd.qdot;
    if (cmd.status == StepStatus::Infeasible) ++infeasible;
    if (cmd.clipped) ++clip_steps;
    max_clip = std::max(max_clip, cmd.max_clip_rad_s);
    min_mu = std::min(min_mu, cmd.manipulability);
    for (int i = 0; i < n; ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      max_v_ratio = std::max(max_v_ratio, std::abs(qdot[i]) / l.max_velocity_rad_s);
      max_a_ratio = std::max(max_a_ratio, std::abs(qdot[i] - prev_qdot[i]) / sc.dt_s / l.max_acceleration_rad_s2);
      peak_v = std::max(peak_v, std::abs(qdot[i]));
    }
    prev_qdot = qdot;
    // The kinematic arm: commanded velocity held over dt.
    q += qdot * sc.dt_s;
    const Twist v = in.hand_twist + in.force_twist;  // the reference follows the force axis too
    p_ref += v.head<3>() * sc.dt_s;
    const Vec3 w = v.tail<3>();
    if (w.norm() > 0) R_ref = Eigen::AngleAxisd(w.norm() * sc.dt_s, w.normalized()).toRotationMatrix() * R_ref;
    bool violated = false;
    for (int i = 0; i < n; ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      const double excess = std::max(q[i] - l.max_rad, l.min_rad - q[i]);
      if (excess > 1e-9) violated = true;
      max_excess = std::max(max_excess, excess);
    }
    violations += violated ? 1 : 0;
    kin::forwardKinematics(model, truth, q);
    const Vec3& S = kin::shoulder(model, truth);
    const Vec3& E = kin::elbow(model, truth);
    const Vec3& W = kin::wrist(model, truth);
    const Vec3& H = kin::hand(model, truth);
    double err = 0;
    if (in.mode == Mode::TargetTracking) {
      err = (H - targetAt(sc.task.target, t + sc.dt_s)).norm();
      final_target_distance = err;
    } else if (lin_mask) {
      Vec3 e = H - p_ref;
      for (int c = 0; c < 3; ++c)
        if (!(lin_mask & (1u << c))) e[c] = 0;
      err = e.norm();
    }
    if (in.mode == Mode::TargetTracking || lin_mask) {
      max_err = std::max(max_err, err);
      sum_err2 += err * err;
      ++err_samples;
    }
    if (ang_mask) {
      Vec3 e = kin::rotationLog(kin::handRotation(model, truth) * R_ref.transpose());
      for (int c = 0; c < 3; ++c)
        if (!(ang_mask & (8u << c))) e[c] = 0;
      max_rot_err = std::max(max_rot_err, e.norm());
    }
    // Clearance against the true obstacles: links as capsules of link_radius_mm.
    double clear = std::numeric_limits<double>::infinity();
    const double t1 = t + sc.dt_s;
    for (const auto& o : sc.obstacles) {
      if (t1 < o.appear_s || t1 >= o.vanish_s) continue;
      any_obstacle = true;
      clear = std::min(clear, linkClearance(S, E, W, H, obstacleAt(o, t1), sc.link_radius_mm, o.radius_mm));
    }
    min_clear = std::min(min_clear, clear);
    if (trace.is_open()) {
      trace << t1;
      for (int i = 0; i < n; ++i) trace << "," << q[i];
      for (int i = 0; i < n; ++i) trace << "," << qdot[i];
      trace << "," << H.x() << "," << H.y() << "," << H.z() << "," << p_ref.x() << "," << p_ref.y() << ","
            << p_ref.z() << "," << err << "," << (std::isfinite(clear) ? clear : -1.0) << "," << cmd.scale << "," << cmd.nullspace_scale << "," << cmd.nearest_obstacle_mm << ","
            << toString(cmd.status) << "," << in.obstacle_count << "\n";
      ts.push_back(t1);
      for (int i = 0; i < n; ++i) {
        qs[static_cast<std::size_t>(i)].push_back(q[i] / kDeg);
        vs[static_cast<std::size_t>(i)].push_back(qdot[i] / kDeg);
      }
    }
  }

  auto& m = res.metrics.values;
  m["steps"] = steps;
  m["max_joint_velocity_ratio"] = max_v_ratio;
  m["max_joint_acceleration_ratio"] = max_a_ratio;
  m["joint_position_violations"] = static_cast<double>(violations);
  m["max_joint_position_excess_deg"] = std::max(0.0, max_excess) / kDeg;
  m["min_obstacle_clearance_mm"] = any_obstacle ? std::optional<double>(min_clear) : std::nullopt;
  m["max_tracking_error_mm"] = err_samples ? std::optional<double>(max_err) : std::nullopt;
  m["rms_tracking_error_mm"] = err_samples ? std::optional<double>(std::sqrt(sum_err2 / err_samples)) : std::nullopt;
  m["max_orientation_error_rad"] = ang_mask ? std::optional<double>(max_rot_err) : std::nullopt;
  if (sc.contact) {
    if (sc.contact->surface_z_mm) {
      m["contact_force_min_n"] = contact_min;
      m["contact_force_max_n"] = contact_max;
    }
    if (!sc.contact->pulls.empty()) {
      // Each pull moves the hand along it: the cosine between its displacement and the force.
      double min_cos = 1, min_disp = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < pull_start.size(); ++i) {
        const auto& f = sc.contact->pulls[i].force_n;
        const Vec3 d = pull_start[i] ? Vec3(pull_end[i] - *pull_start[i]) : Vec3::Zero();
        min_disp = std::min(min_disp, d.norm());
        min_cos = std::min(min_cos, d.norm() > 0 ? d.normalized().dot(Vec3(f[0], f[1], f[2]).normalized()) : -1.0);
      }
      m["min_pull_direction_cos"] = min_cos;
      m["min_pull_displacement_mm"] = min_disp;
      m["max_idle_hand_speed_mm_s"] = max_idle_speed;
    }
    m["max_tilt_deg"] = max_tilt / kDeg;
    m["force_residual_max_n"] = std::max({fit.residual_max[0], fit.residual_max[1], fit.residual_max[2]});
    m["torque_residual_max_nm"] = std::max({fit.residual_max[3], fit.residual_max[4], fit.residual_max[5]});
    if (sc.contact->compare_uncompensated && sc.contact->compensation != "none" && sc.contact->surface_z_mm) {
      // The same run without compensation: its contact forces, and both traces in one plot.
      Scenario raw = sc;
      raw.contact->compensation = "none";
      raw.contact->compare_uncompensated = false;
      raw.expect.clear();
      const ScenarioResult r = runScenario(raw, out_dir.empty() ? "" : (fs::path(out_dir) / "uncompensated").string());
      m["uncompensated_contact_force_min_n"] = r.metrics.values.at("contact_force_min_n");
      m["uncompensated_contact_force_max_n"] = r.metrics.values.at("contact_force_max_n");
      if (!out_dir.empty()) {
        std::vector<double> tt;
        std::vector<std::vector<double>> series(2);
        for (std::size_t k = 0; k < res.contact_trace.size() && k < r.contact_trace.size(); k += 5) {
          tt.push_back(res.contact_trace[k][0]);
          series[0].push_back(res.contact_trace[k][1]);
          series[1].push_back(r.contact_trace[k][1]);
        }
        plotSeries((fs::path(out_dir) / "contact_force.png").string(),
                   sc.name + ": contact force (N), compensated / uncompensated, band 1-3 N", tt,
                   series, {"compensated", "uncompensated"}, {1.0, 1.0}, {3.0, 3.0});
      }
    }
  }
  m["final_target_distance_mm"] = in.mode == Mode::TargetTracking ? std::optional<double>(final_target_distance) : std::nullopt;
  m["task_infeasible_steps"] = static_cast<double>(infeasible);
  m["peak_joint_velocity_deg_s"] = peak_v / kDeg;
  m["hard_stage_clip_steps"] = static_cast<double>(clip_steps);
  m["hard_stage_max_clip_deg_s"] = max_clip / kDeg;
  m["min_manipulability"] = min_mu;

  checkExpectations(res.metrics, sc.expect, res.failures);
  if (!sc.baseline) {
    checkArmSafety(max_v_ratio, max_a_ratio, violations, any_obstacle ? std::optional<double>(min_clear) : std::nullopt,
                   res.failures);
  }

  if (!out_dir.empty()) {
    nlohmann::json j;
    j["scenario"] = sc.name;
    j["baseline"] = sc.baseline;
    for (const auto& [k, v] : m) j[k] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    j["expectations_failed"] = res.failures;
    std::ofstream(fs::path(out_dir) / "metrics.json") << j.dump(2) << "\n";
    std::vector<double> lo, hi, vlo, vhi;
    for (const auto& l : model.limits()) {
      lo.push_back(l.min_rad / kDeg);
      hi.push_back(l.max_rad / kDeg);
      vlo.push_back(-l.max_velocity_rad_s / kDeg);
      vhi.push_back(l.max_velocity_rad_s / kDeg);
    }
    plotJointSeries((fs::path(out_dir) / "joint_positions.png").string(), sc.name + ": joint positions (deg) and limits",
                    ts, qs, lo, hi);
    plotJointSeries((fs::path(out_dir) / "joint_velocities.png").string(), sc.name + ": joint velocities (deg/s) and limits",
                    ts, vs, vlo, vhi);
  }
  return res;
}

}  // namespace phri::arm
