// phri-sim's one scenario player: the arm (ArmPlayer) and a stage with the rest of the scenario.
#pragma once

#include "arm_player.hpp"

#include <memory>
#include <string>
#include <vector>

namespace phri::sim_process {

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
