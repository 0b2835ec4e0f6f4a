// phri run with a mobile scenario (`platform:` section): phri-sim (arm, platform, laser, F/T sensor,
// the person) with phri-arm-control, phri-base-control and phri-force-sensing over loopback DDS.
// The person's pull reaches the arm only through the F/T sensor and force sensing's admittance, the
// platform only through the VES: the same chain as on the robot. Writes the run folder: the
// scenario played, the generated component configs, the recording (CSV), metrics.json, a top view
// and the offline run of the same scenario for comparison.
#include "run_mobile.hpp"
#include "task_log.hpp"

#include "phri/core/atomic_file.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/drivers/process_params.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/supervisor/process_params.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <iomanip>
#include <map>
#include <sstream>
#include "phri/kinematics/kinematics.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"

#include <cmath>
#include <fstream>
#include <limits>

namespace phri::run_cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// The components' configs, written from the structs the scenario was read into.
void writeComponentConfigs(const scenario::Scenario& sc, const LivePlan& plan) {
  writeArmControlConfig(sc, plan);
  base::BaseProcessParams b;
  b.robot = plan.robot;
  b.rate_hz = sc.platform->control_rate_hz;
  b.laser_mount_xy_yaw = sc.platform->laser.mount_xy_yaw;
  b.ves = sc.platform->ves;
  writeFileAtomically((plan.out / "base_control.yaml").string(), config::toYaml(b));
  force::ForceProcessParams f;
  f.robot = plan.robot;
  f.end_effector = "hand";
  f.rate_hz = sc.platform->ft_sensor.rate_hz;
  f.admittance = sc.platform->admittance;
  writeFileAtomically((plan.out / "force_sensing.yaml").string(), config::toYaml(f));
  supervisor::SupervisorParams sp;
  sp.rate_hz = sc.platform->control_rate_hz;
  sp.speech = sc.platform->speech;
  writeFileAtomically((plan.out / "supervisor.yaml").string(), config::toYaml(sp));
  supervisor::SpeechProcessParams speech;
  speech.output = supervisor::SpeechOutput::Wav;  // a run folder keeps what was said
  writeFileAtomically((plan.out / "speech.yaml").string(), config::toYaml(speech));
}

// What phri-speech said during the run (phri/speech/utterance): speech.csv and the counts by rule.
struct SpeechLog {
  std::mutex mutex;
  std::vector<phri::msg::SpeechUtterance> said;
  dds::Reader<phri::msg::SpeechUtterancePubSubType> reader;
  explicit SpeechLog(dds::Participant& p)
      : reader(p, "phri/speech/utterance", 0, [this](const phri::msg::SpeechUtterance& u) {
          std::lock_guard<std::mutex> lock(mutex);
          said.push_back(u);
        }) {}
  void write(const fs::path& out, json& m) {
    std::lock_guard<std::mutex> lock(mutex);
    std::ostringstream csv;
    csv << "said_wall_s,requested_wall_s,rule,text,phi1_deg,l2_mm,f2,f_way,condition_held_s,duration_s,wav_file\n";
    std::map<std::string, int> counts;
    double max_latency = 0;
    for (const auto& u : said) {
      const double at = seconds(u.header().stamp()), asked = seconds(u.requested());
      max_latency = std::max(max_latency, at - asked);
      const std::string rule = u.rule().c_str();
      ++counts[rule];
      csv << std::fixed << std::setprecision(3) << at << "," << asked << "," << rule << ",\"" << u.text().c_str() << "\","
          << u.cause().phi1_rad() * 180 / M_PI << "," << u.cause().l2_mm() << "," << u.cause().f2() << "," << u.cause().f_way() << ","
          << u.cause().condition_s() << "," << u.duration_s() << "," << fs::path(u.wav_file().c_str()).filename().string() << "\n";
    }
    writeFileAtomically((out / "speech.csv").string(), csv.str());
    for (const auto& [p, n] : {std::pair{"move_right", 0}, {"move_left", 0}, {"proceed", 0}, {"pull_hard", 0},
                               {"push_hard", 0}, {"too_fast", 0}}) {
      (void)n;
      m[std::string("said_") + p] = counts["ves." + std::string(p)];
    }
    m["said_emergency_stop"] = counts["safety.emergency_stop"];
    m["speech_request_to_said_max_s"] = said.empty() ? json(nullptr) : json(max_latency);
  }
};

struct TruthSample {
  double t = 0;
  sim::Pose2 base;
  Eigen::Vector2d hand, human;
};
TruthSample truthSample(const phri::msg::GroundTruth& m) {
  TruthSample s;
  s.t = seconds(m.header().stamp());
  const auto& q = m.base_pose_mm().orientation();
  s.base = {m.base_pose_mm().position().x(), m.base_pose_mm().position().y(), 2 * std::atan2(q.z(), q.w())};
  s.hand = {m.hand_mm().x(), m.hand_mm().y()};
  s.human = {m.human_hand_mm().x(), m.human_hand_mm().y()};
  return s;
}

// The platform: its clearance to the ground obstacles, its path, the top view; recording/ground_truth.csv.
struct PlatformTruth {
  std::vector<TruthSample> samples;
  double min_clearance_mm = std::numeric_limits<double>::infinity(), max_x_mm = -1e18;
};
PlatformTruth platformTruth(const LiveRecorder& rec, const scenario::Scenario& sc, const fs::path& out) {
  PlatformTruth r;
  const sim::World world(sc.platform->ground_obstacles);
  sim::Primitives prims;
  scenario::TopView view;
  view.obstacles = sc.platform->ground_obstacles;
  view.footprint_radius_mm = sc.platform->base.footprint_radius_mm;
  AtomicOfstream gcsv((out / "recording" / "ground_truth.csv").string());
  gcsv << "t_s,platform_x_mm,platform_y_mm,platform_yaw_rad,hand_x_mm,hand_y_mm,human_x_mm,human_y_mm,clearance_mm\n";
  for (const auto& m : rec.truth()) {
    const TruthSample s = truthSample(m);
    world.primitivesAt(s.t, prims);
    const double c = sim::signedDistance(prims, s.base.position()) - sc.platform->base.footprint_radius_mm;
    r.min_clearance_mm = std::min(r.min_clearance_mm, c);
    r.max_x_mm = std::max(r.max_x_mm, s.base.x_mm);
    view.platform.push_back(s.base);
    view.hand.push_back(s.hand);
    view.human.push_back(s.human);
    gcsv << s.t << "," << s.base.x_mm << "," << s.base.y_mm << "," << s.base.yaw_rad << "," << s.hand.x() << ","
         << s.hand.y() << "," << s.human.x() << "," << s.human.y() << "," << c << "\n";
    r.samples.push_back(s);
  }
  gcsv.commit();
  scenario::plotTopView((out / "top_view.png").string(), sc.name + " (live): top view", view);
  return r;
}

// The arm links' clearance to the arm obstacles (world frame, through the platform pose of the same instant).
std::optional<double> armClearance(const LiveRecorder& rec, const scenario::Scenario& sc, const kin::ChainModel& model,
                                   const std::vector<TruthSample>& truth) {
  std::optional<double> best;
  if (sc.arm_obstacles.empty() || truth.empty()) return best;
  const int n = model.nq();
  kin::ChainData d(model);
  std::size_t ti = 0;
  for (const auto& s : rec.joints()) {
    if (static_cast<int>(s.q.size()) != n) continue;
    while (ti + 1 < truth.size() && truth[ti].t < s.t) ++ti;
    kin::JointVector q(n);
    for (int i = 0; i < n; ++i) q[i] = s.q[static_cast<std::size_t>(i)];
    kin::forwardKinematics(model, d, q);
    for (const auto& o : sc.arm_obstacles) {
      if (s.t < o.appear_s || s.t >= o.vanish_s) continue;
      const kin::Vec3 local = truth[ti].base.pointToBase(scenario::obstacleAt(o, s.t), sc.platform->arm_base_height_mm);
      const double c = scenario::linkClearance(kin::shoulder(model, d), kin::elbow(model, d), kin::wrist(model, d),
                                               kin::hand(model, d), local, sc.link_radius_mm, o.radius_mm);
      best = std::min(best.value_or(c), c);
    }
  }
  return best;
}

// The live platform path against the offline one: the largest distance to the offline polyline.
double platformPathDeviation(const std::vector<TruthSample>& live, const std::vector<Eigen::Vector2d>& ref) {
  double deviation = 0;
  for (const auto& s : live) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < ref.size(); ++k) {
      const Eigen::Vector2d ab = ref[k] - ref[k - 1];
      const double l2 = ab.squaredNorm();
      const double u = l2 > 0 ? std::clamp((s.base.position() - ref[k - 1]).dot(ab) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, (s.base.position() - (ref[k - 1] + u * ab)).norm());
    }
    if (std::isfinite(best)) deviation = std::max(deviation, best);
  }
  return deviation;
}
}  // namespace

// The joint transportation from the ground truth (world frame): when the object was lifted off its
// rest (take_lift_mm), released, and how far from the person's destination it ended (x, y).
void transportMetrics(const LiveRecorder& rec, const scenario::Scenario& sc, json& m) {
  const auto& tr = *sc.platform->transport;
  const double rest_z = sc.platform->objects.front().handle_mm[2];
  std::optional<double> lifted, released, grasped;
  kin::Vec3 last = kin::Vec3::Zero();
  bool any = false;
  for (const auto& s : rec.truth()) {  // the run is over: nothing writes it now
    const double t = seconds(s.header().stamp());
    const kin::Vec3 o(s.object_mm().x(), s.object_mm().y(), s.object_mm().z());
    if (s.object_held() && !grasped) grasped = t;
    if (s.object_held() && !lifted && o.z() - rest_z >= tr.take_lift_mm) lifted = t;
    if (!s.object_held() && grasped && !released) released = t;
    last = o, any = true;
  }
  m["object_grasped_s"] = grasped ? json(*grasped) : json(nullptr);
  m["object_lifted_s"] = lifted ? json(*lifted) : json(nullptr);
  m["object_released_s"] = released ? json(*released) : json(nullptr);
  m["object_to_destination_mm"] = any ? json(std::hypot(last.x() - tr.destination_mm[0], last.y() - tr.destination_mm[1])) : json(nullptr);
  m["transport_done"] = m.value("task_state", json(nullptr)) == json("succeeded") ? 1 : 0;
}

void insertEmulatedDevices(const scenario::Scenario& sc, LivePlan& plan) {
  std::vector<launch::ComponentEntry> added;
  if (plan.external_arm) {  // planEmulatedArm wrote their configs
    added.push_back(liveComponent(plan, "lwa_emulator", "phri-lwa-emulator", "lwa_emulator.yaml", 89, false, /*stops_last*/ true));
    added.push_back(liveComponent(plan, "lwa_driver", "phri-lwa-driver", "lwa.yaml", 88));
  }
  if (plan.emulated_laser) {
    drivers::UrgEmulatorProcessParams e;
    e.serial = "pty:urg-run";
    writeFileAtomically((plan.out / "urg_emulator.yaml").string(), config::toYaml(e));
    drivers::UrgDriverProcessParams d;
    d.serial = e.serial;
    writeFileAtomically((plan.out / "urg.yaml").string(), config::toYaml(d));
    // Normal scheduling: at a real-time priority above their drivers the emulators' loops starved
    // every control loop of the two cores (the passage froze at 0.45 s).
    added.push_back(liveComponent(plan, "urg_emulator", "phri-urg-emulator", "urg_emulator.yaml", 0, false, /*stops_last*/ true));
    added.push_back(liveComponent(plan, "urg_driver", "phri-urg-driver", "urg.yaml", 70));
  }
  if (plan.emulated_ft) {
    // The emulated sensor's own calibration (config/drivers beside the robots), kept in the run
    // folder; the driver reads it from the sensor, as on the robot.
    const fs::path cal = fs::path(plan.robot).parent_path().parent_path() / "drivers" / "ftc50_calibration.yaml";
    writeFileAtomically((plan.out / "ft_sensor_calibration.yaml").string(),
                        config::toYaml(config::loadFile<drivers::FtCalibrationFile>(cal.string())));
    drivers::FtEmulatorProcessParams e;
    e.can = "unix:ft-run";
    e.calibration = "ft_sensor_calibration.yaml";
    writeFileAtomically((plan.out / "ft_emulator.yaml").string(), config::toYaml(e));
    drivers::FtDriverProcessParams d;
    d.can = e.can;
    // At the sensor model's rate, its deadline three periods as phri-sim's.
    d.rate_hz = sc.platform ? sc.platform->ft_sensor.rate_hz : sc.contact ? sc.contact->sensor.rate_hz : sc.sim.ft_sensor->rate_hz;
    d.stale_s = 3.0 / d.rate_hz;
    d.reply_timeout_s = std::min(0.008, 0.8 / d.rate_hz);
    writeFileAtomically((plan.out / "ft.yaml").string(), config::toYaml(d));
    added.push_back(liveComponent(plan, "ft_emulator", "phri-ft-emulator", "ft_emulator.yaml", 0, false, /*stops_last*/ true));
    added.push_back(liveComponent(plan, "ft_driver", "phri-ft-driver", "ft.yaml", 79));
  }
  if (plan.emulated_base) {
    const auto& b = sc.platform->base;
    drivers::WheelEmulatorProcessParams e;
    e.can = "unix:wheels-run";
    writeFileAtomically((plan.out / "wheel_emulator.yaml").string(), config::toYaml(e));
    drivers::WheelDriverProcessParams d;
    d.can = e.can;
    // The platform model's geometry, limits and deadline; one exchange per VES period.
    d.rate_hz = sc.platform->control_rate_hz;
    d.wheel_radius_mm = b.wheel_radius_mm, d.track_mm = b.track_mm;
    d.max_wheel_speed_rad_s = b.max_wheel_speed_rad_s, d.max_wheel_acceleration_rad_s2 = b.max_wheel_acceleration_rad_s2;
    d.command_deadline_s = b.command_deadline_s;
    d.drive_silent_s = b.command_deadline_s;
    d.start_x_mm = sc.platform->start.x_mm, d.start_y_mm = sc.platform->start.y_mm, d.start_yaw_deg = sc.platform->start.yaw_deg;
    writeFileAtomically((plan.out / "wheels.yaml").string(), config::toYaml(d));
    added.push_back(liveComponent(plan, "wheel_emulator", "phri-wheel-emulator", "wheel_emulator.yaml", 0, false, /*stops_last*/ true));
    added.push_back(liveComponent(plan, "wheel_driver", "phri-wheel-driver", "wheels.yaml", 76));
  }
  plan.system.components.insert(plan.system.components.begin() + 1, added.begin(), added.end());
}

// phri-perception for a joint transportation that sees its handle (sim.task_object_from: images):
// the simulator's rig and the default classes, the neck on the arm's base, looking at the handle
// once it sees one and otherwise where the person will lower the robot's hand (the initial hand,
// 150 mm lower: the arrival's signal is 100 mm).
void writeMobilePerceptionConfig(const scenario::Scenario& sc, const LivePlan& plan) {
  const kin::ChainModel model = kin::ChainModel::fromYamlFile(plan.robot);
  kin::ChainData d(model);
  kin::forwardKinematics(model, d, scenario::initialConfiguration(sc, model));
  const kin::Vec3 gaze = kin::hand(model, d) - kin::Vec3(0, 0, 150);
  writeSimulatorPerceptionConfig(sc, plan, "handle", {gaze.x(), gaze.y(), gaze.z()});
}

int runMobile(const scenario::Scenario& sc, LivePlan& plan) {
  writeComponentConfigs(sc, plan);
  plan.system.components = {liveComponent(plan, "sim", "phri-sim", "scenario.yaml", 91, /*ends_run*/ true, /*stops_last*/ true),
                            liveComponent(plan, "arm_control", "phri-arm-control", "arm_control.yaml", 80),
                            liveComponent(plan, "base_control", "phri-base-control", "base_control.yaml", 75),
                            liveComponent(plan, "force_sensing", "phri-force-sensing", "force_sensing.yaml", 78),
                            // Normal scheduling: speech rules at the VES's rate and synthesis are no control loop.
                            liveComponent(plan, "supervisor", "phri-supervisor", "supervisor.yaml", 0),
                            liveComponent(plan, "speech", "phri-speech", "speech.yaml", 0)};
  if (sc.sim.task_object_from == scenario::ObstacleSource::Images) {
    // Normal scheduling, as in the arm runs from images (docs/perception.md).
    writeMobilePerceptionConfig(sc, plan);
    plan.system.components.insert(plan.system.components.begin() + 1,
                                  liveComponent(plan, "perception", "phri-perception", "perception.yaml", 0));
  }
  insertEmulatedDevices(sc, plan);
  LiveRecorder rec(plan, sc);
  SpeechLog speech(rec.participant());
  TaskLog tasks(rec.participant());
  const int rc = rec.run(plan, [&rec] {
    std::lock_guard<std::mutex> lock(rec.mutex());
    const double x = rec.truth().empty() ? 0.0 : rec.truth().back().base_pose_mm().position().x();
    char buf[48];
    std::snprintf(buf, sizeof buf, ", platform x %6.0f mm", x);
    return std::string(buf);
  });
  const scenario::ScenarioResult off =
      scenario::runMobileScenario(scenario::loadScenario((plan.out / "scenario.yaml").string()), (plan.out / "offline").string());

  const kin::ChainModel model = kin::ChainModel::fromYamlFile(plan.robot);
  json m;
  m["scenario"] = sc.name;
  m["runner"] = "live";
  m["launch_exit_code"] = rc;
  m["outcome"] = runOutcome(rc);
  rec.finish(plan, model, sc.name, m);
  const PlatformTruth pt = platformTruth(rec, sc, plan.out);
  const std::optional<double> arm_clear = armClearance(rec, sc, model, pt.samples);
  const double deviation = platformPathDeviation(pt.samples, off.platform_path);  // in memory
  m["platform_path_deviation_from_offline_mm"] = deviation;
  // Where each run ended (a live run that stopped short keeps every sample near the offline path).
  m["platform_end_gap_from_offline_mm"] = pt.samples.empty() || off.platform_path.empty()
                                              ? json(nullptr)
                                              : json((pt.samples.back().base.position() - off.platform_path.back()).norm());
  // Past the blocking obstacles (as the offline metric): the first time the platform's x exceeded pass_x_mm.
  if (sc.platform->pass_x_mm) {
    json passed = nullptr;
    for (const auto& s : pt.samples)
      if (s.base.position().x() > *sc.platform->pass_x_mm) {
        passed = s.t;
        break;
      }
    m["passed_s"] = passed;
  }
  m["platform_collisions"] = m["faults_by_kind"].value("platform_collision", 0);
  m["min_platform_clearance_mm"] = std::isfinite(pt.min_clearance_mm) ? json(pt.min_clearance_mm) : json(nullptr);
  m["min_obstacle_clearance_mm"] = arm_clear ? json(*arm_clear) : json(nullptr);
  m["max_platform_x_mm"] = pt.max_x_mm;
  speech.write(plan.out, m);
  tasks.write(plan.out, m);
  if (sc.platform->transport) transportMetrics(rec, sc, m);
  m["offline"] = scenario::metricsJson(off.metrics);
  scenario::writeMetrics(plan.out, m);  // atomically
  scenario::renderFigures(plan.out.string());
  std::printf("[run] %s: %zu fault(s), platform clearance min %.0f mm, platform x max %.0f mm, path within %.0f mm of "
              "the offline run's\n", sc.name.c_str(), rec.faults().size(), pt.min_clearance_mm, pt.max_x_mm, deviation);
  rec.printStallSummary();
  std::printf("[run] run folder: %s\n", plan.out.string().c_str());
  return rc;
}

}  // namespace phri::run_cli
