// The URG-04LX emulator: what the URG driver talks to over a pseudo-terminal when no sensor is
// connected. It speaks the protocol (scip_protocol.hpp), never the driver's logic.
#pragma once

#include "phri/drivers/scip_protocol.hpp"
#include "phri/drivers/serial_port.hpp"

#include <atomic>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace phri::drivers {

// The URG-04LX emulator on the master of a pty: the commands above (and GD, II, RS), scans at
// 10 Hz from `ranges_mm` (one value per step first..last, values < 20 are error codes), faults
// injected by the tests.
struct UrgEmulatorConfig {
  int amin = 44, amax = 725, afrt = 384, ares = 1024, dmin = 20, dmax = 5600;
  double scan_period_s = 0.1;
};

class UrgEmulator {
 public:
  UrgEmulator(UrgEmulatorConfig cfg, std::function<std::vector<std::uint32_t>(double t)> ranges_mm);
  // Bytes from the host; answers appended to `out`.
  void receive(std::string_view bytes, double now_s, std::string& out);
  // Scans due by now_s appended to `out`.
  void advance(double now_s, std::string& out);
  void garbleNextScans(int n) { garble_ = n; }  // flips one character of a data line: its checksum fails
  bool laserOn() const { return laser_; }
  int scansSent() const { return scans_sent_; }

 private:
  void handle(const std::string& line, double now_s, std::string& out);
  UrgEmulatorConfig cfg_;
  std::function<std::vector<std::uint32_t>(double)> ranges_;
  std::string line_;
  bool scip2_ = false, laser_ = false, streaming_ = false;
  std::string md_echo_;
  int md_start_ = 0, md_end_ = 0, md_cluster_ = 1, md_left_ = 0;
  double next_scan_s_ = 0, t0_ = -1;
  int garble_ = 0, scans_sent_ = 0;
};

// A ray cast (REP 117: angle_min, increment, ranges in m; +inf no return, NaN erroneous) at each
// of the sensor's steps amin..amax, the nearest ray: in mm within [20, dmax]; no return as the
// URG's code 1, an erroneous ray or a step the cast does not cover as code 0. Fills `out`.
void rangesAtSteps(double angle_min_rad, double increment_rad, const float* ranges_m, std::size_t count,
                   const UrgEmulatorConfig& cfg, std::vector<std::uint32_t>& out);

// Serves the emulator on a port (a pty master) until stop: answers commands, streams the scans.
// Returns when stop is set or the line fails for good.
void serve(UrgEmulator& emu, SerialPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop);

}  // namespace phri::drivers
