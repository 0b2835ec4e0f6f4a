// phri-sim's one scenario player: the arm (ArmPlayer) and a stage with the rest of the scenario.
#pragma once

#include "arm_player.hpp"

#include <memory>
#include <string>
#include <vector>

namespace phri::sim_process {

// Whether a stream published every `every` ticks is due on this tick. Each stream has its own
// phase: publishing all of them on one tick (joint_states, ground truth, wrench, odometry and the
// laser's ray casting every 10th tick) made that tick take up to 2.5 ms of the 1 ms period and the
// loop overran 45 times a second. joint_states and the ground truth keep phase 0 (the recorder
// pairs them by time).
inline bool due(long tick, long every, long phase) { return tick % every == phase % every; }
enum StreamPhase : long { kPhaseTruth = 0, kPhaseWrench = 1, kPhaseTask = 2, kPhaseScan = 3, kPhaseObstacles = 7,
                          kPhaseObject = 8 };

// What a scenario adds to the arm: its task source, its obstacles, its other models and their
// topics. Stepped once per loop tick after the arm moved.
class Stage {
 public:
  virtual ~Stage() = default;
  virtual arm::Mode requestedMode() const = 0;
  virtual phri::msg::ArmModeRequest modeRequest() const = 0;
  // tick counts loop ticks (publication dividers); dt is 0 until the scenario clock starts.
  virtual void step(const ArmPlayer& arm, double dt, long tick) = 0;
  virtual std::vector<sim::Fault> takeFaults() { return {}; }
  virtual std::string summary() const { return ""; }  // for the closing log line
};

// An arm scenario: the scenario's task (mode and hand twist), its obstacles as perception would see
// them (noise, dropouts), the ground truth, and the wrist sensor when `sim.ft_sensor` is given.
std::unique_ptr<Stage> makeArmStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model);
// A mobile scenario (`platform:`): the platform in its world, the laser, the person holding the hand,
// the wrist sensor, the arm obstacles and objects in the world frame, odometry and cmd_vel.
std::unique_ptr<Stage> makePlatformStage(ProcessContext& ctx, const scenario::Scenario& sc, const kin::ChainModel& model);

}  // namespace phri::sim_process
