// The scenario clock of a live run, shared by both simulator players. t = 0 is the first tick at
// which the arm controller both commands and reports the mode the scenario requested. Starting on
// the first command alone let a controller whose (transient-local) mode request had not yet been
// delivered hold the arm for up to ~80 ms of scenario time: the whole live path then lagged the
// offline run by 3-4 mm (measured: 4.11 mm with the mode 80 ms after the first command, 0.15 mm
// with it 10 ms after).
// The controller must also report every input fresh (ArmStatus::inputs_ready), and the stage may
// wait for more (a mobile one for base control's inputs): with DDS Security the last endpoints of
// the chain matched up to 0.9 s after the controller's first command, and that matching, at the
// middleware's priority, delayed every loop by 20-60 ms inside the scenario (a command deadline
// fault in each of 3 secured runs; with the chain complete first, none).
#pragma once

#include <atomic>
#include <chrono>

namespace phri::sim_process {

class ScenarioClock {
 public:
  using Clock = std::chrono::steady_clock;

  // waits_for_inputs false: the controller's mode alone (scenario sim.start_waits_for_inputs).
  ScenarioClock(int requested_mode, bool waits_for_inputs)
      : requested_mode_(requested_mode), waits_for_inputs_(waits_for_inputs) {}

  // Listener thread: the controller's reported mode and inputs (phri/arm/status).
  void onControllerStatus(int mode, bool inputs_ready) {
    in_mode_.store(mode == requested_mode_);
    inputs_ready_.store(inputs_ready);
  }

  // Loop thread: starts the clock when a command is pending and the controller is in the requested
  // mode; true at the tick it starts.
  bool tryStart(bool command_pending, Clock::time_point now) {
    if (started_ || !command_pending || !in_mode_.load() || (waits_for_inputs_ && !inputs_ready_.load())) return false;
    started_ = true;
    start_ = now;
    return true;
  }

  bool started() const { return started_; }
  // What the start waits for, said when it waits long.
  bool controllerInMode() const { return in_mode_.load(); }
  bool controllerInputsReady() const { return !waits_for_inputs_ || inputs_ready_.load(); }
  // Seconds since t = 0 (0 before the start).
  double since(Clock::time_point now) const {
    return started_ ? std::chrono::duration<double>(now - start_).count() : 0.0;
  }

 private:
  const int requested_mode_;
  const bool waits_for_inputs_;
  std::atomic<bool> in_mode_{false};
  std::atomic<bool> inputs_ready_{false};
  bool started_ = false;
  Clock::time_point start_{};
};

}  // namespace phri::sim_process
