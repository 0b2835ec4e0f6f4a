// phri run SCENARIO.yaml [--out DIR] [--duration S]: the live system on loopback DDS. Starts phri-sim
// (which plays the scenario) and phri-arm-control through the launcher, records the topics, shows
// progress, and writes the run folder: the scenario played, the recording, metrics.json, plots, and
// the offline run of the same scenario for comparison.
#include "exit_codes.hpp"
#include "launch.hpp"
#include "run_mobile.hpp"
#include "stall_ledger.hpp"
#include "phri/arm_control/process_params.hpp"
#include "phri/scenario/plot.hpp"
#include "phri/scenario/run_folder.hpp"
#include "phri/scenario/runner.hpp"
#include "phri/core/dds.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>

#include <sched.h>
#include <unistd.h>

namespace phri::run_cli {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct Sample {
  double t = 0;
  std::vector<double> q, qdot;
};
struct Truth {
  double t = 0;
  kin::Vec3 hand = kin::Vec3::Zero();
  std::vector<std::pair<kin::Vec3, double>> obstacles;
};
struct FaultRecord {
  double t = 0;
  int kind = 0, joint = -1;
  double value = 0, limit = 0;
  std::string detail;
  bool during_host_stall = false;
};

struct Recording {
  std::mutex mutex;
  std::vector<Sample> joints;
  std::vector<Truth> truth;
  std::vector<FaultRecord> faults;
  std::atomic<double> t{0};
};

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

// The scenario as played: duration overridden, robot path made absolute.
std::string writePlayedScenario(const scenario::Scenario& sc, double duration, const fs::path& out) {
  YAML::Node node = YAML::LoadFile(sc.file);
  node["duration_s"] = duration;
  node["robot"] = fs::absolute(fs::path(sc.file).parent_path() / sc.robot).lexically_normal().string();
  const fs::path file = out / "scenario.yaml";
  std::ofstream(file) << "# played by phri run from " << sc.file << "\n" << node << "\n";
  return file.string();
}

// The arm controller's config, written from the structs the scenario was read into.
std::string writeControllerConfig(const scenario::Scenario& sc, const fs::path& out) {
  arm::ArmProcessParams p;
  p.robot = fs::absolute(fs::path(sc.file).parent_path() / sc.robot).lexically_normal().string();
  p.rate_hz = sc.sim.controller_rate_hz;
  p.controller = sc.controller;
  const fs::path file = out / "arm_control.yaml";
  writeFileAtomically(file.string(), config::toYaml(p));
  return file.string();
}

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


struct Args {
  std::string file, out;
  double duration = 0;
  int domain = -1;
  std::string log_level = "warn";
};

int run(const Args& a) {
  const scenario::Scenario sc = scenario::loadScenario(a.file);
  if (sc.mobile()) return runMobile(a.file, a.out, a.duration, a.domain, a.log_level);
  const double duration = a.duration > 0 ? a.duration : sc.duration_s;
  const fs::path out = a.out.empty() ? fs::path("runs") / sc.name : fs::path(a.out);
  fs::create_directories(out / "recording");
  const std::string played = writePlayedScenario(sc, duration, out);
  const std::string arm_cfg = writeControllerConfig(sc, out);
  const kin::ChainModel model = scenario::scenarioRobot(sc);

  launch::SystemConfig sys;
  sys.profile = "phri_loopback";
  launch::ComponentEntry sim;
  sim.name = "sim";
  sim.executable = "phri-sim";
  sim.config = fs::absolute(played).string();
  sim.ends_run = true;
  sim.args = {"--rt-priority", "70"};  // real-time where permitted (a warning otherwise)
  launch::ComponentEntry arm;
  arm.name = "arm_control";
  arm.executable = "phri-arm-control";
  arm.config = fs::absolute(arm_cfg).string();
  arm.args = {"--rt-priority", "80"};
  sys.components = {sim, arm};
  launch::LaunchOptions lo;
  lo.domain_id = a.domain >= 0 ? a.domain : launch::freshDomain();
  lo.duration_s = duration + 60;  // a cap: the simulator ends the run at the scenario's end
  lo.log_level = a.log_level;
  lo.self_dir = fs::canonical("/proc/self/exe").parent_path().string();

  // The recorder: on the same domain, loopback; real-time where permitted, so that a deadline miss it
  // reports is the publishers' and not its own scheduling.
  {
    sched_param sp{};
    sp.sched_priority = 60;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0)
      std::fprintf(stderr, "[run] real-time scheduling not permitted here: deadline misses may include the recorder's own delays\n");
  }
  Recording rec;
  auto logger = makeLogger("run", a.log_level);
  dds::Participant participant({lo.domain_id, dds::resolveProfilesFile(""), "phri_loopback", "phri-run"}, logger);
  dds::Reader<phri::msg::JointVelocityCommandPubSubType> commands(participant, "phri/arm/joint_velocity_command",
                                                                  sc.sim.controller_rate_hz);
  // Deadline misses count while the scenario plays: until its last joint state arrives (after that
  // the simulator stops and the controller, rightly, stops commanding).
  StallWatch stall_watch;
  const double watch_t0 = StallWatch::nowSeconds();
  std::atomic<bool> playing{true};
  MissLedger command_misses(commands, sc.sim.controller_rate_hz, playing);
  dds::Reader<sensor_msgs::msg::JointStatePubSubType> js(participant, "joint_states", sc.sim.joint_state_rate_hz,
      [&](const sensor_msgs::msg::JointState& m) {
        const double t = seconds(m.header().stamp());
        {
          std::lock_guard<std::mutex> lock(rec.mutex);
          rec.joints.push_back({t, m.position(), m.velocity()});
        }
        rec.t = t;
        if (t >= duration - 1.5 / sc.sim.joint_state_rate_hz) playing = false;
      });
  MissLedger js_misses(js, sc.sim.joint_state_rate_hz, playing);
  dds::Reader<phri::msg::GroundTruthPubSubType> gt(participant, "sim/ground_truth", sc.sim.joint_state_rate_hz,
      [&rec](const phri::msg::GroundTruth& m) {
        Truth t;
        t.t = seconds(m.header().stamp());
        t.hand = {m.hand_mm().x(), m.hand_mm().y(), m.hand_mm().z()};
        for (const auto& o : m.arm_obstacles())
          t.obstacles.emplace_back(kin::Vec3(o.position_mm().x(), o.position_mm().y(), o.position_mm().z()), o.effective_radius_mm());
        std::lock_guard<std::mutex> lock(rec.mutex);
        rec.truth.push_back(std::move(t));
      });
  dds::Reader<phri::msg::SimFaultPubSubType> faults(participant, "sim/faults", 0, [&rec](const phri::msg::SimFault& m) {
    std::lock_guard<std::mutex> lock(rec.mutex);
    rec.faults.push_back(FaultRecord{seconds(m.header().stamp()), static_cast<int>(m.kind()), m.joint(), m.value(), m.limit(), std::string(m.detail()),
                                     m.during_host_stall()});
  });

  std::atomic<bool> done{false};
  const bool tty = isatty(STDOUT_FILENO);
  std::thread progress([&] {
    int k = 0;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      if (++k % (tty ? 1 : 8) != 0) continue;
      const double t = rec.t.load();
      const int filled = static_cast<int>(30 * std::clamp(t / duration, 0.0, 1.0));
      std::size_t nf;
      {
        std::lock_guard<std::mutex> lock(rec.mutex);
        nf = rec.faults.size();
      }
      std::printf("%s[run] t = %5.1f / %.1f s [%s%s] faults %zu, command deadline misses %llu%s", tty ? "\r" : "", t,
                  duration, std::string(static_cast<std::size_t>(filled), '#').c_str(),
                  std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), nf,
                  static_cast<unsigned long long>(command_misses.misses()),
                  tty ? "" : "\n");
      std::fflush(stdout);
    }
  });
  const int rc = launch::runSystem(sys, fs::absolute(out).string(), lo);
  done = true;
  progress.join();
  if (tty) std::printf("\n");

  // The offline run of the same scenario, for comparison.
  scenario::Scenario offline = scenario::loadScenario(played);
  const scenario::ScenarioResult off = scenario::runArmScenario(offline, (out / "offline").string());

  std::lock_guard<std::mutex> lock(rec.mutex);
  const int n = model.nq();
  double max_v = 0, min_clear = 1e300;
  bool any_obstacle = false;
  kin::ChainData d(model);
  std::ofstream jcsv(out / "recording" / "joint_states.csv");
  jcsv << "t_s";
  for (int i = 0; i < n; ++i) jcsv << ",q" << i + 1 << "_rad";
  for (int i = 0; i < n; ++i) jcsv << ",qdot" << i + 1 << "_rad_s";
  jcsv << "\n";
  std::vector<double> ts;
  std::vector<std::vector<double>> vs(static_cast<std::size_t>(n));
  for (const auto& s : rec.joints) {
    if (static_cast<int>(s.q.size()) != n) continue;
    jcsv << s.t;
    for (double v : s.q) jcsv << "," << v;
    for (double v : s.qdot) jcsv << "," << v;
    jcsv << "\n";
    ts.push_back(s.t);
    for (int i = 0; i < n; ++i) {
      const double v = s.qdot[static_cast<std::size_t>(i)];
      max_v = std::max(max_v, std::abs(v) / model.limits()[static_cast<std::size_t>(i)].max_velocity_rad_s);
      vs[static_cast<std::size_t>(i)].push_back(v * 180 / M_PI);
    }
  }
  std::ofstream gcsv(out / "recording" / "ground_truth.csv");
  gcsv << "t_s,hand_x_mm,hand_y_mm,hand_z_mm,obstacles\n";
  std::vector<kin::Vec3> live_path;
  std::size_t ji = 0;
  for (const auto& t : rec.truth) {
    gcsv << t.t << "," << t.hand.x() << "," << t.hand.y() << "," << t.hand.z() << "," << t.obstacles.size() << "\n";
    if (t.t > 0) live_path.push_back(t.hand);
    // Clearance: the joint state of the same instant (both at the sim's publication ticks).
    while (ji + 1 < rec.joints.size() && rec.joints[ji].t < t.t) ++ji;
    if (!t.obstacles.empty() && ji < rec.joints.size() && static_cast<int>(rec.joints[ji].q.size()) == n) {
      kin::JointVector q(n);
      for (int i = 0; i < n; ++i) q[i] = rec.joints[ji].q[static_cast<std::size_t>(i)];
      kin::forwardKinematics(model, d, q);
      for (const auto& [c, r] : t.obstacles) {
        any_obstacle = true;
        min_clear = std::min(min_clear, scenario::linkClearance(kin::shoulder(model, d), kin::elbow(model, d), kin::wrist(model, d),
                                                           kin::hand(model, d), c, sc.link_radius_mm, r));
      }
    }
  }
  std::ofstream fcsv(out / "recording" / "faults.csv");
  fcsv << "t_s,kind,joint,value,limit,during_host_stall,detail\n";
  std::size_t faults_in_stalls = 0;
  for (const auto& f : rec.faults) {
    fcsv << f.t << "," << f.kind << "," << f.joint << "," << f.value << "," << f.limit << "," << f.during_host_stall
         << ",\"" << f.detail << "\"\n";
    faults_in_stalls += f.during_host_stall ? 1 : 0;
  }
  // Against the offline run's hand path, in memory (it starts at the initial hand position).
  const double deviation = pathDeviation(live_path, off.hand_path);

  json m;
  m["scenario"] = sc.name;
  m["duration_s"] = duration;
  m["launch_exit_code"] = rc;
  m["faults"] = rec.faults.size();
  m["faults_during_host_stalls"] = faults_in_stalls;
  stall_watch.stop();
  const StallLog stalls = stall_watch.snapshot();
  const long long cmd_misses = static_cast<long long>(command_misses.misses());
  m["deadline_misses"] = {{"phri/arm/joint_velocity_command", cmd_misses}, {"joint_states", js_misses.misses()}};
  m["deadline_misses_during_host_stalls"] = {{"phri/arm/joint_velocity_command", command_misses.duringHostStalls(stalls)},
                                             {"joint_states", js_misses.duringHostStalls(stalls)}};
  m["host_stalls"] = stallsJson(stalls);
  writeStallRecordings(out / "recording", stalls, watch_t0,
                       {{"phri/arm/joint_velocity_command", &command_misses}, {"joint_states", &js_misses}});
  m["samples"] = {{"joint_states", rec.joints.size()}, {"sim/ground_truth", rec.truth.size()},
                  {"phri/arm/joint_velocity_command", commands.counters().samples.load()}};
  m["max_joint_velocity_ratio"] = max_v;
  m["min_obstacle_clearance_mm"] = any_obstacle ? json(min_clear) : json(nullptr);
  m["hand_path_deviation_from_offline_mm"] = deviation;
  json offm;
  for (const auto& [k, v] : off.metrics.values) offm[k] = v ? json(*v) : json(nullptr);
  m["offline"] = offm;
  scenario::writeMetrics(out, m);  // atomically
  std::vector<double> lo_v, hi_v;
  for (const auto& l : model.limits()) {
    lo_v.push_back(-l.max_velocity_rad_s * 180 / M_PI);
    hi_v.push_back(l.max_velocity_rad_s * 180 / M_PI);
  }
  scenario::plotJointSeries((out / "joint_velocities.png").string(), sc.name + " (live): joint velocities and limits", "deg/s",
                       ts, vs, lo_v, hi_v);
  scenario::renderFigures(out.string());
  std::printf("[run] %s: %zu fault(s), %lld command deadline miss(es), hand path within %.2f mm of the offline run\n",
              sc.name.c_str(), rec.faults.size(), cmd_misses, deviation);
  printStallSummary(stalls, faults_in_stalls, command_misses.duringHostStalls(stalls));
  std::printf("[run] run folder: %s\n", out.string().c_str());
  return rc;
}
}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args args;
  auto* r = app.add_subcommand("run", "run a scenario live: phri-sim + the components over loopback DDS");
  r->add_option("scenario", args.file, "scenario YAML")->required()->check(CLI::ExistingFile);
  r->add_option("--out", args.out, "run folder (default runs/<name>)");
  r->add_option("--duration", args.duration, "seconds of scenario time (default: the scenario's)");
  r->add_option("--domain", args.domain, "DDS domain id (default: a fresh one)");
  r->add_option("--log-level", args.log_level, "log level of the components");
  r->callback([&rc] {
    rc = cli::guarded("phri run", [] { return run(args); });
  });
}

}  // namespace phri::run_cli
