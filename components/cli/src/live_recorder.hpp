// phri run's one live recorder, for arm and mobile scenarios alike: on the run's domain (real-time
// where permitted, so a deadline miss it reports is the publishers' and not its own scheduling) it
// records joint_states, sim/ground_truth and sim/faults, counts each command stream's deadline misses
// while the scenario plays against its own host-stall watch, shows progress, and writes what every
// live run folder has: recording/joint_states.csv, faults.csv, host_stalls.csv, deadline_misses.csv,
// the joint-velocity figure and the common metrics. What is particular to a kind of scenario (the
// hand path and obstacle clearance of an arm run, the platform's path and clearance of a mobile one)
// the caller computes from truth().
#pragma once

#include "launch.hpp"
#include "stall_ledger.hpp"
#include "timing_report.hpp"

#include "phri/arm_control/process_params.hpp"
#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/kinematics/model.hpp"
#include "phri/scenario/scenario.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/basePubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace phri::run_cli {

double seconds(const builtin_interfaces::msg::Time& t);

struct JointRecord {
  double t = 0;
  std::vector<double> q, qdot;
};

// The played scenario (duration set, robot path absolute) and the components' launch entries.
struct LivePlan {
  std::filesystem::path out;
  std::string robot;  // absolute
  double duration_s = 0;
  arm::StepTrigger arm_trigger = arm::StepTrigger::Timer;
  launch::SystemConfig system;
  launch::LaunchOptions launch;
  // Components run as on other hosts: component name -> network namespace (phri run --netns).
  std::map<std::string, std::string> netns;
  // The arm is driven by phri-lwa-driver (phri run --arm-device emulated): its joint_states carry
  // wall-clock stamps, mapped to scenario time through phri-sim's ground truth.
  bool external_arm = false;
  // `scan` comes from phri-urg-driver on phri-urg-emulator, fed by phri-sim's ray cast
  // (phri run --laser-device emulated).
  bool emulated_laser = false;
  // force/raw comes from phri-ft-driver on phri-ft-emulator, loaded by phri-sim's sensor reading
  // (phri run --ft-device emulated).
  bool emulated_ft = false;
  // cmd_vel goes to phri-wheel-driver on phri-wheel-emulator's drives, whose odometry phri-sim
  // follows (phri run --base-device emulated).
  bool emulated_base = false;
};
LivePlan planLiveRun(const scenario::Scenario& sc, const std::string& out, double duration, int domain,
                     const std::string& log_level);
// The arm controller's config (arm_control.yaml in the run folder), written from the structs the
// scenario was read into.
void writeArmControlConfig(const scenario::Scenario& sc, const LivePlan& plan);
// phri-perception's config (perception.yaml) for a run from the simulator's images: the simulator's
// rig and the default classes, the arm drawn (it hides what is behind it); the neck keeps `look_at`'s
// track centred ("" = none) and otherwise rests on `rest_gaze_mm` ({0}).
void writeSimulatorPerceptionConfig(const scenario::Scenario& sc, const LivePlan& plan, const std::string& look_at,
                                    const std::array<double, 3>& rest_gaze_mm);
// A component of the run, its config in the run folder, at a real-time priority (where permitted).
launch::ComponentEntry liveComponent(const LivePlan& plan, const std::string& name, const std::string& executable,
                                     const std::string& config, int rt_priority, bool ends_run = false,
                                     bool stops_last = false);
// metrics.json's "outcome" from the launcher's exit code: "complete", "component_failed" or
// "interrupted" (an interrupted run's metrics cover only what ran).
const char* runOutcome(int launch_exit_code);

class LiveRecorder {
 public:
  // cmd_vel is recorded and its misses counted when the scenario has a platform.
  LiveRecorder(const LivePlan& plan, const scenario::Scenario& sc);
  ~LiveRecorder();

  // Runs the system with a progress line (status(): what the caller adds to it); returns the
  // launcher's exit code.
  int run(const LivePlan& plan, std::function<std::string()> status);

  // After run(): the recordings (no sample arrives any more).
  const std::vector<JointRecord>& joints() const { return joints_; }
  const std::vector<phri::msg::GroundTruth>& truth() const { return truth_; }
  const std::vector<phri::msg::SimFault>& faults() const { return faults_; }
  std::mutex& mutex() { return mutex_; }  // for status() while running
  dds::Participant& participant() { return participant_; }  // for the callers' own readers

  // Writes the recordings and the joint-velocity figure; fills the metrics every live run has.
  void finish(const LivePlan& plan, const kin::ChainModel& model, const std::string& title, nlohmann::json& m);
  std::uint64_t armCommandMisses() const { return arm_misses_->misses(); }
  // The host stalls and the timing table (after finish()).
  void printStallSummary() const;

 private:
  bool realtime_;  // first: the participant's threads inherit the policy
  Logger logger_;
  dds::Participant participant_;
  StallWatch stall_watch_;
  double watch_t0_ = StallWatch::nowSeconds();
  // Deadline misses count while the scenario plays: from t = 0 (the first ground truth past it;
  // before, the system is coming up and the arm holds) to the last joint state.
  std::atomic<bool> playing_{false}, started_{false};
  double duration_s_;
  std::mutex mutex_;
  std::vector<JointRecord> joints_;
  // joint_states and cmd_vel as they came off the wire, for recording/run.mcap.
  struct CdrSample {
    int topic;  // 0 joint_states, 1 cmd_vel
    std::uint64_t log_ns;
    std::vector<std::uint8_t> data;
  };
  std::vector<CdrSample> cdr_;
  std::vector<phri::msg::GroundTruth> truth_;
  std::vector<phri::msg::SimFault> faults_;
  // phri/base/ves_state at the scenario time of the newest joint state when it came (mobile runs):
  // recording/ves_state.csv, what the speech rules saw.
  struct VesRecord {
    double t;
    phri::msg::VesState m;
  };
  std::vector<VesRecord> ves_;
  std::unique_ptr<dds::Reader<phri::msg::VesStatePubSubType>> ves_reader_;
  std::atomic<double> t_{0};
  std::atomic<std::int64_t> truth_offset_ns_{0};  // wall - scenario time (external arm), 0: none yet
  dds::Reader<phri::msg::JointVelocityCommandPubSubType> arm_cmd_;
  std::unique_ptr<MissLedger> arm_misses_;
  std::unique_ptr<dds::Reader<geometry_msgs::msg::TwistPubSubType>> base_cmd_;
  std::unique_ptr<MissLedger> base_misses_;
  std::unique_ptr<dds::Reader<sensor_msgs::msg::JointStatePubSubType>> js_;
  std::unique_ptr<MissLedger> js_misses_;
  std::unique_ptr<dds::Reader<phri::msg::GroundTruthPubSubType>> gt_;
  std::unique_ptr<dds::Reader<phri::msg::SimFaultPubSubType>> fr_;
  std::unique_ptr<HealthLedger> health_;
  std::string timing_table_;
  double start_wall_s_ = 0;  // when the launch began (wall clock)
  StallLog stalls_;
  std::size_t faults_in_stalls_ = 0;
  std::uint64_t misses_in_stalls_ = 0;
};

}  // namespace phri::run_cli
