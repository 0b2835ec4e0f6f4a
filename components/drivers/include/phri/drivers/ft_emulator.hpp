// The emulated wrist F/T sensor on a CAN port (ATI Net CAN OEM, ati_can.hpp). It speaks the
// protocol, never the driver's logic.
#pragma once

#include "phri/drivers/ati_can.hpp"
#include "phri/drivers/can_port.hpp"

#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace phri::drivers {

// The emulated sensor: answers the requests above with the gauges of a wrench (the inverse of its
// calibration), a gauge offset (what tare removes), an injectable status, and silence.
class FtEmulator {
 public:
  FtEmulator(int base, ati::Calibration cal, std::function<std::array<double, 6>(double t)> wrench);
  void handle(const CanFrame& f, double now_s, std::vector<CanFrame>& out);
  void setStatus(std::uint16_t s) { status_ = s; }
  void setSilent(bool s) { silent_ = s; }
  // Gauge reads unanswered (the rest answered) while held: a sensor whose load is not known yet
  // reads as silent, never as zero.
  void holdGauges(bool h) { hold_gauges_ = h; }
  // The serial number it reports (8 characters at most, padded with blanks).
  void setSerial(const std::string& s) {
    serial_.fill(' ');
    for (std::size_t i = 0; i < s.size() && i < serial_.size(); ++i) serial_[i] = static_cast<std::uint8_t>(s[i]);
  }
  void setOffset(const std::array<double, 6>& g) { offset_ = g; }

 private:
  int base_;
  ati::Calibration cal_;
  std::array<std::array<double, 6>, 6> inverse_{};
  std::function<std::array<double, 6>(double)> wrench_;
  std::array<double, 6> offset_{};
  std::uint16_t status_ = 0;
  bool silent_ = false, hold_gauges_ = false;
  std::array<std::uint8_t, 8> serial_{'F', 'T', '0', '4', '2', '4', '2', ' '};
  std::uint8_t active_ = 0;
};

void serve(FtEmulator& emu, CanPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop);

}  // namespace phri::drivers
