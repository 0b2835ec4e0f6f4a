// The simulated arm: integrates the commanded joint velocities at the sim rate, brakes at the
// acceleration limits when the command stream misses its deadline (as real drives do), and records
// every excess of a position, velocity or acceleration limit as a fault (it never clips silently).
#pragma once

#include "phri/kinematics/kinematics.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace phri::sim {

using kin::JointVector;

struct ArmSimParams {
  double command_period_s = 0.01;    // the controller's nominal period: accelerations are judged on it
  double command_deadline_s = 0.03;  // silence longer than this: brake (the DDS deadline, 3 periods)
  double tolerance = 1e-6;           // relative slack before a ratio counts as exceeded
};

enum class FaultKind {
  JointPosition,
  JointVelocity,
  JointAcceleration,
  CommandDeadline,
  BadCommand,
  PlatformCollision,
  WheelVelocity,
  WheelAcceleration
};
const char* toString(FaultKind k);

// The part of a step (dt, ending at t) before the drives' watchdog fired at brake_at: non-zero
// only for a late step, one the host held the simulator up for, spanning that instant.
inline double beforeWatchdog(double brake_at, double t, double dt) { return std::clamp(brake_at - (t - dt), 0.0, dt); }

struct Fault {
  FaultKind kind = FaultKind::BadCommand;
  int joint = -1;
  double value = 0;
  double limit = 0;
  double t_s = 0;
  std::string detail;
  bool during_host_stall = false;  // set by the process: see markHostStall
};

class ArmSim {
 public:
  ArmSim(const kin::ChainModel& model, const JointVector& q0, const ArmSimParams& params);

  // A velocity command arriving at sim time t. Non-finite or wrong-size commands are refused
  // (recorded as BadCommand faults) and the drives keep their last setpoint. Its step is judged
  // against the acceleration limits over the time since the last command (at least the controller's
  // period); after braking on a deadline the drives ramp back to the commands at their limits.
  bool command(const JointVector& qdot, double t);
  // The command stream missed its deadline (the DDS event, deadline_s: the limit the fault reports):
  // brake from the watchdog's instant, deadline_s after the last command.
  void commandDeadlineMissed(double t, double deadline_s);
  // Advances the arm by dt ending at sim time t.
  void step(double dt, double t);
  // The arm as a driver measured it (an external arm device): the state the next step starts from.
  // Its commands are then judged against the last setpoint, not against the measured velocity
  // (which lags the setpoint by the driver's cycle: a step judged against it reads up to twice).
  void track(const JointVector& q, const JointVector& qdot) {
    q_ = q;
    v_ = qdot;
    tracking_ = true;
  }

  const JointVector& q() const { return q_; }
  const JointVector& qdot() const { return v_; }
  bool braking() const { return braking_; }
  bool rampingBack() const { return ramping_; }  // after braking, back to the commands at the limits
  bool atRest() const { return v_.cwiseAbs().maxCoeff() == 0.0; }
  double lastCommandTime() const { return last_cmd_t_; }
  bool everCommanded() const { return commanded_; }
  // Faults since the last call (moved out).
  std::vector<Fault> takeFaults();
  std::size_t faultCount() const { return fault_count_; }

 private:
  void fault(FaultKind kind, int joint, double value, double limit, double t, std::string detail = {});

  const kin::ChainModel& model_;
  ArmSimParams params_;
  JointVector q_, v_, last_cmd_;
  double last_cmd_t_ = 0;
  double brake_at_ = 0;  // sim time the watchdog fired (braking)
  bool commanded_ = false, braking_ = false, ramping_ = false, tracking_ = false;
  std::vector<bool> position_fault_active_;
  std::vector<Fault> faults_;
  std::size_t fault_count_ = 0;
};

}  // namespace phri::sim
