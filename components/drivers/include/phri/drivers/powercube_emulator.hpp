// An emulated chain of PowerCube modules on a CAN port: what phri's LWA driver talks to when no
// arm is connected. Each module answers the commands of powercube_protocol.hpp as docs/drivers.md
// describes them: velocity mode with its acceleration limit, soft position limits (beyond one the
// module stops with an error), homing, halt and reset, its watchdog (a silent bus halts it), and
// injected faults (an error state word, a module that stops answering). Time is the caller's.
#pragma once

#include "phri/drivers/can_port.hpp"
#include "phri/drivers/powercube_protocol.hpp"

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

namespace phri::drivers::powercube {

struct EmulatedModule {
  int address = 1;
  std::uint32_t serial = 0;
  double position_rad = 0;
  double min_pos_rad = -3.0, max_pos_rad = 3.0;
  double max_vel_rad_s = 1.0, max_acc_rad_s2 = 4.0;
  double homing_time_s = 0.2;  // homing references the encoder where the module stands (no motion)
  std::uint32_t config = 0;    // kConfigWatchdogEnable: 50 ms of bus silence halts the module
};

struct EmulatorStats {
  std::uint64_t frames_in = 0, frames_out = 0, refused = 0, motion_refused = 0;
};

class PowerCubeEmulator {
 public:
  static constexpr double kWatchdogS = 0.05;
  static constexpr double kWatchedGapS = 0.01;  // advance() calls further apart: the emulator was held up

  explicit PowerCubeEmulator(std::vector<EmulatedModule> modules);

  // One frame from the host at time now_s: the replies go to `out` (none for a module told to be silent).
  void handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out);
  // Advances every module to now_s (velocity ramps, limits, homing, the watchdog).
  void advance(double now_s);

  // Fault injection.
  void injectState(int address, std::uint32_t bits);  // e.g. state::kError | state::kTowError: halts it
  void setSilent(int address, bool silent);            // stops answering (a module off the bus)

  struct ModuleState {
    double position_rad = 0, velocity_rad_s = 0, target_rad_s = 0;
    std::uint32_t state = 0;
    double homing_until_s = -1;
    double last_rx_s = -1;  // -1: the watchdog is not armed until the first frame after enabling
    bool silent = false;
  };
  const ModuleState& state(int address) const;
  const EmulatorStats& stats() const { return stats_; }
  int moduleCount() const { return static_cast<int>(modules_.size()); }

 private:
  int indexOf(int address) const;
  void halt(int i, std::uint32_t why);
  std::vector<EmulatedModule> modules_;
  std::vector<ModuleState> st_;
  double now_s_ = 0;
  EmulatorStats stats_;
};

// Serves the emulator on a port until stop is set: answers each frame at once, advances the
// modules every poll_us at least. clock() gives the time in s (steady).
void serve(PowerCubeEmulator& emu, CanPort& port, const std::function<double()>& clock,
           const std::atomic<bool>& stop, int poll_us = 1000);

}  // namespace phri::drivers::powercube
