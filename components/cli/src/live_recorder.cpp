#include "live_recorder.hpp"

#include "fault_kind.hpp"
#include "mcap.hpp"
#include "ros2_schemas.hpp"

#include "phri/arm_control/process_params.hpp"
#include "phri/core/atomic_file.hpp"
#include "phri/perception/params.hpp"
#include "phri/scenario/plot.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <map>

#include <sched.h>
#include <unistd.h>

namespace phri::run_cli {
namespace fs = std::filesystem;
using nlohmann::json;

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + t.nanosec() * 1e-9; }

namespace {
bool enterRealTime(int priority) {
  sched_param sp{};
  sp.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0) return true;
  std::fprintf(stderr, "[run] real-time scheduling not permitted here: deadline misses may include the recorder's own delays\n");
  return false;
}
}  // namespace

LivePlan planLiveRun(const scenario::Scenario& sc, const std::string& out, double duration, int domain,
                     const std::string& log_level) {
  LivePlan p;
  p.duration_s = duration > 0 ? duration : sc.duration_s;
  p.out = out.empty() ? fs::path("runs") / sc.name : fs::path(out);
  fs::create_directories(p.out / "recording");
  p.robot = fs::absolute(fs::path(sc.file).parent_path() / sc.robot).lexically_normal().string();
  // The scenario as played: its duration, its robot where the components find it.
  YAML::Node node = YAML::LoadFile(sc.file);
  node["duration_s"] = p.duration_s;
  node["robot"] = p.robot;
  {
    std::ostringstream text;
    text << "# played by phri run from " << sc.file << "\n" << node << "\n";
    writeFileAtomically((p.out / "scenario.yaml").string(), text.str());
  }
  p.system.profile = "phri_loopback";
  p.launch.domain_id = domain >= 0 ? domain : launch::freshDomain();
  p.launch.duration_s = p.duration_s + 60;  // a cap: the simulator ends the run at the scenario's end
  p.launch.log_level = log_level;
  p.launch.self_dir = fs::canonical("/proc/self/exe").parent_path().string();
  return p;
}

void writeSimulatorPerceptionConfig(const scenario::Scenario& sc, const LivePlan& plan, const std::string& look_at,
                                    const std::array<double, 3>& rest_gaze_mm) {
  perception::PerceptionParams p;
  p.classes = perception::defaultClasses();
  p.rate_hz = sc.sim.obstacle_rate_hz;
  p.look_at = look_at;
  p.source.kind = perception::SourceKind::Simulator;
  p.source.robot = plan.robot;  // the arm hides what is behind it
  p.source.link_radius_mm = sc.link_radius_mm;
  p.rest_gaze_mm = rest_gaze_mm;
  writeFileAtomically((plan.out / "perception.yaml").string(), config::toYaml(p));
}

void writeArmControlConfig(const scenario::Scenario& sc, const LivePlan& plan) {
  arm::ArmProcessParams p;
  p.robot = plan.robot;
  p.rate_hz = sc.sim.controller_rate_hz;
  p.trigger = plan.arm_trigger;
  p.controller = scenario::controllerParams(sc, scenario::scenarioRobot(sc));  // as offline (reach on a platform)
  // phri-sim publishes the obstacles as perception would; on a platform the hand also depends on
  // base control (the platform moves under it) and force sensing (the person's pull); in contact
  // with a surface, on force sensing (the admittance holds the contact force).
  p.supervision.perception = true;
  p.supervision.base_control = sc.platform.has_value();
  p.supervision.force_sensing = sc.platform.has_value() || sc.contact.has_value();  // a contact: the force axis
  writeFileAtomically((plan.out / "arm_control.yaml").string(), config::toYaml(p));
}

const char* runOutcome(int launch_exit_code) {
  return launch_exit_code == 0 ? "complete" : launch_exit_code == 130 ? "interrupted" : "component_failed";
}

launch::ComponentEntry liveComponent(const LivePlan& plan, const std::string& name, const std::string& executable,
                                     const std::string& config, int rt_priority, bool ends_run, bool stops_last) {
  launch::ComponentEntry e;
  e.name = name, e.executable = executable, e.config = fs::absolute(plan.out / config).string(), e.ends_run = ends_run;
  e.stops_last = stops_last;
  e.args = {"--rt-priority", std::to_string(rt_priority)};  // real-time where permitted (a warning otherwise)
  return e;
}

LiveRecorder::LiveRecorder(const LivePlan& plan, const scenario::Scenario& sc)
    // At the level of the components' middleware threads (their loop + 10): a stream's reception
    // here must not wait behind the control loops, or the recorder would count its own delays.
    : realtime_(enterRealTime(90)),
      logger_(makeLogger("run", plan.launch.log_level)),
      participant_({plan.launch.domain_id, dds::resolveProfilesFile(""), plan.system.profile, "phri-run"}, logger_),
      duration_s_(plan.duration_s),
      arm_cmd_(participant_, "phri/arm/joint_velocity_command", sc.sim.controller_rate_hz) {
  arm_misses_ = std::make_unique<MissLedger>(arm_cmd_, playing_);
  if (sc.platform) {
    base_cmd_ = std::make_unique<dds::Reader<geometry_msgs::msg::TwistPubSubType>>(
        participant_, "cmd_vel", sc.platform->control_rate_hz, [this](const geometry_msgs::msg::Twist& m) {
          auto cdr = record_cli::cdrPayload<geometry_msgs::msg::TwistPubSubType>(m);
          std::lock_guard<std::mutex> lock(mutex_);
          cdr_.push_back({1, static_cast<std::uint64_t>(wallNs()), std::move(cdr)});
        });
    base_misses_ = std::make_unique<MissLedger>(*base_cmd_, playing_);
    ves_reader_ = std::make_unique<dds::Reader<phri::msg::VesStatePubSubType>>(
        participant_, "phri/base/ves_state", 0, [this](const phri::msg::VesState& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          ves_.push_back({t_.load(), m});
        });
  }
  const double js_rate = sc.sim.joint_state_rate_hz;
  js_ = std::make_unique<dds::Reader<sensor_msgs::msg::JointStatePubSubType>>(
      participant_, "joint_states", js_rate, [this, js_rate, external = plan.external_arm](const sensor_msgs::msg::JointState& m) {
        double t = seconds(m.header().stamp());
        if (external) {
          // A driver's wall-clock stamp, in scenario time by the newest ground truth's offset
          // (its scenario stamp against its arrival here); none before the first truth sample.
          const std::int64_t off = truth_offset_ns_.load();
          if (off == 0) return;
          t = (static_cast<double>(m.header().stamp().sec()) * 1e9 + m.header().stamp().nanosec() - static_cast<double>(off)) * 1e-9;
        }
        auto cdr = record_cli::cdrPayload<sensor_msgs::msg::JointStatePubSubType>(m);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          joints_.push_back({t, m.position(), m.velocity()});
          cdr_.push_back({0, static_cast<std::uint64_t>(wallNs()), std::move(cdr)});
        }
        t_ = t;
        // Misses count while the scenario plays: after its last joint state the simulator stops
        // and the controllers, rightly, stop commanding.
        if (t >= duration_s_ - 1.5 / js_rate) playing_ = false;
      });
  js_misses_ = std::make_unique<MissLedger>(*js_, playing_);
  gt_ = std::make_unique<dds::Reader<phri::msg::GroundTruthPubSubType>>(
      participant_, "sim/ground_truth", js_rate, [this](const phri::msg::GroundTruth& m) {
        truth_offset_ns_.store(wallNs() - static_cast<std::int64_t>(seconds(m.header().stamp()) * 1e9));
        if (!started_.load() && seconds(m.header().stamp()) > 0) {
          started_ = true;
          playing_ = true;
        }
        std::lock_guard<std::mutex> lock(mutex_);
        truth_.push_back(m);
      });
  fr_ = std::make_unique<dds::Reader<phri::msg::SimFaultPubSubType>>(participant_, "sim/faults", 0,
                                                                      [this](const phri::msg::SimFault& m) {
                                                                        std::lock_guard<std::mutex> lock(mutex_);
                                                                        faults_.push_back(m);
                                                                      });
  health_ = std::make_unique<HealthLedger>(participant_);
}

LiveRecorder::~LiveRecorder() { stall_watch_.stop(); }

int LiveRecorder::run(const LivePlan& plan, std::function<std::string()> status) {
  // Before the progress thread: a bad --netns throws with nothing started.
  launch::SystemConfig system = plan.system;
  for (const auto& [component, ns] : plan.netns) {
    auto it = std::find_if(system.components.begin(), system.components.end(),
                           [&](const launch::ComponentEntry& c) { return c.name == component; });
    if (it == system.components.end()) {
      std::string names;
      for (const auto& c : system.components) names += (names.empty() ? "" : ", ") + c.name;
      throw std::invalid_argument("--netns " + component + "=" + ns + ": no component '" + component +
                                  "' in this run (it has " + names + ")");
    }
    it->netns = ns;
  }
  std::atomic<bool> done{false};
  const bool tty = isatty(STDOUT_FILENO);
  std::thread progress([&] {
    int k = 0;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      if (++k % (tty ? 1 : 8) != 0) continue;
      const double t = t_.load();
      const int filled = static_cast<int>(30 * std::clamp(t / duration_s_, 0.0, 1.0));
      std::size_t nf;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        nf = faults_.size();
      }
      const std::string more = status ? status() : "";
      std::printf("%s[run] t = %5.1f / %.1f s [%s%s] faults %zu, command deadline misses %llu%s%s", tty ? "\r" : "", t,
                  duration_s_, std::string(static_cast<std::size_t>(filled), '#').c_str(),
                  std::string(static_cast<std::size_t>(30 - filled), '.').c_str(), nf,
                  static_cast<unsigned long long>(arm_misses_->misses()), more.c_str(), tty ? "" : "\n");
      std::fflush(stdout);
    }
  });
  start_wall_s_ = static_cast<double>(wallNs()) * 1e-9;
  const int rc = launch::runSystem(system, fs::absolute(plan.out).string(), plan.launch);
  done = true;
  progress.join();
  if (tty) std::printf("\n");
  stall_watch_.stop();
  stalls_ = stall_watch_.snapshot();
  return rc;
}

void LiveRecorder::finish(const LivePlan& plan, const kin::ChainModel& model, const std::string& title, json& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  const fs::path rec = plan.out / "recording";
  // The joints: CSV, and the velocities against their limits.
  const int n = model.nq();
  double max_v = 0;
  std::vector<double> ts;
  std::vector<std::vector<double>> vs(static_cast<std::size_t>(n));
  AtomicOfstream jcsv((rec / "joint_states.csv").string());
  jcsv << "t_s";
  for (int i = 0; i < n; ++i) jcsv << ",q" << i + 1 << "_rad";
  for (int i = 0; i < n; ++i) jcsv << ",qdot" << i + 1 << "_rad_s";
  jcsv << "\n";
  for (const auto& s : joints_) {
    if (static_cast<int>(s.q.size()) != n || static_cast<int>(s.qdot.size()) != n) continue;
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
  jcsv.commit();
  // The same streams as MCAP (the CDR off the wire, ROS 2 definitions): Foxglove and the ROS 2
  // bag tools open it; phri replay plays it.
  {
    mcap::Writer mc((rec / "run.mcap").string());
    std::uint16_t ch[2];
    const char* types[2] = {"sensor_msgs::msg::JointState", "geometry_msgs::msg::Twist"};
    const char* names[2] = {"/joint_states", "/cmd_vel"};
    for (int k = 0; k < (base_cmd_ ? 2 : 1); ++k) {
      const auto& rt = record_cli::rosTypes().at(types[k]);
      ch[k] = mc.addChannel(mc.addSchema(rt.schema_name, "ros2msg", rt.definition), names[k], "cdr");
    }
    for (const auto& c : cdr_)
      if (!c.data.empty()) mc.write(ch[c.topic], c.log_ns, c.log_ns, c.data.data(), c.data.size());
    mc.close();
  }
  std::vector<double> lo_v, hi_v;
  for (const auto& l : model.limits()) lo_v.push_back(-l.max_velocity_rad_s * 180 / M_PI), hi_v.push_back(l.max_velocity_rad_s * 180 / M_PI);
  scenario::plotJointSeries((plan.out / "joint_velocities.png").string(), title + " (live): joint velocities and limits",
                            "deg/s", ts, vs, lo_v, hi_v);
  // The faults, by their typed kind.
  std::map<std::string, int> by_kind;
  AtomicOfstream fcsv((rec / "faults.csv").string());
  fcsv << "t_s,kind,joint,value,limit,during_host_stall,detail\n";
  faults_in_stalls_ = 0;
  for (const auto& f : faults_) {
    by_kind[faultKindName(f.kind())]++;
    faults_in_stalls_ += f.during_host_stall() ? 1 : 0;
    fcsv << seconds(f.header().stamp()) << "," << static_cast<int>(f.kind()) << "," << f.joint() << "," << f.value() << ","
         << f.limit() << "," << f.during_host_stall() << ",\"" << f.detail() << "\"\n";
  }
  fcsv.commit();
  if (ves_reader_) {
    AtomicOfstream vcsv((rec / "ves_state.csv").string());
    vcsv << "t_s,phi1_deg,l2_mm,phi3_deg,m1,f2,f_way,advice,past_limits,inputs_ready,scan_stale\n";
    for (const auto& [t, v] : ves_)
      vcsv << t << "," << v.phi1_rad() * 180 / M_PI << "," << v.l2_mm() << "," << v.phi3_rad() * 180 / M_PI << "," << v.m1() << ","
           << v.f2() << "," << v.f_way() << "," << static_cast<int>(v.advice()) << "," << v.past_limits() << "," << v.inputs_ready() << ","
           << v.scan_stale() << "\n";
    vcsv.commit();
  }
  const char* arm_topic = "phri/arm/joint_velocity_command";
  m["duration_s"] = plan.duration_s;
  m["arm_trigger"] = plan.arm_trigger == arm::StepTrigger::JointState ? "joint_state" : "timer";
  m["faults"] = faults_.size();
  m["faults_by_kind"] = by_kind;
  m["faults_during_host_stalls"] = faults_in_stalls_;
  m["deadline_misses"] = {{arm_topic, arm_misses_->misses()}, {"joint_states", js_misses_->misses()}};
  m["deadline_misses_during_host_stalls"] = {{arm_topic, arm_misses_->duringHostStalls(stalls_)},
                                             {"joint_states", js_misses_->duringHostStalls(stalls_)}};
  m["samples"] = {{"joint_states", joints_.size()}, {"sim/ground_truth", truth_.size()},
                  {arm_topic, arm_cmd_.counters().samples.load()}};
  misses_in_stalls_ = arm_misses_->duringHostStalls(stalls_);
  if (base_misses_) {
    m["deadline_misses"]["cmd_vel"] = base_misses_->misses();
    m["deadline_misses_during_host_stalls"]["cmd_vel"] = base_misses_->duringHostStalls(stalls_);
    m["samples"]["cmd_vel"] = base_cmd_->counters().samples.load();
    misses_in_stalls_ += base_misses_->duringHostStalls(stalls_);
    writeStallRecordings(rec, stalls_, watch_t0_, {{arm_topic, arm_misses_.get()}, {"cmd_vel", base_misses_.get()},
                                                   {"joint_states", js_misses_.get()}});
  } else {
    writeStallRecordings(rec, stalls_, watch_t0_, {{arm_topic, arm_misses_.get()}, {"joint_states", js_misses_.get()}});
  }
  m["host_stalls"] = stallsJson(stalls_);
  m["max_joint_velocity_ratio"] = max_v;
  TimingReport timing = timingReport(health_->snapshot(), participant_, plan.duration_s, start_wall_s_, plan.out);
  m["timing"] = std::move(timing.json);
  timing_table_ = std::move(timing.table);
}

void LiveRecorder::printStallSummary() const {
  run_cli::printStallSummary(stalls_, faults_in_stalls_, misses_in_stalls_);
  std::fputs(timing_table_.c_str(), stdout);
}

}  // namespace phri::run_cli
