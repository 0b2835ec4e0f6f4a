// The BarrettHand driver logic over a serial port (supervisory mode): initialise, open, close
// until every finger stalls (the grasp), spread to an angle, stop where it is, and read back
// positions and strain. Supervisory commands run to completion before the next prompt, so a
// command blocks the line for its motion; the process runs it off its loop thread.
#pragma once

#include "phri/drivers/bh8_protocol.hpp"
#include "phri/drivers/serial_port.hpp"

#include <array>
#include <functional>
#include <string>

namespace phri::drivers {

struct Bh8DriverConfig {
  double prompt_timeout_s = 2.0;     // for commands without motion
  double motion_timeout_s = 10.0;    // HI, C, O, M: the hand's own motion time is 1-3 s
  int stall_margin_counts = 200;     // a closed finger short of its end by more than this stopped on an object
  double strain_range = 255;         // SG reads 0..255
};

enum class HandResult { Ok, Error, Timeout, Closed };
const char* toString(HandResult r);

struct HandState {
  std::array<double, 3> finger_rad{};
  double spread_rad = 0;
  std::array<double, 3> strain{};
  std::array<bool, 3> stalled{};
  bool grasped = false;
};

class Bh8Driver {
 public:
  Bh8Driver(SerialPort& port, Bh8DriverConfig config, std::function<double()> clock);
  // Waits for the prompt, then HI. Throws std::runtime_error naming the port and the answer.
  void start();
  HandResult open();
  HandResult close();                 // the grasp: every finger closes until it stalls
  HandResult spread(double rad);      // 0..pi
  HandResult stop();                  // T: the motors idle, the fingers hold where they are
  HandResult read(HandState& out);    // positions and strain
  const std::string& message() const { return message_; }

 private:
  HandResult run(const std::string& cmd, double timeout_s, bh8::Answer* answer = nullptr);
  SerialPort& port_;
  Bh8DriverConfig cfg_;
  std::function<double()> clock_;
  bh8::AnswerSplitter split_;
  std::string message_;
  bool closed_last_ = false;
};

}  // namespace phri::drivers
