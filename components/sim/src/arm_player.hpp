// The part of phri-sim that every scenario has: the simulated arm on joint_states and
// phri/arm/joint_velocity_command, the arm's mode request, the scenario clock (t = 0 when the
// controller commands in the requested mode), the faults of every model on sim/faults, and the
// host-stall watch. What else a scenario has (its task and obstacles, or a platform in a world) is
// a stage (player.hpp) that the one player steps after the arm.
#pragma once

#include "fault_msg.hpp"
#include "scenario_clock.hpp"

#include "phri/core/dds.hpp"
#include "phri/core/host_stall.hpp"
#include "phri/core/log.hpp"
#include "phri/core/process.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/scenario/scenario.hpp"
#include "phri/sim/arm_sim.hpp"
#include "phri/sim/writer_watch.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>
#include <phri_msgs/simPubSubTypes.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

namespace phri::sim_process {

class ArmPlayer {
 public:
  using Clock = std::chrono::steady_clock;

  ArmPlayer(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model, arm::Mode requested);
  ~ArmPlayer();
  ArmPlayer(const ArmPlayer&) = delete;
  ArmPlayer& operator=(const ArmPlayer&) = delete;

  // The sensor -> command chain's name in the health message's latencies: from a joint_states
  // sample's write here to the arrival here of the command computed from it.
  static constexpr const char* kChainName = "chain/joint_states->phri/arm/joint_velocity_command";

  // Active: the stall watch starts (at the loop's priority) and the mode request goes out
  // (transient-local: the controller gets it whenever it joins).
  // None: another component requests the mode.
  void activate(const std::optional<phri::msg::ArmModeRequest>& request);

  // One loop tick: the pending command (judged at its arrival), a missed command deadline, the
  // scenario time, the arm's motion. Returns the tick's dt in scenario time.
  // stage_wait: what the stage's start waits for (nullptr: nothing).
  double advance(Clock::time_point now, const char* stage_wait = nullptr);

  void publishJointState();
  // The arm's faults and `more` (the other models'), each marked when a host stall explains it.
  void publishFaults(std::vector<sim::Fault> more = {});

  bool started() const { return clock_.started(); }
  double t() const { return t_; }
  const sim::ArmSim& arm() const { return arm_; }
  std::uint32_t badCommands() const { return bad_commands_; }
  std::size_t faultCount() const { return arm_.faultCount(); }

 private:
  void onCommand(const phri::msg::JointVelocityCommand& m);

  Logger logger_;
  dds::Participant& participant_;
  LatencyHistogram chain_;
  const kin::ChainModel& model_;
  sim::ArmSim arm_;
  std::unique_ptr<StallWatch> stall_watch_;
  // Simulated arm: phri-sim publishes joint_states; external: it follows the driver's.
  std::optional<phri::dds::Writer<sensor_msgs::msg::JointStatePubSubType>> joint_states_;
  kin::JointVector measured_q_, measured_v_;  // an external arm's newest measurement (guarded by mutex_)
  bool have_measured_ = false;
  phri::dds::Writer<phri::msg::ArmModeRequestPubSubType> mode_;
  phri::dds::Writer<phri::msg::SimFaultPubSubType> faults_;
  std::mutex mutex_;
  kin::JointVector pending_cmd_;
  bool pending_ = false;
  Clock::time_point pending_at_{};
  std::atomic<bool> deadline_missed_{false};
  phri::dds::Reader<phri::msg::JointVelocityCommandPubSubType> commands_;
  ScenarioClock clock_;
  Clock::time_point waiting_since_{};  // the first command before the clock could start
  bool start_wait_said_ = false;
  phri::dds::Reader<phri::msg::ArmStatusPubSubType> status_;
  sensor_msgs::msg::JointState js_;
  double t_ = 0;
  Clock::time_point last_tick_ = Clock::now();
  bool rest_reported_ = false;
  std::uint32_t bad_commands_ = 0;
  std::uint64_t last_sequence_ = 0, lost_commands_ = 0, command_gaps_ = 0;  // on the listener thread
  sim::WriterWatch writers_{"phri/arm/joint_velocity_command"};
  std::vector<sim::Fault> own_faults_;
  // Last: destroyed first, so its listener never outlives what it writes to.
  std::optional<phri::dds::Reader<sensor_msgs::msg::JointStatePubSubType>> measured_;
};

}  // namespace phri::sim_process
