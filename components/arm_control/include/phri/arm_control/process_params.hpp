// phri-arm-control's config file (one field list: the process reads it, `phri run` writes it).
#pragma once

#include "phri/arm_control/params.hpp"
#include "phri/arm_control/producer_watch.hpp"

#include <array>
#include <string>

namespace phri::arm {

// What starts a control step: the loop's own timer at rate_hz, or each joint_states sample as it
// arrives (at most rate_hz; 1.5 periods without one and the step runs anyway, to notice a stale
// stream). The timer adds up to a period of latency and beats against the sensor's clock.
enum class StepTrigger { Timer, JointState };
constexpr auto enumNames(StepTrigger) {
  return std::array{config::EnumName<StepTrigger>{"timer", StepTrigger::Timer},
                    config::EnumName<StepTrigger>{"joint_state", StepTrigger::JointState}};
}

struct ArmProcessParams {
  std::string robot;  // relative to the config file
  double rate_hz = 100;
  StepTrigger trigger = StepTrigger::Timer;
  double default_task_timeout_s = 0.5;  // when a HandTwistCommand says 0
  int max_obstacles = 64;
  arm::ControllerParams controller;
  SupervisionParams supervision;  // the producers whose silence holds the hand
  template <class A>
  void fields(A& r) {
    r.required("robot", robot);
    r.optional("rate_hz", rate_hz);
    r.optional("trigger", trigger);
    r.optional("default_task_timeout_s", default_task_timeout_s);
    r.optional("max_obstacles", max_obstacles);
    r.optional("controller", controller);
    r.optional("supervision", supervision);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, rate_hz > 0 && rate_hz <= 2000, "rate_hz",
                        "expected a value in (0, 2000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, default_task_timeout_s > 0, "default_task_timeout_s", "expected > 0");
    config::requireThat(is, max_obstacles >= 0 && max_obstacles <= arm::kMaxObstacles, "max_obstacles",
                        "expected 0 to " + std::to_string(arm::kMaxObstacles) + ", got " + std::to_string(max_obstacles));
    config::requireThat(is, controller.hard_limits.enabled, "controller.hard_limits.enabled",
                        "the hard limit stage cannot be disabled on a live arm (only in offline baselines)");
    return is;
  }
};

}  // namespace phri::arm
