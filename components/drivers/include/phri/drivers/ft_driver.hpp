// The wrist F/T sensor's driver logic over a CAN port (ATI Net CAN OEM, ati_can.hpp): set-up (the
// serial number, the active calibration, its matrix and counts per unit from the sensor or from a
// calibration file, the units checked), then a gauge read per cycle turned into N and N m:
// wrench = C (g - bias) / counts. Tare sets the bias from the mean of readings. The sensor's error
// status, saturated gauges and a silent sensor are reported, never passed on as a wrench.
#pragma once

#include "phri/drivers/ati_can.hpp"
#include "phri/drivers/can_port.hpp"

#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace phri::drivers {

struct FtDriverConfig {
  int base = 0x20;                // the sensor's base identifier (7 bits): frames 0x200..0x20F
  int calibration_index = 0;
  double reply_timeout_s = 0.004;  // in the loop (a gauge read)
  double setup_timeout_s = 0.2;    // in start(): not the loop, a busy host may take longer
  double stale_s = 0.03;          // no good reading for this long: stale
  int saturation_counts = 32000;  // a gauge at or beyond this magnitude: saturated (int16 ADC)
};

enum class FtResult { Ok, NoAnswer, SensorError, Saturated, Stale, BusOff };
const char* toString(FtResult r);

struct WrenchOut {
  std::array<double, 6> wrench{};       // Fx Fy Fz (N), Tx Ty Tz (N m), sensor frame
  std::array<std::int16_t, 6> gauges{};
  std::uint16_t status = 0;
  std::int64_t stamp_ns = 0;
};

class FtDriver {
 public:
  FtDriver(CanPort& port, FtDriverConfig cfg, std::function<double()> clock);
  // from_file: the calibration to use instead of the sensor's (a matrix file); null: the sensor's.
  void start(const ati::Calibration* from_file = nullptr);  // throws std::runtime_error saying what failed
  FtResult read(WrenchOut& out, double now_s);
  bool tare(int samples, std::string& why);
  const ati::Calibration& calibration() const { return cal_; }
  const std::string& serial() const { return serial_; }
  const std::string& message() const { return message_; }

 private:
  bool ask(const CanFrame& req, ati::Opcode first, int frames, ati::Reply* replies, std::string& why, double timeout_s);
  CanPort& port_;
  FtDriverConfig cfg_;
  std::function<double()> clock_;
  ati::Calibration cal_;
  std::array<double, 6> bias_{};
  std::string serial_, message_;
  double last_good_s_ = -1;
};

}  // namespace phri::drivers
