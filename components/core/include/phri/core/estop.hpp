// The latched emergency stop. Any component or operator raises it on phri/safety/estop; every
// component that commands an actuator brings it to rest at its limits and keeps it there until an
// explicit reset. Events carry their writer's wall-clock stamp, and the latch is a function of the
// newest raise and the newest reset only, whatever order the samples arrive in (a late joiner gets
// each writer's last event from the topic's transient-local history): latched while the newest
// raise is newer than the newest reset. Pure: no DDS here (EstopWatch in estop_watch.hpp is the
// DDS side).
#pragma once

#include <cstdint>
#include <string>

namespace phri {

struct EstopEvent {
  bool raise = true;      // false: a reset
  std::string source;     // who sent it ("phri estop", "phri-supervisor", ...)
  std::string reason;
  double stamp_s = 0;     // the writer's wall clock (s since the epoch)
};

class EstopLatch {
 public:
  // Returns true when the latch changed (latched <-> released).
  bool apply(const EstopEvent& e);
  bool latched() const { return latched_; }
  const EstopEvent& lastRaise() const { return raise_; }  // valid once a raise was seen
  std::uint64_t raises() const { return raises_; }
  std::uint64_t resets() const { return resets_; }
  // "latched by phri estop (operator) at 12.345" / "released" / "clear".
  std::string describe() const;

 private:
  EstopEvent raise_;
  double raise_stamp_ = -1, reset_stamp_ = -1;
  bool latched_ = false;
  std::uint64_t raises_ = 0, resets_ = 0;
};

}  // namespace phri
