// The simulator's faults as SimFault messages (both players of phri-sim publish them).
#pragma once

#include "phri/core/host_stall.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/sim/arm_sim.hpp"

#include <phri_msgs/simPubSubTypes.h>

#include <cstdio>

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

// A command-deadline fault whose silence the host explains: the simulator's own stall watch (a
// thread apart from its loop, so the loop's own slowness never counts) saw it frozen through most of
// the silence (StallLog::explainsSilence), so every process was. It still brakes and is still
// reported; the flag says whose the miss was. now_t_s: scenario time; now_watch_s: the watch's clock.
inline void markHostStall(sim::Fault& f, const StallWatch* watch, double now_t_s, double now_watch_s) {
  if (f.kind != sim::FaultKind::CommandDeadline || !watch) return;
  const double silence = now_t_s - (f.t_s - f.value);  // since the last command
  const StallLog stalls = watch->snapshot();
  if (!stalls.explainsSilence(now_watch_s, silence, f.limit)) return;
  f.during_host_stall = true;
  char buf[96];
  std::snprintf(buf, sizeof buf, " (host stall: the simulator was frozen %.0f ms of the %.0f ms silence)",
                1000 * stalls.stalledWithin(now_watch_s - silence, now_watch_s), 1000 * silence);
  f.detail += buf;
}

inline phri::msg::SimFault toMsg(const sim::Fault& f) {
  phri::msg::SimFault m;
  setTime(m.header().stamp(), f.t_s);
  m.kind(toMsg(f.kind));
  m.joint(f.joint);
  m.value(f.value);
  m.limit(f.limit);
  m.detail(std::string(sim::toString(f.kind)) + (f.detail.empty() ? "" : ": " + f.detail));
  m.during_host_stall(f.during_host_stall);
  return m;
}

}  // namespace phri::sim_process
