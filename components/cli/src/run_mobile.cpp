// phri run with a mobile scenario (`platform:` section): phri-sim (arm, platform, laser, F/T sensor,
// the person) with phri-arm-control, phri-base-control and phri-force-sensing over loopback DDS.
// The person's pull reaches the arm only through the F/T sensor and force sensing's admittance, the
// platform only through the VES: the same chain as on the robot. Writes the run folder: the
// scenario played, the generated component configs, the recording (CSV), metrics.json, a top view
// and the offline run of the same scenario for comparison.
#include "run_mobile.hpp"
#include "stall_ledger.hpp"
#include "fault_kind.hpp"

#include "launch.hpp"
#include "phri/arm_control/process_params.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"
#include "phri/core/dds.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include <unistd.h>

namespace phri::run_cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

struct TruthSample {
  double t = 0;
  sim::Pose2 base;
  Eigen::Vector2d hand, human;
};
}  // namespace

int runMobile(const std::string& file, const std::string& out_arg, double duration_arg, int domain,
              const std::string& log_level) {
  const scenario::Scenario sc = scenario::loadScenario(file);
  const double duration = duration_arg > 0 ? duration_arg : sc.duration_s;
  const fs::path out = out_arg.empty() ? fs::path("runs") / sc.name : fs::path(out_arg);
  fs::create_directories(out / "recording");
  const std::string robot = fs::absolute(fs::path(sc.file).parent_path() / sc.robot).lexically_normal().string();
  // The scenario as played, and one config per component, generated from it.
  YAML::Node node = YAML::LoadFile(sc.file);
  node["duration_s"] = duration;
  node["robot"] = robot;
  std::ofstream(out / "scenario.yaml") << "# played by phri run from " << sc.file << "\n" << node << "\n";
  {  // the components' configs, written from the structs the scenario was read into
    arm::ArmProcessParams a;
    a.robot = robot;
    a.rate_hz = sc.sim.controller_rate_hz;
    a.controller = sc.controller;
    writeFileAtomically((out / "arm_control.yaml").string(), config::toYaml(a));
    base::BaseProcessParams b;
    b.robot = robot;
    b.rate_hz = sc.platform->control_rate_hz;
    b.laser_mount_xy_yaw = sc.platform->laser.mount_xy_yaw;
    b.ves = sc.platform->ves;
    writeFileAtomically((out / "base_control.yaml").string(), config::toYaml(b));
    force::ForceProcessParams f;
    f.robot = robot;
    f.end_effector = "hand";
    f.rate_hz = sc.platform->ft_sensor.rate_hz;
    f.admittance = sc.platform->admittance;
    writeFileAtomically((out / "force_sensing.yaml").string(), config::toYaml(f));
  }
  launch::SystemConfig sys;
  sys.profile = "phri_loopback";
  const auto entry = [&](const std::string& name, const std::string& exe, const std::string& cfg, bool ends,
                         const std::string& prio) {
    launch::ComponentEntry e;
    e.name = name, e.executable = exe, e.config = fs::absolute(out / cfg).string(), e.ends_run = ends;
    e.args = {"--rt-priority", prio};
    return e;
  };
  sys.components = {entry("sim", "phri-sim", "scenario.yaml", true, "70"),
                    entry("arm_control", "phri-arm-control", "arm_control.yaml", false, "80"),
                    entry("base_control", "phri-base-control", "base_control.yaml", false, "75"),
                    entry("force_sensing", "phri-force-sensing", "force_sensing.yaml", false, "78")};
  launch::LaunchOptions lo;
  lo.domain_id = domain >= 0 ? domain : launch::freshDomain();
  lo.duration_s = duration + 60;
  lo.log_level = log_level;
  lo.self_dir = fs::canonical("/proc/self/exe").parent_path().string();

  auto logger = makeLogger("run", log_level);
  dds::Participant participant({lo.domain_id, dds::resolveProfilesFile(""), "phri_loopback", "phri-run"}, logger);
  std::mutex mutex;
  std::vector<TruthSample> truth;
  std::vector<phri::msg::SimFault> faults;
  std::atomic<double> sim_t{0};
  dds::Reader<phri::msg::JointVelocityCommandPubSubType> arm_cmd(participant, "phri/arm/joint_velocity_command", sc.sim.controller_rate_hz);
  dds::Reader<geometry_msgs::msg::TwistPubSubType> base_cmd(participant, "cmd_vel", sc.platform->control_rate_hz);
  StallWatch stall_watch;
  const double watch_t0 = StallWatch::nowSeconds();
  std::atomic<bool> playing{true};
  MissLedger arm_misses(arm_cmd, sc.sim.controller_rate_hz, playing), base_misses(base_cmd, sc.platform->control_rate_hz, playing);
  dds::Reader<phri::msg::GroundTruthPubSubType> gt(participant, "sim/ground_truth", sc.sim.joint_state_rate_hz, [&](const phri::msg::GroundTruth& m) {
    TruthSample s;
    s.t = seconds(m.header().stamp());
    const auto& q = m.base_pose_mm().orientation();
    s.base = {m.base_pose_mm().position().x(), m.base_pose_mm().position().y(), 2 * std::atan2(q.z(), q.w())};
    s.hand = {m.hand_mm().x(), m.hand_mm().y()};
    s.human = {m.human_hand_mm().x(), m.human_hand_mm().y()};
    sim_t = s.t;
    // Deadline misses count while the scenario plays (after it the controllers rightly stop).
    if (s.t >= duration - 0.02) playing = false;
    std::lock_guard<std::mutex> lock(mutex);
    truth.push_back(s);
  });
  struct JointSample {
    double t;
    std::vector<double> q, qdot;
  };
  std::vector<JointSample> joints;
  dds::Reader<sensor_msgs::msg::JointStatePubSubType> js(participant, "joint_states", sc.sim.joint_state_rate_hz, [&](const sensor_msgs::msg::JointState& m) {
    std::lock_guard<std::mutex> lock(mutex);
    joints.push_back({seconds(m.header().stamp()), m.position(), m.velocity()});
  });
  dds::Reader<phri::msg::SimFaultPubSubType> fr(participant, "sim/faults", 0, [&](const phri::msg::SimFault& m) {
    std::lock_guard<std::mutex> lock(mutex);
    faults.push_back(m);
  });
  std::atomic<bool> done{false};
  const bool tty = isatty(STDOUT_FILENO);
  std::thread progress([&] {
    int k = 0;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      if (++k % (tty ? 1 : 8) != 0) continue;
      const double t = sim_t.load();
      const int filled = static_cast<int>(30 * std::clamp(t / duration, 0.0, 1.0));
      double x = 0;
      std::size_t nf = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!truth.empty()) x = truth.back().base.x_mm;
        nf = faults.size();
      }
      std::printf("%s[run] t = %5.1f / %.1f s [%s%s] platform x %6.0f mm, faults %zu%s", tty ? "\r" : "", t, duration,
                  std::string(static_cast<std::size_t>(filled), '#').c_str(),
                  std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), x, nf, tty ? "" : "\n");
      std::fflush(stdout);
    }
  });
  const int rc = launch::runSystem(sys, fs::absolute(out).string(), lo);
  done = true;
  progress.join();
  if (tty) std::printf("\n");
  const scenario::Scenario played = scenario::loadScenario((out / "scenario.yaml").string());
  const scenario::ScenarioResult off = scenario::runMobileScenario(played, (out / "offline").string());

  std::lock_guard<std::mutex> lock(mutex);
  const sim::World world(sc.platform->ground_obstacles);
  sim::Primitives prims;
  double min_clear = std::numeric_limits<double>::infinity(), max_x = -1e18;
  scenario::TopView view;
  view.obstacles = sc.platform->ground_obstacles;
  view.footprint_radius_mm = sc.platform->base.footprint_radius_mm;
  std::ofstream gcsv(out / "recording" / "ground_truth.csv");
  gcsv << "t_s,platform_x_mm,platform_y_mm,platform_yaw_rad,hand_x_mm,hand_y_mm,human_x_mm,human_y_mm,clearance_mm\n";
  for (const auto& s : truth) {
    world.primitivesAt(s.t, prims);
    const double c = sim::signedDistance(prims, s.base.position()) - sc.platform->base.footprint_radius_mm;
    min_clear = std::min(min_clear, c);
    max_x = std::max(max_x, s.base.x_mm);
    view.platform.push_back(s.base);
    view.hand.push_back(s.hand);
    view.human.push_back(s.human);
    gcsv << s.t << "," << s.base.x_mm << "," << s.base.y_mm << "," << s.base.yaw_rad << "," << s.hand.x() << ","
         << s.hand.y() << "," << s.human.x() << "," << s.human.y() << "," << c << "\n";
  }
  // The arm: joint velocities against their limits, and the links' clearance to the arm obstacles
  // (world frame, through the platform pose of the same instant).
  const kin::ChainModel model = kin::ChainModel::fromYamlFile(robot);
  const int n = model.nq();
  kin::ChainData d(model);
  double max_v = 0, arm_clear = std::numeric_limits<double>::infinity();
  std::vector<double> ts;
  std::vector<std::vector<double>> vs(static_cast<std::size_t>(n));
  std::ofstream jcsv(out / "recording" / "joint_states.csv");
  jcsv << "t_s";
  for (int i = 0; i < n; ++i) jcsv << ",q" << i + 1 << "_rad";
  for (int i = 0; i < n; ++i) jcsv << ",qdot" << i + 1 << "_rad_s";
  jcsv << "\n";
  std::size_t ti = 0;
  for (const auto& s : joints) {
    if (static_cast<int>(s.q.size()) != n || static_cast<int>(s.qdot.size()) != n) continue;
    jcsv << s.t;
    for (double v : s.q) jcsv << "," << v;
    for (double v : s.qdot) jcsv << "," << v;
    jcsv << "\n";
    ts.push_back(s.t);
    for (int i = 0; i < n; ++i) {
      max_v = std::max(max_v, std::abs(s.qdot[static_cast<std::size_t>(i)]) / model.limits()[static_cast<std::size_t>(i)].max_velocity_rad_s);
      vs[static_cast<std::size_t>(i)].push_back(s.qdot[static_cast<std::size_t>(i)] * 180 / M_PI);
    }
    if (sc.arm_obstacles.empty() || truth.empty()) continue;
    while (ti + 1 < truth.size() && truth[ti].t < s.t) ++ti;
    const sim::Pose2& p = truth[ti].base;
    kin::JointVector q(n);
    for (int i = 0; i < n; ++i) q[i] = s.q[static_cast<std::size_t>(i)];
    kin::forwardKinematics(model, d, q);
    for (const auto& o : sc.arm_obstacles) {
      if (s.t < o.appear_s || s.t >= o.vanish_s) continue;
      const kin::Vec3 local = p.pointToBase(scenario::obstacleAt(o, s.t), sc.platform->arm_base_height_mm);
      arm_clear = std::min(arm_clear, scenario::linkClearance(kin::shoulder(model, d), kin::elbow(model, d), kin::wrist(model, d),
                                                         kin::hand(model, d), local, sc.link_radius_mm, o.radius_mm));
    }
  }
  std::vector<double> lo_v, hi_v;
  for (const auto& l : model.limits()) lo_v.push_back(-l.max_velocity_rad_s * 180 / M_PI), hi_v.push_back(l.max_velocity_rad_s * 180 / M_PI);
  scenario::plotJointSeries((out / "joint_velocities.png").string(), sc.name + " (live): joint velocities and limits", "deg/s", ts, vs, lo_v, hi_v);
  std::map<std::string, int> by_kind;
  std::ofstream fcsv(out / "recording" / "faults.csv");
  fcsv << "t_s,kind,joint,value,limit,during_host_stall,detail\n";
  std::size_t faults_in_stalls = 0;
  for (const auto& f : faults) {
    const std::string detail(f.detail().c_str());
    by_kind[faultKindName(f.kind())]++;
    faults_in_stalls += f.during_host_stall() ? 1 : 0;
    fcsv << seconds(f.header().stamp()) << "," << static_cast<int>(f.kind()) << "," << f.joint() << "," << f.value() << ","
         << f.limit() << "," << f.during_host_stall() << ",\"" << detail << "\"\n";
  }
  // The live platform path against the offline one: largest distance to the offline polyline.
  double deviation = 0;
  {
    const std::vector<Eigen::Vector2d>& ref = off.platform_path;  // in memory
    for (const auto& s : truth) {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 1; k < ref.size(); ++k) {
        const Eigen::Vector2d ab = ref[k] - ref[k - 1];
        const double l2 = ab.squaredNorm();
        const double u = l2 > 0 ? std::clamp((s.base.position() - ref[k - 1]).dot(ab) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, (s.base.position() - (ref[k - 1] + u * ab)).norm());
      }
      if (std::isfinite(best)) deviation = std::max(deviation, best);
    }
  }
  json m;
  m["scenario"] = sc.name;
  m["runner"] = "live";
  m["platform_path_deviation_from_offline_mm"] = deviation;
  m["duration_s"] = duration;
  m["launch_exit_code"] = rc;
  m["faults"] = faults.size();
  m["faults_by_kind"] = by_kind;
  m["faults_during_host_stalls"] = faults_in_stalls;
  m["platform_collisions"] = by_kind.count("platform_collision") ? by_kind["platform_collision"] : 0;
  stall_watch.stop();
  const StallLog stalls = stall_watch.snapshot();
  m["deadline_misses"] = {{"phri/arm/joint_velocity_command", arm_misses.misses()}, {"cmd_vel", base_misses.misses()}};
  m["deadline_misses_during_host_stalls"] = {{"phri/arm/joint_velocity_command", arm_misses.duringHostStalls(stalls)},
                                             {"cmd_vel", base_misses.duringHostStalls(stalls)}};
  m["host_stalls"] = stallsJson(stalls);
  writeStallRecordings(out / "recording", stalls, watch_t0,
                       {{"phri/arm/joint_velocity_command", &arm_misses}, {"cmd_vel", &base_misses}});
  m["samples"] = {{"sim/ground_truth", truth.size()}, {"joint_states", joints.size()}, {"phri/arm/joint_velocity_command", arm_cmd.counters().samples.load()},
                  {"cmd_vel", base_cmd.counters().samples.load()}};
  m["min_platform_clearance_mm"] = std::isfinite(min_clear) ? json(min_clear) : json(nullptr);
  m["max_joint_velocity_ratio"] = max_v;
  m["min_obstacle_clearance_mm"] = std::isfinite(arm_clear) ? json(arm_clear) : json(nullptr);

  m["max_platform_x_mm"] = max_x;
  json offm;
  for (const auto& [k, v] : off.metrics.values) offm[k] = v ? json(*v) : json(nullptr);
  m["offline"] = offm;
  scenario::writeMetrics(out, m);  // atomically
  scenario::plotTopView((out / "top_view.png").string(), sc.name + " (live): top view", view);
  scenario::renderFigures(out.string());
  std::printf("[run] %s: %zu fault(s), platform clearance min %.0f mm, platform x max %.0f mm, path within %.0f mm of "
              "the offline run's\n", sc.name.c_str(), faults.size(), min_clear, max_x, deviation);
  printStallSummary(stalls, faults_in_stalls, arm_misses.duringHostStalls(stalls) + base_misses.duringHostStalls(stalls));
  std::printf("[run] run folder: %s\n", out.string().c_str());
  return rc;
}

}  // namespace phri::run_cli
