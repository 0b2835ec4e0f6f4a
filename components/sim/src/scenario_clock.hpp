// The scenario clock of a live run, shared by both simulator players. t = 0 is the first tick at
// which the arm controller both commands and reports the mode the scenario requested. Starting on
// the first command alone let a controller whose (transient-local) mode request had not yet been
// delivered hold the arm for up to ~80 ms of scenario time: the whole live path then lagged the
// offline run by 3-4 mm (measured: 4.11 mm with the mode 80 ms after the first command, 0.15 mm
// with it 10 ms after).
#pragma once

#include <atomic>
#include <chrono>

namespace phri::sim_process {

class ScenarioClock {
 public:
  using Clock = std::chrono::steady_clock;

  explicit ScenarioClock(int requested_mode) : requested_mode_(requested_mode) {}

  // Listener thread: the controller's reported mode (phri/arm/status).
  void onControllerMode(int mode) { in_mode_.store(mode == requested_mode_); }

  // Loop thread: starts the clock when a command is pending and the controller is in the requested
  // mode; true at the tick it starts.
  bool tryStart(bool command_pending, Clock::time_point now) {
    if (started_ || !command_pending || !in_mode_.load()) return false;
    started_ = true;
    start_ = now;
    return true;
  }

  bool started() const { return started_; }
  // Seconds since t = 0 (0 before the start).
  double since(Clock::time_point now) const {
    return started_ ? std::chrono::duration<double>(now - start_).count() : 0.0;
  }

 private:
  const int requested_mode_;
  std::atomic<bool> in_mode_{false};
  bool started_ = false;
  Clock::time_point start_{};
};

}  // namespace phri::sim_process
