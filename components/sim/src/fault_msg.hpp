// The simulator's faults as SimFault messages (both players of phri-sim publish them).
#pragma once

#include "phri/core/msg_time.hpp"
#include "phri/sim/arm_sim.hpp"

#include <phri_msgs/simPubSubTypes.h>

namespace phri::sim_process {

inline phri::msg::FaultKind toMsg(sim::FaultKind k) {
  switch (k) {
    case sim::FaultKind::JointPosition: return phri::msg::FAULT_JOINT_POSITION;
    case sim::FaultKind::JointVelocity: return phri::msg::FAULT_JOINT_VELOCITY;
    case sim::FaultKind::JointAcceleration: return phri::msg::FAULT_JOINT_ACCELERATION;
    case sim::FaultKind::CommandDeadline: return phri::msg::FAULT_COMMAND_DEADLINE;
    case sim::FaultKind::PlatformCollision: return phri::msg::FAULT_PLATFORM_COLLISION;
    case sim::FaultKind::WheelVelocity: return phri::msg::FAULT_WHEEL_VELOCITY;
    case sim::FaultKind::WheelAcceleration: return phri::msg::FAULT_WHEEL_ACCELERATION;
    case sim::FaultKind::BadCommand: return phri::msg::FAULT_BAD_COMMAND;
  }
  return phri::msg::FAULT_BAD_COMMAND;
}

inline phri::msg::SimFault toMsg(const sim::Fault& f) {
  phri::msg::SimFault m;
  setTime(m.header().stamp(), f.t_s);
  m.kind(toMsg(f.kind));
  m.joint(f.joint);
  m.value(f.value);
  m.limit(f.limit);
  m.detail(std::string(sim::toString(f.kind)) + (f.detail.empty() ? "" : ": " + f.detail));
  return m;
}

}  // namespace phri::sim_process
