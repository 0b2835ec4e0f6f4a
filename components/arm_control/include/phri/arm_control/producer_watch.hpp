// The producers phri-arm-control depends on, watched by their streams (no DDS here: ages in
// seconds, +inf for a stream never received). A required producer that falls silent holds the hand:
// the task is treated as stale, so the arm decelerates to rest within its limits and reports that it
// does not follow its task (phri-base-control then holds the platform). Without this the arm
// follows the person's pull into a joint limit when the platform stops under it (base control
// dead), or moves on among obstacles it no longer sees (perception dead).
#pragma once

#include "phri/core/config.hpp"

#include <array>
#include <cstdint>

namespace phri::arm {

struct SupervisionParams {
  bool base_control = false;   // phri/base/decoupling_twist: the arm is on a platform that moves
  bool force_sensing = false;  // phri/force/twist: the person leads through the wrist sensor
  bool perception = false;     // phri/perception/arm_obstacles: the obstacles the arm avoids
  double twist_timeout_s = 0.1;      // base control's and force sensing's streams (50-100 Hz)
  double obstacles_timeout_s = 0.5;  // perception's (30 Hz)
  template <class A>
  void fields(A& r) {
    r.optional("base_control", base_control);
    r.optional("force_sensing", force_sensing);
    r.optional("perception", perception);
    r.optional("twist_timeout_s", twist_timeout_s);
    r.optional("obstacles_timeout_s", obstacles_timeout_s);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, twist_timeout_s > 0 && twist_timeout_s <= 1, "twist_timeout_s",
                        "expected a value in (0, 1], got " + config::formatNumber(twist_timeout_s));
    config::requireThat(is, obstacles_timeout_s > 0 && obstacles_timeout_s <= 2, "obstacles_timeout_s",
                        "expected a value in (0, 2], got " + config::formatNumber(obstacles_timeout_s));
    return is;
  }
};

enum class Producer : std::uint8_t { BaseControl, ForceSensing, Perception };
constexpr int kProducers = 3;
const char* toString(Producer p);  // the process name: "phri-base-control", ...

struct ProducerAges {  // the age of each producer's newest sample, s; +inf: none yet
  std::array<double, kProducers> age_s{};
};

struct ProducerVerdict {
  bool hold = false;              // a required producer is silent
  Producer silent = Producer::BaseControl;  // the first silent one (when hold)
  double silent_for_s = 0;        // its age
  bool changed = false;           // hold differs from the last tick (log it)
};

class ProducerWatch {
 public:
  explicit ProducerWatch(const SupervisionParams& params) : params_(params) {}
  const ProducerVerdict& tick(const ProducerAges& ages);
  bool required(Producer p) const;
  double timeout(Producer p) const;

 private:
  SupervisionParams params_;
  ProducerVerdict verdict_;
};

}  // namespace phri::arm
