// phri-sim's pan-tilt neck (scenario sim.neck), for the arm and the platform stages: it follows
// phri-perception's newest command on phri/perception/neck_command within its limits and reports
// the angles it reached on phri/perception/neck_state at the obstacle rate; before the first
// command nobody looks, and it starts where it is first pointed.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/sim/neck_sim.hpp"

#include <phri_msgs/perceptionPubSubTypes.h>

namespace phri::sim_process {

class NeckStage {
 public:
  NeckStage(phri::dds::Participant& participant, const sim::NeckSimParams& params, double rate_hz, Logger logger)
      : cmd_(participant, "phri/perception/neck_command"),
        state_(participant, "phri/perception/neck_state", rate_hz),
        sim_(params),
        logger_(std::move(logger)) {}

  // One loop tick of dt; `due`: the obstacle rate's tick (commands read, state published).
  void step(bool due, double dt) {
    if (due && cmd_.latest(msg_)) {
      if (!started_) sim_.reset(msg_.pan_rad(), msg_.tilt_rad()), started_ = true;
      const auto before = sim_.state();
      sim_.command(msg_.pan_rad(), msg_.tilt_rad());
      const auto& s = sim_.state();
      if (s.ignored_commands != before.ignored_commands && s.ignored_commands <= 10)
        logger_->warn("phri/perception/neck_command: non-finite pan_rad or tilt_rad ignored, the neck brakes ({} so far)", s.ignored_commands);
      if (s.clamped_commands != before.clamped_commands && s.clamped_commands <= 10)
        logger_->warn("phri/perception/neck_command: pan {:.3f} tilt {:.3f} rad outside the neck's range, clamped ({} so far)",
                      msg_.pan_rad(), msg_.tilt_rad(), s.clamped_commands);
    }
    if (!started_) return;
    sim_.step(dt);
    if (!due) return;
    msg_.pan_rad(sim_.state().pan.angle_rad), msg_.tilt_rad(sim_.state().tilt.angle_rad);
    setTimeNow(msg_.header().stamp());
    state_.write(msg_);
  }

 private:
  phri::dds::Reader<phri::msg::NeckJointsPubSubType> cmd_;
  phri::dds::Writer<phri::msg::NeckJointsPubSubType> state_;
  phri::msg::NeckJoints msg_;
  sim::NeckSim sim_;
  bool started_ = false;
  Logger logger_;
};

}  // namespace phri::sim_process
