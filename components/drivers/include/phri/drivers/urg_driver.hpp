// The Hokuyo URG-04LX driver logic over a serial port: SCIP 2.0 set-up (the sensor's parameters
// checked against what phri expects), the laser on, continuous scans (MD), each scan checked line
// by line and turned into REP 117 ranges in m. A garbled scan is dropped and said; no good scan
// for one deadline (3 scan periods) is "stale": the process publishes nothing, and phri-base-control's
// scan gate stops the platform. A closed port (unplugged) is reported at once.
#pragma once

#include "phri/drivers/scip_protocol.hpp"
#include "phri/drivers/serial_port.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace phri::drivers {

struct UrgDriverConfig {
  // The URG-04LX (its PP answer): steps 44..725 of 1024 per turn, the front at 384, 20..5600 mm.
  int first_step = 44, last_step = 725, front_step = 384, steps_per_turn = 1024;
  double range_max_mm = 4095;     // phri's laser model uses the 4 m the URG-04LX guarantees
  double range_min_mm = 20;
  double scan_period_s = 0.1;     // 600 rpm
  double scan_deadline_s = 0.3;   // three periods without a good scan: stale
  double reply_timeout_s = 1.0;   // set-up commands
};

struct LaserScanOut {
  double angle_min_rad = 0, angle_increment_rad = 0, range_min_m = 0, range_max_m = 0;
  double scan_time_s = 0;
  std::vector<float> ranges_m;   // REP 117: +inf no return, NaN erroneous
  std::uint32_t timestamp_ms = 0;  // the sensor's clock
  double received_s = 0;           // the driver's clock
};

enum class UrgPoll {
  Scan,         // out holds a new scan
  Nothing,      // no complete answer within the timeout (not stale yet)
  Dropped,      // an answer failed its checks (message: which line, why); counted
  Stale,        // no good scan for the deadline
  DeviceError,  // the sensor answered with an error status (message)
  Closed,       // the port closed: unplugged, or the other end of the line is gone
};
const char* toString(UrgPoll p);

struct UrgCounters {
  std::uint64_t scans = 0, dropped = 0, stale_polls = 0, overflows = 0;
};

class UrgDriver {
 public:
  UrgDriver(SerialPort& port, UrgDriverConfig config, std::function<double()> clock);
  // SCIP2.0, VV, PP (checked), BM, MD. Throws std::runtime_error saying which step failed.
  void start();
  // Waits up to timeout_s for the next scan.
  UrgPoll poll(double timeout_s, LaserScanOut& out);
  void stop();  // QT: the laser off
  const std::string& message() const { return message_; }
  const std::string& model() const { return model_; }
  const UrgCounters& counters() const { return counters_; }

 private:
  bool command(const std::string& cmd, scip::Response& r, std::string& why);
  UrgPoll take(const std::string& block, LaserScanOut& out);

  SerialPort& port_;
  UrgDriverConfig cfg_;
  std::function<double()> clock_;
  scip::BlockSplitter split_;
  std::string message_, model_;
  double last_good_s_ = -1;
  UrgCounters counters_;
};

}  // namespace phri::drivers
