// A recorded SimFault's kind by name (as in faults.csv and faults_by_kind), from its typed field.
#pragma once

#include "phri/sim/arm_sim.hpp"

#include <phri_msgs/simPubSubTypes.h>

namespace phri::run_cli {

inline const char* faultKindName(phri::msg::FaultKind k) {
  switch (k) {
    case phri::msg::FAULT_JOINT_POSITION: return sim::toString(sim::FaultKind::JointPosition);
    case phri::msg::FAULT_JOINT_VELOCITY: return sim::toString(sim::FaultKind::JointVelocity);
    case phri::msg::FAULT_JOINT_ACCELERATION: return sim::toString(sim::FaultKind::JointAcceleration);
    case phri::msg::FAULT_PLATFORM_COLLISION: return sim::toString(sim::FaultKind::PlatformCollision);
    case phri::msg::FAULT_COMMAND_DEADLINE: return sim::toString(sim::FaultKind::CommandDeadline);
    case phri::msg::FAULT_BAD_COMMAND: return sim::toString(sim::FaultKind::BadCommand);
    case phri::msg::FAULT_WHEEL_VELOCITY: return sim::toString(sim::FaultKind::WheelVelocity);
    case phri::msg::FAULT_WHEEL_ACCELERATION: return sim::toString(sim::FaultKind::WheelAcceleration);
  }
  return "unknown";
}

}  // namespace phri::run_cli
