// The process frame every phri component binary uses:
//   phri-<name> --config FILE [--domain N] [--log-level L] [--profiles XML] [--profile NAME]
// Lifecycle configured -> active -> stopped. SIGINT/SIGTERM stop the loop cleanly; a component
// that commands actuators sends its final stop in safeStop(), which also runs when step() throws.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/log.hpp"

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace phri {

struct ProcessOptions {
  std::string config_file;
  int domain_id = 0;
  std::string profiles_file;
  std::string profile;  // empty: PHRI_PROFILE, else phri
  std::string log_level = "info";
};

// What one tick of a component says: go on, or its job is done (the loop then stops it as on
// SIGTERM: safeStop, then exit 0).
enum class Step : std::uint8_t { Continue, Finished };

class Component {
 public:
  virtual ~Component() = default;
  virtual double rateHz() const = 0;
  virtual void activate() {}
  virtual Step step() = 0;           // one tick of the fixed-rate loop
  // An event-driven component's loop does not sleep to its next period: it waits here for its input
  // and steps when it arrives. Returns the input's arrival, or nothing at `until` (1.5 periods
  // after the last step): the loop then steps anyway, so a silent input is noticed as stale.
  virtual bool eventDriven() const { return false; }
  virtual std::optional<std::chrono::steady_clock::time_point> waitForInput(std::chrono::steady_clock::time_point until) {
    std::this_thread::sleep_until(until);
    return std::nullopt;
  }
  virtual void safeStop() noexcept {}  // send the final stop; must not throw
  virtual std::uint32_t rejectedInputs() const { return 0; }
  virtual std::uint32_t deadlineMisses() const { return 0; }
  // Health beside the counters: whether the emergency stop holds it, and a short state line.
  virtual bool estopLatched() const { return false; }
  virtual bool commandsActuators() const { return false; }
  virtual std::string healthMessage() const { return {}; }
};

struct ProcessContext {
  const ProcessOptions& options;
  Logger logger;
  dds::Participant& participant;
};

using ComponentFactory = std::function<std::unique_ptr<Component>(ProcessContext&)>;

// Parses the common flags, builds the participant and the component (configure), activates it,
// runs it at its rate until a stop signal (or `max_ticks` > 0 ticks), then stops it.
// Returns the process exit code: 0 clean, 2 bad arguments or config, 1 runtime failure.
int runComponent(int argc, char** argv, const std::string& name, const ComponentFactory& factory);

// True once SIGINT or SIGTERM arrived (installed by runComponent or installStopHandlers).
bool stopRequested();
void installStopHandlers();

}  // namespace phri
