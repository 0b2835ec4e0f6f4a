// A supervised scenario (task.supervisor, platform.supervisor_task): phri-sim asks phri-supervisor
// for the task, once, when the supervisor's reader is there (the topic is volatile: a request
// before it would be lost), standing in for the operator's `phri task start`.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/scenario/scenario.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

namespace phri::sim_process {

class TaskAsker {
 public:
  TaskAsker(dds::Participant& participant, const scenario::SupervisorTaskSpec& task, Logger logger)
      : task_(task), logger_(std::move(logger)), request_(participant, "phri/supervisor/task_request") {}

  void step() {
    if (asked_ || request_.counters().matched.load() == 0) return;
    asked_ = true;
    phri::msg::TaskRequest r;
    setTimeNow(r.header().stamp());
    r.request_id(1);
    r.task(task_.task);
    for (const auto& [name, value] : task_.parameters) {
      phri::msg::TaskParameter p;
      p.name(name), p.value(value);
      r.parameters().push_back(p);
    }
    request_.write(r);
    logger_->info("asked phri-supervisor for {}", task_.task);
  }

 private:
  const scenario::SupervisorTaskSpec& task_;
  Logger logger_;
  dds::Writer<phri::msg::TaskRequestPubSubType> request_;
  bool asked_ = false;
};

}  // namespace phri::sim_process
