// The DDS side of the latched emergency stop: reads phri/safety/estop (every sample, from any
// writer) into an EstopLatch and relays the first event it hears. A control loop asks latched()
// each step; raising and resetting is phri estop's (or any writer's) on the same topic.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/estop.hpp"
#include "phri/core/log.hpp"

#include <phri_msgs/supervisorPubSubTypes.h>

#include <atomic>
#include <mutex>

namespace phri {

class EstopWatch {
 public:
  EstopWatch(dds::Participant& participant, std::string component, Logger logger = nullptr)
      : component_(std::move(component)),
        logger_(std::move(logger)),
        writer_(participant, "phri/safety/estop"),
        reader_(participant, "phri/safety/estop", 0, [this](const phri::msg::EmergencyStop& m) { onEvent(m); }) {}

  bool latched() const { return latched_.load(std::memory_order_acquire); }
  std::string describe() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return latch_.describe();
  }

 private:
  void onEvent(const phri::msg::EmergencyStop& m) {
    const double stamp = m.header().stamp().sec() + 1e-9 * m.header().stamp().nanosec();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!latch_.apply({m.raise(), std::string(m.source().c_str()), std::string(m.reason().c_str()), stamp})) return;
      latched_.store(latch_.latched(), std::memory_order_release);
      if (logger_) {
        if (latch_.latched()) logger_->warn("emergency stop {}: bringing the actuators to rest", latch_.describe());
        else logger_->warn("emergency stop reset by {} ({})", m.source().c_str(), m.reason().c_str());
      }
    }
    // Every component that hears an event first passes it on, stamp unchanged (the verdict is the
    // same everywhere): its writer is long matched to the others' readers, so one that has not yet
    // matched a short-lived sender (phri estop) hears it within milliseconds. A relayed event
    // changes no latch that already holds it, so it is relayed once per component.
    phri::msg::EmergencyStop r = m;
    r.source((std::string(m.source().c_str()) + " via " + component_).substr(0, 64));
    writer_.write(r);
  }

  std::string component_;
  Logger logger_;
  mutable std::mutex mutex_;
  EstopLatch latch_;
  std::atomic<bool> latched_{false};
  // The writer first: the reader's callback (a transient-local history may arrive while it is
  // being built) relays through it.
  dds::Writer<phri::msg::EmergencyStopPubSubType> writer_;
  dds::Reader<phri::msg::EmergencyStopPubSubType> reader_;
};

}  // namespace phri
