// phri-sim's one scenario player: the arm (ArmPlayer) and a stage with the rest of the scenario.
#pragma once

#include "arm_player.hpp"

#include <memory>
#include <string>
#include <vector>

namespace phri::sim_process {

// A stream published every `every` ticks of the loop's time grid, at its own phase. `tick` counts
// the grid's periods since the loop started, the ones it overran included, so an overrun does not
// delay a stream: the next tick publishes it (counting executed ticks instead stretched the 100 Hz
// joint_states to 11-14 ms whenever the loop overran). Each stream has its own phase: all of them on
// one tick (joint_states, ground truth, wrench, odometry and the laser's ray casting every 10th)
// made that tick take up to 2.5 ms of the 1 ms period. joint_states and the ground truth keep phase
// 0 (the recorder pairs them by time).
class Divider {
 public:
  Divider(long every, long phase) : every_(std::max(1L, every)), phase_(phase % every_), last_(slot(0)) {}
  bool operator()(long tick) {
    const long s = slot(tick);
    if (s == last_) return false;
    last_ = s;
    return true;
  }

 private:
  long slot(long tick) const {
    const long d = tick - phase_;
    return d >= 0 ? d / every_ : -((-d + every_ - 1) / every_);
  }
  long every_, phase_, last_;
};
enum StreamPhase : long { kPhaseTruth = 0, kPhaseWrench = 1, kPhaseTask = 2, kPhaseScan = 3, kPhaseObstacles = 7,
                          kPhaseObject = 8 };

// What a scenario adds to the arm: its task source, its obstacles, its other models and their
// topics. Stepped once per loop tick after the arm moved.
class Stage {
 public:
  virtual ~Stage() = default;
  virtual arm::Mode requestedMode() const = 0;
  virtual phri::msg::ArmModeRequest modeRequest() const = 0;
  // False when another component requests the mode (the supervisor running a task).
  virtual bool sendsModeRequest() const { return true; }
  // tick counts loop ticks (publication dividers); dt is 0 until the scenario clock starts.
  virtual void step(const ArmPlayer& arm, double dt, long tick) = 0;
  virtual std::vector<sim::Fault> takeFaults() { return {}; }
  virtual std::string summary() const { return ""; }  // for the closing log line
  // What the scenario clock waits for besides the controller (nullptr: nothing): an arm scenario
  // seen through images waits for phri-perception's first obstacle set (as the truth's would be
  // there from the start), a mobile one for base control's inputs.
  virtual const char* startWait() const { return nullptr; }
};

// An arm scenario: the scenario's task (mode and hand twist), its obstacles as perception would see
// them (noise, dropouts), the ground truth, and the wrist sensor when `sim.ft_sensor` is given.
std::unique_ptr<Stage> makeArmStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model);
// A mobile scenario (`platform:`): the platform in its world, the laser, the person holding the hand,
// the wrist sensor, the arm obstacles and objects in the world frame, odometry and cmd_vel.
std::unique_ptr<Stage> makePlatformStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model);

}  // namespace phri::sim_process
