// More than one writer on a command topic: two controllers' commands interleave, and a keep-last-1
// reader takes whichever came last (a second, rogue writer displaced the controller's commands
// unnoticed). The drives cannot tell which to obey; the simulator reports it as a bad_command fault,
// once each time the count of writers rises above one.
#pragma once

#include "phri/sim/arm_sim.hpp"

#include <optional>
#include <string>

namespace phri::sim {

class WriterWatch {
 public:
  explicit WriterWatch(std::string topic) : topic_(std::move(topic)) {}
  std::optional<Fault> check(int writers, double t) {
    if (writers <= 1) {
      reported_ = 1;
      return std::nullopt;
    }
    if (writers <= reported_) return std::nullopt;
    reported_ = writers;
    Fault f;
    f.kind = FaultKind::BadCommand;
    f.value = writers;
    f.limit = 1;
    f.t_s = t;
    f.detail = std::to_string(writers) + " writers on " + topic_ + ": commands from more than one controller";
    return f;
  }

 private:
  std::string topic_;
  int reported_ = 1;
};

}  // namespace phri::sim
