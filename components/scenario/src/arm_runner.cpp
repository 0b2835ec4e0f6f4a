// The arm runner: the chapter-4 controller against a kinematic arm, with the chapter-5 contact and
// pull physics when the scenario has a contact section. Set-up, one step, the metric accumulators
// and the run-folder writer are apart; the loop in runArmScenario only strings them together.
#include "phri/core/atomic_file.hpp"
#include "phri//arm_control/controller.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/runner.hpp"
#include "phri/sim/ft_sensor.hpp"
#include "phri/scenario/run_folder.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

namespace phri::scenario {
namespace fs = std::filesystem;
using arm::ArmCommand;
using arm::ArmController;
using arm::ArmInput;
using arm::kMaxObstacles;
using arm::StepStatus;
using kin::kDeg;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Fig 5.3-5.5: the wrist sensor (the simulator's error model) calibrated first, as `phri calibrate
// force` would (over the sample grid, sensor means), its compensation, and the admittance.
struct ContactRig {
  std::optional<sim::FtSensorSim> sensor;
  std::optional<force::Compensator> compensator;
  std::optional<force::Admittance> admittance;
  force::FitReport fit;
  // The model's error away from its samples: the largest force and torque component it leaves on
  // the sensor's noise-free reading at 200 random orientations, nothing touching (Fig 5.2).
  double offgrid_force_max = 0, offgrid_torque_max = 0;
};

// The mean of 50 readings at R with nothing touching, as `phri calibrate force` takes each sample.
force::Wrench meanReading(sim::FtSensorSim& sensor, const kin::Mat3& R, double dt) {
  force::Wrench mean = force::Wrench::Zero();
  for (int k = 0; k < 50; ++k) mean += sensor.read(R, force::Wrench::Zero(), dt) / 50.0;
  return mean;
}

// The calibration on `sensor`, which goes on from there (its drift and noise).
force::Calibration calibrate(const Scenario& sc, sim::FtSensorSim& sensor) {
  const auto& c = *sc.contact;
  std::vector<force::Sample> samples;
  std::mt19937 yaw_rng(sc.noise.seed + 6);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::vector<std::pair<double, double>> grid;
  for (double a : c.grid_roll_deg)
    for (double b : c.grid_pitch_deg) grid.emplace_back(a * kDeg, b * kDeg);
  if (grid.empty()) grid = force::sampleGrid(c.grid[0], c.grid[1]);
  for (const auto& [a, b] : grid) {
    force::Sample smp;
    smp.R = kin::rotationFromRpy(a, b, yaw(yaw_rng));
    smp.reading = meanReading(sensor, smp.R, 0.01);
    samples.push_back(smp);
  }
  force::Calibration cal;
  cal.model = force::ModelKind::None;
  if (c.compensation == force::ModelKind::Polynomial) cal = force::fitPolynomial(samples, c.degree[0], c.degree[1], "tool");
  if (c.compensation == force::ModelKind::MassCom) cal = force::fitMassCom(samples, "tool");
  return cal;
}

void calibrateContact(const Scenario& sc, ContactRig& rig) {
  const auto& c = *sc.contact;
  rig.sensor.emplace(c.sensor, sc.noise.seed + 5);
  const force::Calibration cal = calibrate(sc, *rig.sensor);
  rig.fit = cal.report;
  rig.compensator.emplace(cal);
  rig.admittance.emplace(c.admittance);
  std::mt19937 rng(sc.noise.seed + 7);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 200; ++k) {
    const kin::Mat3 R = kin::rotationFromRpy(-M_PI + 2 * M_PI * unit(rng), -0.5 * M_PI + M_PI * unit(rng), -M_PI + 2 * M_PI * unit(rng));
    const force::Wrench e = rig.compensator->compensate(rig.sensor->mean(R, force::Wrench::Zero()), R);
    rig.offgrid_force_max = std::max(rig.offgrid_force_max, e.head<3>().cwiseAbs().maxCoeff());
    rig.offgrid_torque_max = std::max(rig.offgrid_torque_max, e.tail<3>().cwiseAbs().maxCoeff());
  }
}

// The contact's and the pulls' metrics (Fig 5.5, 5.6), accumulated step by step.
struct ContactMetrics {
  static constexpr double kLevelRad = 5 * kDeg;  // "level": the tool axis within 5 deg of its start
  double contact_min = kInf, contact_max = 0, max_tilt = 0, max_idle_speed = 0;
  double level_min = kInf, level_max = -kInf, tilted_min = kInf, tilted_max = -kInf;
  std::vector<std::optional<Vec3>> pull_start;
  std::vector<Vec3> pull_end;
  Vec3 last_hand = Vec3::Zero();
  kin::Mat3 R_start = kin::Mat3::Identity();

  void write(const ContactSpec& c, const ContactRig& rig, Metrics& metrics) const {
    const force::FitReport& fit = rig.fit;
    auto& m = metrics.values;
    if (c.surface_z_mm) {
      m["contact_force_min_n"] = contact_min;
      m["contact_force_max_n"] = contact_max;
      // While the hand is level and while it is tilted (null: never).
      auto orNull = [](double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; };
      m["contact_force_level_min_n"] = orNull(level_min);
      m["contact_force_level_max_n"] = orNull(level_max);
      m["contact_force_tilted_min_n"] = orNull(tilted_min);
      m["contact_force_tilted_max_n"] = orNull(tilted_max);
    }
    if (!c.pulls.empty()) {
      // Each pull moves the hand along it: the cosine between its displacement and the force.
      double min_cos = 1, min_disp = kInf;
      for (std::size_t i = 0; i < pull_start.size(); ++i) {
        const auto& f = c.pulls[i].force_n;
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
    m["force_offgrid_max_n"] = rig.offgrid_force_max;
    m["torque_offgrid_max_nm"] = rig.offgrid_torque_max;
  }
};

// One step of the surface and the pulls on the tool: the sensor reads them plus its errors, the
// compensation and the admittance turn that into the hand's force twist.
arm::Twist contactStep(const Scenario& sc, int k, double t, const kin::ChainModel& model, const kin::ChainData& truth,
                       ContactRig& rig, ContactMetrics& cm, ScenarioResult& res) {
  const auto& c = *sc.contact;
  // The surface pushes the tool up by its penetration.
  const Vec3& H0 = kin::hand(model, truth);
  double contact_n = 0;
  if (c.surface_z_mm) contact_n = c.stiffness_n_mm * std::max(0.0, *c.surface_z_mm - H0.z());
  force::Wrench ext = force::Wrench::Zero();
  ext[2] = contact_n;
  bool pulled = false, just_pulled = false;
  for (std::size_t i = 0; i < c.pulls.size(); ++i) {
    const auto& pl = c.pulls[i];
    if (t >= pl.from_s && t < pl.to_s) {
      ext.head<3>() += Vec3(pl.force_n[0], pl.force_n[1], pl.force_n[2]);
      pulled = true;
      if (!cm.pull_start[i]) cm.pull_start[i] = H0;
      cm.pull_end[i] = H0;
    }
    just_pulled = just_pulled || (t >= pl.to_s && t < pl.to_s + 1.0);  // the admittance's lag settles
  }
  if (t >= c.settle_s && !pulled && !just_pulled && k > 0)
    cm.max_idle_speed = std::max(cm.max_idle_speed, (H0 - cm.last_hand).norm() / sc.dt_s);
  cm.last_hand = H0;
  const kin::Mat3& R = kin::handRotation(model, truth);
  const force::Wrench comp = rig.compensator->compensate(rig.sensor->read(R, ext, sc.dt_s), R);
  const arm::Twist v = rig.admittance->step(comp, true, sc.dt_s);
  // Tilt: the tool axis against its start (a spin about it is no tilt).
  const double tilt = std::acos(std::clamp(R.col(2).dot(cm.R_start.col(2)), -1.0, 1.0));
  if (t >= c.settle_s) {
    cm.contact_min = std::min(cm.contact_min, contact_n);
    cm.contact_max = std::max(cm.contact_max, contact_n);
    double& lo = tilt <= ContactMetrics::kLevelRad ? cm.level_min : cm.tilted_min;
    double& hi = tilt <= ContactMetrics::kLevelRad ? cm.level_max : cm.tilted_max;
    lo = std::min(lo, contact_n), hi = std::max(hi, contact_n);
  }
  cm.max_tilt = std::max(cm.max_tilt, tilt);
  res.contact_trace.push_back({t, contact_n, comp[2]});
  return v;
}

// The obstacles as the controller sees them at t: noisy, with dropouts (the draws in file order).
template <class Rng>
void senseObstacles(const Scenario& sc, double t, Rng& rng, std::uniform_real_distribution<double>& noise,
                    std::uniform_real_distribution<double>& unit, ArmInput& in) {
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
}

// The arm's metrics, accumulated step by step against the true state.
struct ArmMetrics {
  double max_v_ratio = 0, max_a_ratio = 0, peak_v = 0, max_err = 0, sum_err2 = 0, max_rot_err = 0;
  double min_clear = kInf, max_clip = 0, min_mu = kInf, max_excess = 0, final_target_distance = 0;
  long violations = 0, infeasible = 0, clip_steps = 0, err_samples = 0;
  long clearance_steps = 0, yield_steps = 0, unmet_steps = 0, rejected_steps = 0;
  std::optional<double> first_unmet_s, first_contact_s;
  bool any_obstacle = false;

  void addCommand(const kin::ChainModel& model, const ArmCommand& cmd, const JointVector& prev_qdot, double dt) {
    if (cmd.status == StepStatus::Infeasible) ++infeasible;
    if (cmd.status == StepStatus::BadInput) ++rejected_steps;
    clearance_steps += cmd.clearance == arm::ClearanceOutcome::Nullspace;
    yield_steps += cmd.clearance == arm::ClearanceOutcome::TaskYield;
    unmet_steps += cmd.clearance == arm::ClearanceOutcome::Unmet;
    if (cmd.clipped) ++clip_steps;
    max_clip = std::max(max_clip, cmd.max_clip_rad_s);
    min_mu = std::min(min_mu, cmd.manipulability);
    for (int i = 0; i < model.nq(); ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      max_v_ratio = std::max(max_v_ratio, std::abs(cmd.qdot[i]) / l.max_velocity_rad_s);
      max_a_ratio = std::max(max_a_ratio, std::abs(cmd.qdot[i] - prev_qdot[i]) / dt / l.max_acceleration_rad_s2);
      peak_v = std::max(peak_v, std::abs(cmd.qdot[i]));
    }
  }
  void addPosition(const kin::ChainModel& model, const JointVector& q) {
    bool violated = false;
    for (int i = 0; i < model.nq(); ++i) {
      const auto& l = model.limits()[static_cast<std::size_t>(i)];
      const double excess = std::max(q[i] - l.max_rad, l.min_rad - q[i]);
      if (excess > 1e-9) violated = true;
      max_excess = std::max(max_excess, excess);
    }
    violations += violated ? 1 : 0;
  }
  void addTrackingError(double err) {
    max_err = std::max(max_err, err);
    sum_err2 += err * err;
    ++err_samples;
  }
  std::optional<double> clearance() const { return any_obstacle ? std::optional<double>(min_clear) : std::nullopt; }
  void write(int steps, bool tracking, std::uint8_t ang_mask, Metrics& metrics) const {
    auto& m = metrics.values;
    m["steps"] = steps;
    m["max_joint_velocity_ratio"] = max_v_ratio;
    m["max_joint_acceleration_ratio"] = max_a_ratio;
    m["joint_position_violations"] = static_cast<double>(violations);
    m["max_joint_position_excess_deg"] = std::max(0.0, max_excess) / kDeg;
    m["min_obstacle_clearance_mm"] = clearance();
    m["max_tracking_error_mm"] = err_samples ? std::optional<double>(max_err) : std::nullopt;
    m["rms_tracking_error_mm"] = err_samples ? std::optional<double>(std::sqrt(sum_err2 / err_samples)) : std::nullopt;
    m["max_orientation_error_rad"] = ang_mask ? std::optional<double>(max_rot_err) : std::nullopt;
    m["final_target_distance_mm"] = tracking ? std::optional<double>(final_target_distance) : std::nullopt;
    m["task_infeasible_steps"] = static_cast<double>(infeasible);
    m["input_rejected_steps"] = static_cast<double>(rejected_steps);
    m["clearance_nullspace_steps"] = static_cast<double>(clearance_steps);
    m["task_yield_steps"] = static_cast<double>(yield_steps);
    m["clearance_unmet_steps"] = static_cast<double>(unmet_steps);
    m["first_clearance_unmet_s"] = first_unmet_s;  // null: never
    m["first_contact_s"] = first_contact_s;
    m["peak_joint_velocity_deg_s"] = peak_v / kDeg;
    m["hard_stage_clip_steps"] = static_cast<double>(clip_steps);
    m["hard_stage_max_clip_deg_s"] = max_clip / kDeg;
    m["min_manipulability"] = min_mu;
  }
};

// trace.csv and the joint series of the plots.
class ArmTrace {
 public:
  ArmTrace(const std::string& out_dir, int n) : n_(n), qs_(static_cast<std::size_t>(n)), vs_(static_cast<std::size_t>(n)) {
    if (out_dir.empty()) return;
    fs::create_directories(out_dir);
    f_.open((fs::path(out_dir) / "trace.csv").string());
    f_ << "t_s";
    for (int i = 0; i < n; ++i) f_ << ",q" << i + 1 << "_rad";
    for (int i = 0; i < n; ++i) f_ << ",qdot" << i + 1 << "_rad_s";
    f_ << ",hand_x_mm,hand_y_mm,hand_z_mm,ref_x_mm,ref_y_mm,ref_z_mm,tracking_error_mm,clearance_mm,"
          "scale,nullspace_scale,nearest_seen_mm,status,obstacles_seen,clearance_stage\n";
  }
  void row(double t, const JointVector& q, const JointVector& qdot, const Vec3& H, const Vec3& p_ref, double err,
           double clear, const ArmCommand& cmd, int seen) {
    if (!f_.is_open()) return;
    f_ << t;
    for (int i = 0; i < n_; ++i) f_ << "," << q[i];
    for (int i = 0; i < n_; ++i) f_ << "," << qdot[i];
    f_ << "," << H.x() << "," << H.y() << "," << H.z() << "," << p_ref.x() << "," << p_ref.y() << "," << p_ref.z()
       << "," << err << ",";
    if (std::isfinite(clear)) f_ << clear;  // empty: no obstacle (not a number that reads as a contact)
    f_ << "," << cmd.scale << "," << cmd.nullspace_scale << ",";
    if (std::isfinite(cmd.nearest_obstacle_mm)) f_ << cmd.nearest_obstacle_mm;
    f_ << "," << toString(cmd.status) << "," << seen << "," << toString(cmd.clearance) << "\n";
    ts_.push_back(t);
    for (int i = 0; i < n_; ++i) {
      qs_[static_cast<std::size_t>(i)].push_back(q[i] / kDeg);
      vs_[static_cast<std::size_t>(i)].push_back(qdot[i] / kDeg);
    }
  }
  void commit() {
    if (f_.is_open()) f_.commit();
  }
  void plots(const std::string& out_dir, const kin::ChainModel& model, const std::string& name) const {
    std::vector<double> lo, hi, vlo, vhi;
    for (const auto& l : model.limits()) {
      lo.push_back(l.min_rad / kDeg);
      hi.push_back(l.max_rad / kDeg);
      vlo.push_back(-l.max_velocity_rad_s / kDeg);
      vhi.push_back(l.max_velocity_rad_s / kDeg);
    }
    plotJointSeries((fs::path(out_dir) / "joint_positions.png").string(), name + ": joint positions and limits", "deg",
                    ts_, qs_, lo, hi);
    plotJointSeries((fs::path(out_dir) / "joint_velocities.png").string(), name + ": joint velocities and limits",
                    "deg/s", ts_, vs_, vlo, vhi);
  }

 private:
  int n_;
  AtomicOfstream f_;
  std::vector<double> ts_;
  std::vector<std::vector<double>> qs_, vs_;
};

// The same contact run without compensation: its contact forces, and both traces in one plot.
void compareUncompensated(const Scenario& sc, const std::string& out_dir, ScenarioResult& res) {
  Scenario raw = sc;
  raw.contact->compensation = force::ModelKind::None;
  raw.contact->compare_uncompensated = false;
  raw.expect.clear();
  const ScenarioResult r = runArmScenario(raw, out_dir.empty() ? "" : (fs::path(out_dir) / "uncompensated").string());
  auto& m = res.metrics.values;
  m["uncompensated_contact_force_min_n"] = r.metrics.values.at("contact_force_min_n");
  m["uncompensated_contact_force_max_n"] = r.metrics.values.at("contact_force_max_n");
  for (const char* k : {"level_min_n", "level_max_n", "tilted_min_n", "tilted_max_n"})
    m[std::string("uncompensated_contact_force_") + k] = r.metrics.values.at(std::string("contact_force_") + k);
  if (out_dir.empty()) return;
  std::vector<double> tt;
  std::vector<std::vector<double>> series(2);
  for (std::size_t k = 0; k < res.contact_trace.size() && k < r.contact_trace.size(); k += 5) {
    tt.push_back(res.contact_trace[k][0]);
    series[0].push_back(res.contact_trace[k][1]);
    series[1].push_back(r.contact_trace[k][1]);
  }
  plotSeries((fs::path(out_dir) / "contact_force.png").string(), sc.name + ": contact force with and without compensation",
             "contact force [N]", tt, series, {"compensated", "uncompensated"}, 1.0, 3.0);
}

ArmInput initialInput(const Scenario& sc, int n) {
  const std::string where = sc.file.empty() ? sc.name : sc.file;
  if (sc.task.mode == Mode::JointMove && static_cast<int>(sc.task.joint_target_deg.size()) != n)
    throw config::Error(where + ": task.joint_target_deg: expected " + std::to_string(n) + " values, got " +
                        std::to_string(sc.task.joint_target_deg.size()));
  ArmInput in;
  in.mode = sc.task.mode;
  in.axis_mask = maskOf(sc.task.axes);
  in.joint_target.setZero(n);
  for (int i = 0; i < n && sc.task.mode == Mode::JointMove; ++i)
    in.joint_target[i] = sc.task.joint_target_deg[static_cast<std::size_t>(i)] * kDeg;
  return in;
}
}  // namespace

force::Calibration contactCalibration(const Scenario& sc) {
  sim::FtSensorSim sensor(sc.contact->sensor, sc.noise.seed + 5);
  return calibrate(sc, sensor);
}

ScenarioResult runArmScenario(const Scenario& sc, const std::string& out_dir) {
  const kin::ChainModel model = scenarioRobot(sc);
  const int n = model.nq();
  JointVector q = initialConfiguration(sc, model);
  ArmInput in = initialInput(sc, n);
  ArmController ctl(model, sc.controller);
  kin::ChainData truth(model);
  std::mt19937 rng(sc.noise.seed);
  std::uniform_real_distribution<double> noise(-sc.noise.amplitude_mm, sc.noise.amplitude_mm);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  kin::forwardKinematics(model, truth, q);
  Vec3 p_ref = kin::hand(model, truth);
  kin::Mat3 R_ref = kin::handRotation(model, truth);
  const std::uint8_t lin_mask = in.mode == Mode::HandVelocity ? (in.axis_mask & kin::kLinear) : 0;
  const std::uint8_t ang_mask = in.mode == Mode::HandVelocity ? (in.axis_mask & kin::kAngular) : 0;

  ContactRig rig;
  if (sc.contact) calibrateContact(sc, rig);
  ContactMetrics cm;
  cm.pull_start.resize(sc.contact ? sc.contact->pulls.size() : 0);
  cm.pull_end.assign(cm.pull_start.size(), Vec3::Zero());
  cm.last_hand = kin::hand(model, truth);
  cm.R_start = kin::handRotation(model, truth);
  if (sc.contact && sc.contact->zero_at_start) rig.compensator->rezero(meanReading(*rig.sensor, cm.R_start, sc.dt_s), cm.R_start);
  ScenarioResult res;
  res.hand_path.reserve(static_cast<std::size_t>(std::llround(sc.duration_s / sc.dt_s)) + 1);
  res.hand_path.push_back(kin::hand(model, truth));
  res.joint_path.reserve(res.hand_path.capacity());
  res.joint_path.push_back(q);
  ArmMetrics am;
  ArmTrace trace(out_dir, n);
  JointVector prev_qdot = JointVector::Zero(n);

  const int steps = static_cast<int>(std::llround(sc.duration_s / sc.dt_s));
  for (int k = 0; k < steps; ++k) {
    const double t = k * sc.dt_s;
    in.q = q;
    in.hand_twist = twistAt(sc.task.twist, t);
    in.target_mm = targetAt(sc.task.target, t);
    senseObstacles(sc, t, rng, noise, unit, in);
    if (sc.contact) in.force_twist = contactStep(sc, k, t, model, truth, rig, cm, res);
    const ArmCommand& cmd = ctl.step(in, sc.dt_s);
    const JointVector qdot = cmd.qdot;
    am.addCommand(model, cmd, prev_qdot, sc.dt_s);
    prev_qdot = qdot;
    // The kinematic arm: commanded velocity held over dt.
    q += qdot * sc.dt_s;
    const arm::Twist v = in.hand_twist + in.force_twist;  // the reference follows the force axis too
    p_ref += v.head<3>() * sc.dt_s;
    const Vec3 w = v.tail<3>();
    if (w.norm() > 0) R_ref = Eigen::AngleAxisd(w.norm() * sc.dt_s, w.normalized()).toRotationMatrix() * R_ref;
    am.addPosition(model, q);
    kin::forwardKinematics(model, truth, q);
    const Vec3& H = kin::hand(model, truth);
    double err = 0;
    if (in.mode == Mode::TargetTracking) {
      err = (H - targetAt(sc.task.target, t + sc.dt_s)).norm();
      am.final_target_distance = err;
    } else if (lin_mask) {
      Vec3 e = H - p_ref;
      for (int c = 0; c < 3; ++c)
        if (!(lin_mask & (1u << c))) e[c] = 0;
      err = e.norm();
    }
    if (in.mode == Mode::TargetTracking || lin_mask) am.addTrackingError(err);
    if (ang_mask) {
      Vec3 e = kin::rotationLog(kin::handRotation(model, truth) * R_ref.transpose());
      for (int c = 0; c < 3; ++c)
        if (!(ang_mask & (8u << c))) e[c] = 0;
      am.max_rot_err = std::max(am.max_rot_err, e.norm());
    }
    // Clearance against the true obstacles: links as capsules of link_radius_mm.
    double clear = kInf;
    const double t1 = t + sc.dt_s;
    for (const auto& o : sc.obstacles) {
      if (t1 < o.appear_s || t1 >= o.vanish_s) continue;
      am.any_obstacle = true;
      clear = std::min(clear, linkClearance(kin::shoulder(model, truth), kin::elbow(model, truth), kin::wrist(model, truth),
                                            H, obstacleAt(o, t1), sc.link_radius_mm, o.radius_mm));
    }
    am.min_clear = std::min(am.min_clear, clear);
    if (cmd.clearance == arm::ClearanceOutcome::Unmet && !am.first_unmet_s) am.first_unmet_s = t;
    if (clear <= 0 && !am.first_contact_s) am.first_contact_s = t1;
    trace.row(t1, q, qdot, H, p_ref, err, clear, cmd, in.obstacle_count);
    res.hand_path.push_back(H);
    res.joint_path.push_back(q);
  }

  am.write(steps, in.mode == Mode::TargetTracking, ang_mask, res.metrics);
  if (sc.contact) {
    cm.write(*sc.contact, rig, res.metrics);
    if (sc.contact->compare_uncompensated && sc.contact->compensation != force::ModelKind::None && sc.contact->surface_z_mm)
      compareUncompensated(sc, out_dir, res);
  }
  checkExpectations(res.metrics, sc.expect, res.failures);
  if (!sc.baseline)
    checkArmSafety(am.max_v_ratio, am.max_a_ratio, am.violations, am.clearance(), res.failures);
  if (!out_dir.empty()) {
    trace.commit();
    writeMetrics(out_dir, metricsDocument(sc, res));
    trace.plots(out_dir, model, sc.name);
    renderFigures(out_dir);
  }
  return res;
}

}  // namespace phri::scenario
