#include "phri/sim/arm_sim.hpp"

#include <algorithm>

#include <cmath>

namespace phri::sim {

const char* toString(FaultKind k) {
  switch (k) {
    case FaultKind::JointPosition: return "joint_position";
    case FaultKind::JointVelocity: return "joint_velocity";
    case FaultKind::JointAcceleration: return "joint_acceleration";
    case FaultKind::CommandDeadline: return "command_deadline";
    case FaultKind::BadCommand: return "bad_command";
    case FaultKind::PlatformCollision: return "platform_collision";
    case FaultKind::WheelVelocity: return "wheel_velocity";
    case FaultKind::WheelAcceleration: return "wheel_acceleration";
  }
  return "unknown";
}

ArmSim::ArmSim(const kin::ChainModel& model, const JointVector& q0, const ArmSimParams& params)
    : model_(model), params_(params), q_(q0), v_(JointVector::Zero(model.nq())),
      last_cmd_(JointVector::Zero(model.nq())), position_fault_active_(static_cast<std::size_t>(model.nq()), false) {}

void ArmSim::fault(FaultKind kind, int joint, double value, double limit, double t, std::string detail) {
  faults_.push_back({kind, joint, value, limit, t, std::move(detail)});
  ++fault_count_;
}

bool ArmSim::command(const JointVector& qdot, double t) {
  const int n = model_.nq();
  if (qdot.size() != n || !qdot.allFinite()) {
    fault(FaultKind::BadCommand, -1, 0, 0, t,
          qdot.size() != n ? "expected " + std::to_string(n) + " velocities, got " + std::to_string(qdot.size())
                           : "non-finite velocity");
    return false;
  }
  const double slack = 1.0 + params_.tolerance;
  // A drive that braked on a deadline ramps back to the command stream at its acceleration limits
  // (what it does, not what it is asked: nothing to judge until it has caught up).
  ramping_ = ramping_ || braking_;
  // The drive gets a new setpoint each controller period: the step it asks for, over the time since
  // the last one (two commands that the network delivers together are two periods' steps).
  const double period = commanded_ ? std::max(params_.command_period_s, t - last_cmd_t_) : params_.command_period_s;
  // What real drives do with an impossible command: the fault is recorded, and the drive moves
  // within its limits anyway: a velocity beyond its maximum is clamped to it, a step beyond its
  // acceleration is ramped at the limit (a 5 rad/s command no longer turned joint 1 by 940 deg).
  JointVector applied = qdot;
  bool over_acceleration = false;
  for (int i = 0; i < n; ++i) {
    const auto& l = model_.limits()[static_cast<std::size_t>(i)];
    if (std::abs(qdot[i]) > l.max_velocity_rad_s * slack) {
      fault(FaultKind::JointVelocity, i, qdot[i], l.max_velocity_rad_s, t);
      applied[i] = std::copysign(l.max_velocity_rad_s, qdot[i]);
    }
    // Tracking a driver, the step counts from the last setpoint or from the measured velocity,
    // the nearer: after the driver braked (on a refusal or a stale stream) the controller
    // continues from the measurement, which the drives then hold.
    const double step = tracking_ ? std::min(std::abs(applied[i] - last_cmd_[i]), std::abs(applied[i] - v_[i]))
                                  : std::abs(applied[i] - v_[i]);
    const double accel = step / period;  // the step the drive can be asked for
    if (!ramping_ && accel > l.max_acceleration_rad_s2 * slack) {
      fault(FaultKind::JointAcceleration, i, accel, l.max_acceleration_rad_s2, t);
      over_acceleration = true;
    }
  }
  ramping_ = ramping_ || over_acceleration;
  if (!ramping_) v_ = applied;
  last_cmd_ = applied;
  last_cmd_t_ = t;
  commanded_ = true;
  braking_ = false;
  return true;
}

void ArmSim::commandDeadlineMissed(double t, double deadline_s) {
  // An event that a command has overtaken (it fired as a new writer's first sample arrived) is
  // stale: braking then would fight the command just applied.
  if (!commanded_ || braking_ || t - last_cmd_t_ <= 1.5 * params_.command_period_s) return;
  braking_ = true;
  brake_at_ = last_cmd_t_ + deadline_s;  // may lie inside the next (late) step: see step()
  fault(FaultKind::CommandDeadline, -1, t - last_cmd_t_, deadline_s, t, "braking at the acceleration limits (DDS deadline)");
}

void ArmSim::step(double dt, double t) {
  const int n = model_.nq();
  if (commanded_ && !braking_ && t - last_cmd_t_ > params_.command_deadline_s) {
    braking_ = true;
    brake_at_ = last_cmd_t_ + params_.command_deadline_s;
    fault(FaultKind::CommandDeadline, -1, t - last_cmd_t_, params_.command_deadline_s, t, "braking at the acceleration limits");
  }
  // The part of this step before the watchdog fired (only a late step has one: the host held this
  // simulator up) still at the commanded speeds, as the drives were then; braking after it.
  const double before = braking_ ? beforeWatchdog(brake_at_, t, dt) : 0.0;
  if (before > 0)
    for (int i = 0; i < n; ++i) q_[i] += v_[i] * before;
  const double h = dt - before;
  if (braking_ || ramping_) {
    // Toward rest, or back to the last command, at the acceleration limits.
    bool caught_up = true;
    for (int i = 0; i < n; ++i) {
      const double dv = model_.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * h;
      const double target = braking_ ? 0.0 : last_cmd_[i];
      v_[i] = std::abs(target - v_[i]) <= dv ? target : v_[i] + std::copysign(dv, target - v_[i]);
      caught_up = caught_up && v_[i] == target;
    }
    if (ramping_ && caught_up) ramping_ = false;
  }
  for (int i = 0; i < n; ++i) {
    const auto& l = model_.limits()[static_cast<std::size_t>(i)];
    double next = q_[i] + v_[i] * h;
    const double hi = l.max_rad + params_.tolerance, lo = l.min_rad - params_.tolerance;
    // Out while it would pass a limit, or sits at one still commanded outward (one excursion).
    const bool out = next > hi || next < lo || (q_[i] >= hi && last_cmd_[i] > 0) || (q_[i] <= lo && last_cmd_[i] < 0);
    if (out && !position_fault_active_[static_cast<std::size_t>(i)])  // once per excursion
      fault(FaultKind::JointPosition, i, next, next > l.max_rad ? l.max_rad : l.min_rad, t);
    position_fault_active_[static_cast<std::size_t>(i)] = out;
    // The module stops at its limit: no motion past it, whatever it is commanded.
    if (out) {
      next = std::clamp(next, lo, hi);
      v_[i] = 0;
    }
    q_[i] = next;
  }
}

std::vector<Fault> ArmSim::takeFaults() {
  std::vector<Fault> out;
  out.swap(faults_);
  return out;
}

}  // namespace phri::sim
