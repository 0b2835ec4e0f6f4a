// The driver processes' configuration files (strict YAML, one field list each): phri-lwa-driver
// and phri-lwa-emulator. Paths are relative to the file.
#pragma once

#include "phri/core/config.hpp"

#include <string>
#include <vector>

namespace phri::drivers {

struct LwaDriverProcessParams {
  std::string robot;                  // the robot file: limits and joint names
  std::string can = "can0";           // a kernel interface, or unix:NAME (the test bus; "-<domain>" is appended)
  std::vector<int> addresses;         // empty: 1..n
  double rate_hz = 100;
  double command_deadline_s = 0.03;
  double reply_timeout_s = 0.004;
  double module_silent_s = 0.03;
  double connect_timeout_s = 10;      // the test bus's emulator may start later
  bool home = true;
  template <class A>
  void fields(A& r) {
    r.required("robot", robot);
    r.optional("can", can);
    r.optional("addresses", addresses);
    r.optional("rate_hz", rate_hz);
    r.optional("command_deadline_s", command_deadline_s);
    r.optional("reply_timeout_s", reply_timeout_s);
    r.optional("module_silent_s", module_silent_s);
    r.optional("connect_timeout_s", connect_timeout_s);
    r.optional("home", home);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, rate_hz > 0 && rate_hz <= 1000, "rate_hz", "expected a value in (0, 1000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, command_deadline_s > 0, "command_deadline_s", "expected > 0, got " + config::formatNumber(command_deadline_s));
    config::requireThat(is, reply_timeout_s > 0 && reply_timeout_s < 1.0 / rate_hz, "reply_timeout_s",
                        "expected a value in (0, one period), got " + config::formatNumber(reply_timeout_s));
    config::requireThat(is, module_silent_s > 0, "module_silent_s", "expected > 0, got " + config::formatNumber(module_silent_s));
    config::requireThat(is, !can.empty(), "can", "expected an interface name or unix:NAME");
    for (int a : addresses) config::requireThat(is, a >= 1 && a <= 31, "addresses", "expected module addresses 1..31, got " + std::to_string(a));
    return is;
  }
};

struct LwaEmulatorProcessParams {
  std::string robot;
  std::string can = "unix:lwa";       // the test bus it listens on ("-<domain>" is appended)
  std::vector<double> start_deg;      // the modules' positions at power-on; empty: all 0
  double homing_time_s = 0.2;
  double rate_hz = 1000;              // how often the modules advance between frames
  template <class A>
  void fields(A& r) {
    r.required("robot", robot);
    r.optional("can", can);
    r.optional("start_deg", start_deg);
    r.optional("homing_time_s", homing_time_s);
    r.optional("rate_hz", rate_hz);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, can.rfind("unix:", 0) == 0 && can.size() > 5, "can", "expected unix:NAME, got '" + can + "'");
    config::requireThat(is, homing_time_s >= 0, "homing_time_s", "expected >= 0, got " + config::formatNumber(homing_time_s));
    config::requireThat(is, rate_hz > 0 && rate_hz <= 10000, "rate_hz", "expected a value in (0, 10000], got " + config::formatNumber(rate_hz));
    return is;
  }
};

}  // namespace phri::drivers
