// phri run SCENARIO.yaml [--out DIR] [--duration S]: the live system on loopback DDS. Starts phri-sim
// (which plays the scenario) and phri-arm-control through the launcher, records the topics, shows
// progress, and writes the run folder: the scenario played, the recording, metrics.json, plots, and
// the offline run of the same scenario for comparison.
#include "exit_codes.hpp"
#include "list_option.hpp"
#include "live_recorder.hpp"
#include "phri/drivers/process_params.hpp"
#include "run_mobile.hpp"
#include "task_log.hpp"
#include "phri/core/security.hpp"
#include "phri/core/atomic_file.hpp"
#include "phri/core/msg_time.hpp"
#include "phri//scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>
#include <phri_msgs/supervisorPubSubTypes.h>
#include "phri/supervisor/process_params.hpp"
#include "phri/force_sensing/process_params.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>

namespace phri::run_cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

double pathDeviation(const std::vector<kin::Vec3>& live, const std::vector<kin::Vec3>& ref) {
  // Largest distance from a live hand position to the offline polyline.
  double worst = 0;
  for (const auto& p : live) {
    double best = 1e300;
    for (std::size_t k = 1; k < ref.size(); ++k) {
      const kin::Vec3 ab = ref[k] - ref[k - 1];
      const double l2 = ab.squaredNorm();
      const double t = l2 > 0 ? std::clamp((p - ref[k - 1]).dot(ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, (p - (ref[k - 1] + t * ab)).norm());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The arm run's own metrics from the recorded ground truth: the hand's path, and the links'
// clearance to the true obstacles at the joint state of the same instant.
struct ArmTruth {
  std::vector<kin::Vec3> hand_path;
  std::optional<double> min_clearance_mm;
};
ArmTruth armTruth(const LiveRecorder& rec, const scenario::Scenario& sc, const kin::ChainModel& model, const fs::path& out) {
  ArmTruth r;
  const int n = model.nq();
  kin::ChainData d(model);
  const auto& joints = rec.joints();
  AtomicOfstream gcsv((out / "recording" / "ground_truth.csv").string());
  gcsv << "t_s,hand_x_mm,hand_y_mm,hand_z_mm,obstacles\n";
  std::size_t ji = 0;
  for (const auto& g : rec.truth()) {
    const double t = seconds(g.header().stamp());
    const kin::Vec3 hand(g.hand_mm().x(), g.hand_mm().y(), g.hand_mm().z());
    gcsv << t << "," << hand.x() << "," << hand.y() << "," << hand.z() << "," << g.arm_obstacles().size() << "\n";
    if (t > 0) r.hand_path.push_back(hand);
    // Both at the simulator's publication ticks.
    while (ji + 1 < joints.size() && joints[ji].t < t) ++ji;
    if (g.arm_obstacles().empty() || ji >= joints.size() || static_cast<int>(joints[ji].q.size()) != n) continue;
    kin::JointVector q(n);
    for (int i = 0; i < n; ++i) q[i] = joints[ji].q[static_cast<std::size_t>(i)];
    kin::forwardKinematics(model, d, q);
    for (const auto& o : g.arm_obstacles()) {
      const kin::Vec3 c(o.position_mm().x(), o.position_mm().y(), o.position_mm().z());
      const double clear = scenario::linkClearance(kin::shoulder(model, d), kin::elbow(model, d), kin::wrist(model, d),
                                                   kin::hand(model, d), c, sc.link_radius_mm, o.effective_radius_mm());
      r.min_clearance_mm = std::min(r.min_clearance_mm.value_or(clear), clear);
    }
  }
  gcsv.commit();
  return r;
}

// phri-perception for a live arm run from images: the simulator's rig and the default classes; the
// neck holds its gaze on the middle of the workspace the scenario uses (its obstacles' paths and
// the initial hand), so every obstacle stays in view.
void writePerceptionConfig(const scenario::Scenario& sc, const LivePlan& plan) {
  const kin::ChainModel model = scenario::scenarioRobot(sc);
  kin::ChainData d(model);
  kin::forwardKinematics(model, d, scenario::initialConfiguration(sc, model));
  Eigen::Vector3d sum = kin::hand(model, d);
  int n = 1;
  for (const auto& o : sc.obstacles)
    for (int i = 0; i <= 10; ++i) {
      const double t = o.appear_s + (std::min(o.vanish_s, sc.duration_s) - o.appear_s) * i / 10.0;
      sum += scenario::obstacleAt(o, t), ++n;
    }
  const Eigen::Vector3d gaze = sum / n;
  // The neck keeps the target in view when perception sees it too (track_grasp_drop, Fig 4.9).
  writeSimulatorPerceptionConfig(sc, plan, sc.sim.task_object_from == scenario::ObstacleSource::Images ? "target" : "",
                                 {gaze.x(), gaze.y(), gaze.z()});
}

// The wrist sensor's raw stream of a grasp scenario (recording/force_raw.csv): the object's weight
// must show on it, as the step of the reading across the grasp (scenario time stamps; 0.1 s windows: the hand turns while it tracks, and the tool's own weight turns with it).
struct WrenchLog {
  std::mutex mutex;
  std::vector<std::array<double, 4>> samples;  // t, fx, fy, fz (sensor frame)
  dds::Reader<geometry_msgs::msg::WrenchStampedPubSubType> reader;
  explicit WrenchLog(dds::Participant& p)
      : reader(p, "force/raw", 0, [this](const geometry_msgs::msg::WrenchStamped& w) {
          std::lock_guard<std::mutex> lock(mutex);
          samples.push_back({seconds(w.header().stamp()), w.wrench().force().x(), w.wrench().force().y(), w.wrench().force().z()});
        }) {}
  void write(const fs::path& out, std::optional<double> grasped_s, json& m) {
    std::lock_guard<std::mutex> lock(mutex);
    AtomicOfstream csv((out / "recording" / "force_raw.csv").string());
    csv << "t_s,fx_n,fy_n,fz_n\n";
    for (const auto& s : samples) csv << s[0] << "," << s[1] << "," << s[2] << "," << s[3] << "\n";
    csv.commit();
    m["object_weight_step_n"] = nullptr;
    if (!grasped_s) return;
    Eigen::Vector3d before = Eigen::Vector3d::Zero(), after = Eigen::Vector3d::Zero();
    int nb = 0, na = 0;
    for (const auto& s : samples) {
      const double dt = s[0] - *grasped_s;
      if (dt > -0.12 && dt < -0.02) before += Eigen::Vector3d(s[1], s[2], s[3]), ++nb;
      if (dt > 0.02 && dt < 0.12) after += Eigen::Vector3d(s[1], s[2], s[3]), ++na;
    }
    if (nb > 0 && na > 0) m["object_weight_step_n"] = (after / na - before / nb).norm();
  }
};

// A contact scenario: the true contact force from the first contact at the setpoint (within 1 N)
// plus the settle time to the end of the run (the drawing and the hold after it).
void contactMetrics(const LiveRecorder& rec, const scenario::ContactSpec& c, json& m) {
  std::optional<double> from;
  double lo = std::numeric_limits<double>::infinity(), hi = 0, path = 0;
  std::optional<kin::Vec3> last;
  for (const auto& s : rec.truth()) {
    const double t = seconds(s.header().stamp()), f = s.contact_force_n();
    if (!from && std::abs(f - c.admittance.force_setpoint_n) <= 1.0) from = t;
    if (!from || t < *from + c.settle_s) continue;
    lo = std::min(lo, f), hi = std::max(hi, f);
    const kin::Vec3 h(s.hand_mm().x(), s.hand_mm().y(), 0);
    if (last) path += (h - *last).norm();
    last = h;
  }
  m["contact_first_s"] = from ? json(*from) : json(nullptr);
  m["contact_force_min_n"] = from ? json(lo) : json(nullptr);
  m["contact_force_max_n"] = from ? json(hi) : json(nullptr);
  m["contact_path_mm"] = path;  // in the surface's plane, while in contact
}

void graspMetrics(const LiveRecorder& rec, const std::map<std::string, double>& task, json& m) {
  std::optional<double> grasped_at, released_at, grasp_error;
  kin::Vec3 last = kin::Vec3::Zero();
  bool any = false;
  for (const auto& s : rec.truth()) {
    const double t = seconds(s.header().stamp());
    const kin::Vec3 o(s.object_mm().x(), s.object_mm().y(), s.object_mm().z());
    const kin::Vec3 h(s.hand_mm().x(), s.hand_mm().y(), s.hand_mm().z());
    if (s.object_held() && !grasped_at) grasped_at = t, grasp_error = (o - h).norm();
    if (!s.object_held() && grasped_at && !released_at) released_at = t;
    last = o, any = true;
  }
  const kin::Vec3 goal(task.at("goal_x_mm"), task.at("goal_y_mm"), task.at("goal_z_mm"));  // required by the scenario
  m["object_grasped_s"] = grasped_at ? json(*grasped_at) : json(nullptr);
  m["object_grasp_error_mm"] = grasp_error ? json(*grasp_error) : json(nullptr);
  m["object_released_s"] = released_at ? json(*released_at) : json(nullptr);
  m["object_final_to_goal_mm"] = any ? json((last - goal).norm()) : json(nullptr);
}

struct Args {
  std::string file, out;
  double duration = 0;
  int domain = -1;
  std::string log_level = "warn";
  arm::StepTrigger arm_trigger = arm::StepTrigger::Timer;
  bool keep_going = false;
  std::string profile = "phri_loopback";
  std::vector<std::string> netns;  // COMPONENT=NAMESPACE
  std::string security;            // a `phri security init` directory: DDS Security for every participant
  std::string arm_device = "simulated";  // simulated | emulated: phri-lwa-driver on phri-lwa-emulator
  std::string laser_device = "simulated";  // simulated | emulated: phri-urg-driver on phri-urg-emulator
  std::string ft_device = "simulated";     // simulated | emulated: phri-ft-driver on phri-ft-emulator
  std::string base_device = "simulated";   // simulated | emulated: phri-wheel-driver on phri-wheel-emulator
  std::string hand_device = "simulated";   // simulated | emulated: phri-bh8-driver on phri-bh8-emulator
};

// The played scenario (scenario.yaml in the run folder) with sim.<key>: external.
void leaveDeviceToDriver(const scenario::Scenario& sc, const LivePlan& plan, const char* key, const char* why) {
  const fs::path played = plan.out / "scenario.yaml";
  YAML::Node node = YAML::LoadFile(played.string());
  node["sim"][key] = "external";
  std::ostringstream text;
  text << "# played by phri run from " << sc.file << ", " << why << "\n" << node << "\n";
  writeFileAtomically(played.string(), text.str());
}

// The arm through its driver (--arm-device emulated): phri-lwa-emulator's modules powered on in the
// scenario's start pose, phri-lwa-driver on them, phri-sim following the driver's joint_states.
void planEmulatedArm(const scenario::Scenario& sc, LivePlan& plan) {
  plan.external_arm = true;
  leaveDeviceToDriver(sc, plan, "arm_device", "the arm through phri-lwa-driver");
  const kin::ChainModel model = scenario::scenarioRobot(sc);
  const kin::JointVector q0 = scenario::initialConfiguration(sc, model);
  drivers::LwaEmulatorProcessParams e;
  e.robot = plan.robot;
  e.can = "unix:lwa-run";
  for (int i = 0; i < model.nq(); ++i) e.start_deg.push_back(q0[i] * 180 / M_PI);
  writeFileAtomically((plan.out / "lwa_emulator.yaml").string(), config::toYaml(e));
  drivers::LwaDriverProcessParams d;
  d.robot = plan.robot;
  d.can = e.can;
  d.rate_hz = sc.sim.controller_rate_hz;
  d.command_deadline_s = 3.0 / sc.sim.controller_rate_hz;  // phri-sim's drives' deadline
  writeFileAtomically((plan.out / "lwa.yaml").string(), config::toYaml(d));
}

// The laser through its driver (--laser-device emulated): phri-sim's ray cast goes to
// sim/laser_truth, phri-urg-emulator serves it over SCIP, phri-urg-driver publishes `scan`.
void planEmulatedLaser(const scenario::Scenario& sc, LivePlan& plan) {
  plan.emulated_laser = true;
  leaveDeviceToDriver(sc, plan, "laser_device", "the laser through phri-urg-driver");
}

// The wrist sensor through its driver (--ft-device emulated): phri-sim's reading goes to
// sim/ft_truth, phri-ft-emulator turns it into gauge counts, phri-ft-driver publishes force/raw.
void planEmulatedFt(const scenario::Scenario& sc, LivePlan& plan) {
  plan.emulated_ft = true;
  leaveDeviceToDriver(sc, plan, "ft_device", "the wrist sensor through phri-ft-driver");
}

// The platform through its wheel drives (--base-device emulated): phri-wheel-driver obeys cmd_vel
// on phri-wheel-emulator's CiA 402 drives and publishes odom_pose; phri-sim judges the commands and
// follows the odometry.
void planEmulatedBase(const scenario::Scenario& sc, LivePlan& plan) {
  if (sc.platform->base.holonomic())
    throw std::invalid_argument("--base-device emulated: the wheel driver drives a differential platform, '" + sc.name + "' has a holonomic one");
  plan.emulated_base = true;
  leaveDeviceToDriver(sc, plan, "base_device", "the platform through phri-wheel-driver");
}

// The hand through its driver (--hand-device emulated): phri-bh8-driver on phri-bh8-emulator's
// hand, which closes on the object phri-sim hands it on sim/hand_object.
void planEmulatedHand(const scenario::Scenario& sc, LivePlan& plan) {
  if (!sc.grasp) throw std::invalid_argument("--hand-device emulated: '" + sc.name + "' has no hand (grasp:)");
  leaveDeviceToDriver(sc, plan, "hand_device", "the hand through phri-bh8-driver");
  drivers::Bh8EmulatorProcessParams e;
  e.serial = "pty:bh8-run";
  writeFileAtomically((plan.out / "bh8_emulator.yaml").string(), config::toYaml(e));
  drivers::Bh8DriverProcessParams d;
  d.serial = e.serial;
  writeFileAtomically((plan.out / "bh8.yaml").string(), config::toYaml(d));
  // Normal scheduling: the hand's commands take seconds; no control loop waits on them.
  plan.system.components.insert(plan.system.components.begin() + 1,
                                {liveComponent(plan, "bh8_emulator", "phri-bh8-emulator", "bh8_emulator.yaml", 0, false, /*stops_last*/ true),
                                 liveComponent(plan, "bh8_driver", "phri-bh8-driver", "bh8.yaml", 0)});
}

int run(const Args& a) {
  const scenario::Scenario sc = scenario::loadScenario(a.file);
  LivePlan plan = planLiveRun(sc, a.out, a.duration, a.domain, a.log_level);
  plan.arm_trigger = a.arm_trigger;
  plan.launch.keep_going = a.keep_going;
  plan.system.profile = a.profile;
  if (!a.security.empty()) {
    // Every participant of the run takes it from the environment: the components, and this one.
    if (!std::filesystem::is_regular_file(dds::caCertificatePath(a.security)))
      throw std::invalid_argument("--security: " + a.security + " has no ca.cert.pem (make it with `phri security init`)");
    setenv("PHRI_SECURITY_DIR", std::filesystem::absolute(a.security).string().c_str(), 1);
  }
  for (const auto& kv : a.netns) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      throw std::invalid_argument("--netns: expected COMPONENT=NAMESPACE, got '" + kv + "'");
    plan.netns[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (sc.mobile()) {
    if (a.arm_device == "emulated") planEmulatedArm(sc, plan);
    if (a.hand_device != "simulated") throw std::invalid_argument("--hand-device emulated: only arm scenarios with grasp: (not '" + sc.name + "')");
    if (a.laser_device == "emulated") planEmulatedLaser(sc, plan);
    if (a.ft_device == "emulated") planEmulatedFt(sc, plan);
    if (a.base_device == "emulated") planEmulatedBase(sc, plan);
    return runMobile(sc, plan);
  }
  if (a.base_device != "simulated") throw std::invalid_argument("--base-device emulated: a mobile scenario has the platform (not '" + sc.name + "')");
  if (a.hand_device != "simulated" && !sc.grasp) throw std::invalid_argument("--hand-device emulated: '" + sc.name + "' has no hand (grasp:)");
  if (a.laser_device != "simulated") throw std::invalid_argument("--laser-device emulated: a mobile scenario has the laser (not '" + sc.name + "')");
  writeArmControlConfig(sc, plan);
  plan.system.components = {liveComponent(plan, "sim", "phri-sim", "scenario.yaml", 91, /*ends_run*/ true, /*stops_last*/ true),
                            liveComponent(plan, "arm_control", "phri-arm-control", "arm_control.yaml", 80)};
  if (a.arm_device == "emulated") planEmulatedArm(sc, plan);
  if (a.ft_device == "emulated") {
    if (!sc.contact && !sc.sim.ft_sensor)
      throw std::invalid_argument("--ft-device emulated: '" + sc.name + "' has no wrist sensor (contact: or sim.ft_sensor:)");
    planEmulatedFt(sc, plan);
  }
  insertEmulatedDevices(sc, plan);
  if (a.hand_device == "emulated") planEmulatedHand(sc, plan);
  if (sc.sim.arm_obstacles_from == scenario::ObstacleSource::Images) {  // started before the arm controller
    writePerceptionConfig(sc, plan);
    // Normal scheduling: its 30 Hz frames of 7 ms, carried by the tracker's persistence, must not
    // preempt the recorder and the middleware's threads the way the 1 kHz loops may.
    plan.system.components.insert(plan.system.components.begin() + 1,
                                  liveComponent(plan, "perception", "phri-perception", "perception.yaml", 0));
  }
  if (sc.contact) {  // force sensing: the sensor calibrated as offline, the scenario's admittance
    force::ForceProcessParams f;
    f.robot = plan.robot;
    f.end_effector = "tool";
    f.rate_hz = sc.contact->sensor.rate_hz;
    f.range_force_n = sc.contact->sensor.range_force_n, f.range_torque_nm = sc.contact->sensor.range_torque_nm;
    f.admittance = sc.contact->admittance;
    if (sc.contact->compensation != force::ModelKind::None) {
      force::writeCalibration(scenario::contactCalibration(sc), (plan.out / "ft_calibration.yaml").string());
      f.calibration = "ft_calibration.yaml";
    }
    writeFileAtomically((plan.out / "force_sensing.yaml").string(), config::toYaml(f));
    plan.system.components.insert(plan.system.components.begin() + 1,
                                  liveComponent(plan, "force_sensing", "phri-force-sensing", "force_sensing.yaml", 85));
  }
  if (sc.task.supervisor) {  // the supervisor runs the task phri-sim asks for
    supervisor::SupervisorParams sp;
    writeFileAtomically((plan.out / "supervisor.yaml").string(), config::toYaml(sp));
    plan.system.components.push_back(liveComponent(plan, "supervisor", "phri-supervisor", "supervisor.yaml", 0));
  }
  LiveRecorder rec(plan, sc);
  std::optional<TaskLog> tasks;
  std::optional<WrenchLog> wrench;
  if (sc.task.supervisor) tasks.emplace(rec.participant());
  if (sc.grasp && sc.sim.ft_sensor) wrench.emplace(rec.participant());
  const int rc = rec.run(plan, {});

  // The offline run of the same scenario, for comparison.
  const scenario::ScenarioResult off =
      scenario::runArmScenario(scenario::loadScenario((plan.out / "scenario.yaml").string()), (plan.out / "offline").string());
  const kin::ChainModel model = scenario::scenarioRobot(sc);
  json m;
  m["scenario"] = sc.name;
  m["runner"] = "live";
  m["launch_exit_code"] = rc;
  m["outcome"] = runOutcome(rc);
  rec.finish(plan, model, sc.name, m);
  const ArmTruth truth = armTruth(rec, sc, model, plan.out);
  const double deviation = pathDeviation(truth.hand_path, off.hand_path);  // in memory
  m["min_obstacle_clearance_mm"] = truth.min_clearance_mm ? json(*truth.min_clearance_mm) : json(nullptr);
  m["hand_path_deviation_from_offline_mm"] = deviation;
  // Where each run ended (a live run that stopped short keeps every sample near the offline path).
  m["hand_end_gap_from_offline_mm"] = truth.hand_path.empty() || off.hand_path.empty()
                                          ? json(nullptr)
                                          : json((truth.hand_path.back() - off.hand_path.back()).norm());
  m["offline"] = scenario::metricsJson(off.metrics);
  if (tasks) tasks->write(plan.out, m);
  if (sc.contact) contactMetrics(rec, *sc.contact, m);
  if (sc.grasp) {
    graspMetrics(rec, sc.task.supervisor->parameters, m);
    if (wrench)
      wrench->write(plan.out, m["object_grasped_s"].is_number() ? std::optional(m["object_grasped_s"].get<double>()) : std::nullopt, m);
  }
  scenario::writeMetrics(plan.out, m);  // atomically
  scenario::renderFigures(plan.out.string());
  std::printf("[run] %s: %zu fault(s), %llu command deadline miss(es), hand path within %.2f mm of the offline run\n",
              sc.name.c_str(), rec.faults().size(), static_cast<unsigned long long>(rec.armCommandMisses()), deviation);
  rec.printStallSummary();
  std::printf("[run] run folder: %s\n", plan.out.string().c_str());
  return rc;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args args;
  auto* r = app.add_subcommand("run", "run a scenario live: phri-sim + the components over loopback DDS");
  r->add_option("scenario", args.file, "scenario YAML")->required()->check(CLI::ExistingFile);
  r->add_option("--out", args.out, "run folder (default runs/<name>)");
  r->add_option("--duration", args.duration, "seconds of scenario time (default 0: the scenario's)")
      ->check(cli::seconds(3600));
  r->add_option("--domain", args.domain, "DDS domain id (default: a fresh one)")->check(cli::domainId());
  r->add_option("--log-level", args.log_level, "log level of the components");
  r->add_option("--arm-trigger", args.arm_trigger,
                "what starts an arm control step: timer (its own clock) or joint_state (each sample's arrival)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, arm::StepTrigger>{
          {"timer", arm::StepTrigger::Timer}, {"joint_state", arm::StepTrigger::JointState}}));
  r->add_option("--laser-device", args.laser_device,
                 "simulated (phri-sim's laser) or emulated (phri-urg-driver on phri-urg-emulator, fed by phri-sim's ray cast; mobile scenarios)")
      ->check(CLI::IsMember({"simulated", "emulated"}));
  r->add_option("--ft-device", args.ft_device,
                 "simulated (phri-sim's wrist sensor) or emulated (phri-ft-driver on phri-ft-emulator, loaded by phri-sim's reading)")
      ->check(CLI::IsMember({"simulated", "emulated"}));
  r->add_option("--base-device", args.base_device,
                 "simulated (phri-sim's platform) or emulated (phri-wheel-driver on phri-wheel-emulator's CiA 402 drives; mobile scenarios)")
      ->check(CLI::IsMember({"simulated", "emulated"}));
  r->add_option("--hand-device", args.hand_device,
                 "simulated (phri-sim's hand) or emulated (phri-bh8-driver on phri-bh8-emulator's BarrettHand; scenarios with grasp:)")
      ->check(CLI::IsMember({"simulated", "emulated"}));
  r->add_option("--arm-device", args.arm_device,
                 "simulated (phri-sim's drives) or emulated (phri-lwa-driver on phri-lwa-emulator's PowerCube modules)")
      ->check(CLI::IsMember({"simulated", "emulated"}));
  r->add_flag("--keep-going", args.keep_going,
              "a component that fails does not stop the others: each one's own supervision decides (as under systemd)");
  r->add_option("--profile", args.profile,
                "Fast DDS participant profile of every component and the recorder (phri_loopback; across "
                "network namespaces or hosts: phri_hosts, or phri, the default with shared memory)");
  r->add_option("--security", args.security,
                "DDS Security from this `phri security init` directory for every participant (PHRI_SECURITY_DIR)");
  r->add_option("--netns", args.netns,
                "COMPONENT=NAMESPACE: run that component in a network namespace (as on another host); repeatable");
  r->callback([&rc] {
    rc = cli::guarded("phri run", [] { return run(args); });
  });
}

}  // namespace phri::run_cli
