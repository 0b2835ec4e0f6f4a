// The BarrettHand emulator on the master of a pty: the supervisory commands of bh8_protocol.hpp,
// the fingers closing at their speed until they reach an object (they stall there, the strain
// gauge reads the squeeze) or their end, the answer and the prompt when the motion is done.
#pragma once

#include "phri/drivers/bh8_protocol.hpp"
#include "phri/drivers/serial_port.hpp"

#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <string_view>

namespace phri::drivers {

struct Bh8EmulatorConfig {
  double finger_counts_s = 17800;  // end to end in 1 s
  double spread_counts_s = 3150;   // 180 deg in 1 s
  bool echo = true;                // the hand echoes the command line
  std::array<int, 3> object_counts{-1, -1, -1};  // where each finger meets the object (-1: none)
};

class Bh8Emulator {
 public:
  explicit Bh8Emulator(Bh8EmulatorConfig cfg);
  void receive(std::string_view bytes, double now_s, std::string& out);
  void advance(double now_s, std::string& out);
  void setObject(const std::array<int, 3>& counts) { cfg_.object_counts = counts; }
  const std::array<double, 4>& counts() const { return pos_; }
  bool busy() const { return busy_; }

 private:
  void handle(const std::string& line, std::string& out);
  Bh8EmulatorConfig cfg_;
  std::string line_;
  std::array<double, 4> pos_{}, target_{};
  bool initialized_ = false, busy_ = false;
  double now_ = 0;
};

void serve(Bh8Emulator& emu, SerialPort& port, const std::function<double()>& clock, const std::atomic<bool>& stop);

}  // namespace phri::drivers
