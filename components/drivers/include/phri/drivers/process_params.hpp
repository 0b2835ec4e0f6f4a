// The driver processes' configuration files (strict YAML, one field list each): phri-lwa-driver,
// phri-lwa-emulator, phri-urg-driver, phri-urg-emulator, phri-ft-driver, phri-ft-emulator,
// phri-wheel-driver, phri-wheel-emulator, phri-bh8-driver, phri-bh8-emulator, and the F/T
// sensor's calibration file. Paths are relative to the file.
#pragma once

#include "phri/core/config.hpp"
#include "phri/drivers/ati_can.hpp"

#include <array>
#include <cmath>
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

// A serial device: a tty path (/dev/ttyACM0), or pty:NAME, the pseudo-terminal an emulator made
// (its slave linked at ptyLinkPath(NAME-<domain>), serial_port.hpp).
inline void requireSerialSpec(config::Issues& is, const std::string& key, const std::string& spec) {
  const bool pty = spec.rfind("pty:", 0) == 0;
  config::requireThat(is, pty ? spec.size() > 4 && spec.find('/') == std::string::npos : !spec.empty() && spec[0] == '/', key,
                      "expected a device path (/dev/ttyACM0) or pty:NAME, got '" + spec + "'");
}

struct UrgDriverProcessParams {
  std::string serial = "/dev/ttyACM0";  // the URG-04LX's USB port, or pty:NAME (its emulator's line; "-<domain>" is appended)
  int baud = 115200;                    // ignored by the USB CDC port and a pty
  std::string frame_id = "laser";
  double scan_deadline_s = 0.3;         // three scan periods without a good scan: stale
  double connect_timeout_s = 10;        // the port may appear later (an emulator starting, a USB device enumerating)
  template <class A>
  void fields(A& r) {
    r.optional("serial", serial);
    r.optional("baud", baud);
    r.optional("frame_id", frame_id);
    r.optional("scan_deadline_s", scan_deadline_s);
    r.optional("connect_timeout_s", connect_timeout_s);
  }
  config::Issues validate() const {
    config::Issues is;
    requireSerialSpec(is, "serial", serial);
    config::requireThat(is, baud == 19200 || baud == 57600 || baud == 115200 || baud == 500000 || baud == 750000, "baud",
                        "expected one of the URG's rates 19200, 57600, 115200, 500000, 750000, got " + std::to_string(baud));
    config::requireThat(is, !frame_id.empty(), "frame_id", "expected a frame name");
    config::requireThat(is, scan_deadline_s > 0.1, "scan_deadline_s", "expected more than one scan period (0.1 s), got " + config::formatNumber(scan_deadline_s));
    config::requireThat(is, connect_timeout_s >= 0, "connect_timeout_s", "expected >= 0, got " + config::formatNumber(connect_timeout_s));
    return is;
  }
};

struct UrgEmulatorProcessParams {
  std::string serial = "pty:urg";  // the pty it makes ("-<domain>" is appended)
  double rate_hz = 200;            // how often it reads the line and sends the scans due
  template <class A>
  void fields(A& r) {
    r.optional("serial", serial);
    r.optional("rate_hz", rate_hz);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, serial.rfind("pty:", 0) == 0 && serial.size() > 4 && serial.find('/') == std::string::npos, "serial",
                        "expected pty:NAME, got '" + serial + "'");
    config::requireThat(is, rate_hz >= 20 && rate_hz <= 10000, "rate_hz", "expected a value in [20, 10000], got " + config::formatNumber(rate_hz));
    return is;
  }
};

// The wrist sensor's counts-to-SI calibration (ATI's calibration file, as the sensor itself holds
// it): wrench = matrix (gauges - bias) / counts per unit, force rows first.
struct FtCalibrationFile {
  std::string serial;                              // the sensor it belongs to (said in the log)
  double counts_per_force = 1, counts_per_torque = 1;  // counts per N, per N m
  std::array<std::array<double, 6>, 6> matrix{};
  template <class A>
  void fields(A& r) {
    r.optional("serial", serial);
    r.required("counts_per_force", counts_per_force);
    r.required("counts_per_torque", counts_per_torque);
    r.required("matrix", matrix);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, serial.size() <= 8, "serial", "expected 8 characters at most (the sensor's), got '" + serial + "'");
    config::requireThat(is, counts_per_force > 0, "counts_per_force", "expected > 0, got " + config::formatNumber(counts_per_force));
    config::requireThat(is, counts_per_torque > 0, "counts_per_torque", "expected > 0, got " + config::formatNumber(counts_per_torque));
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t k = 0; k < 6; ++k)
        config::requireThat(is, std::isfinite(matrix[i][k]), "matrix", "expected finite entries, got " + config::formatNumber(matrix[i][k]) +
                                                                          " in row " + std::to_string(i + 1));
    return is;
  }
  ati::Calibration calibration() const { return {matrix, counts_per_force, counts_per_torque}; }
};

struct FtDriverProcessParams {
  std::string can = "can0";          // a kernel interface, or unix:NAME (the test bus; "-<domain>" is appended)
  int base = 0x20;                   // the sensor's base identifier (7 bits)
  std::string calibration;           // a calibration file (relative to this one); empty: the sensor's own
  double rate_hz = 100;              // one gauge read per period, published on force/raw
  double stale_s = 0.03;
  double reply_timeout_s = 0.008;    // each read waits this long at most for its two frames (< one period)
  int tare_samples = 0;              // > 0: tare over this many readings at start (the sensor unloaded)
  std::string frame_id = "ft_sensor";
  double connect_timeout_s = 10;
  template <class A>
  void fields(A& r) {
    r.optional("can", can);
    r.optional("base", base);
    r.optional("calibration", calibration);
    r.optional("rate_hz", rate_hz);
    r.optional("stale_s", stale_s);
    r.optional("reply_timeout_s", reply_timeout_s);
    r.optional("tare_samples", tare_samples);
    r.optional("frame_id", frame_id);
    r.optional("connect_timeout_s", connect_timeout_s);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, !can.empty(), "can", "expected an interface name or unix:NAME");
    config::requireThat(is, base >= 0 && base <= 0x7F, "base", "expected a base identifier 0..127, got " + std::to_string(base));
    config::requireThat(is, rate_hz > 0 && rate_hz <= 1000, "rate_hz", "expected a value in (0, 1000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, stale_s > 1.0 / rate_hz, "stale_s", "expected more than one period, got " + config::formatNumber(stale_s));
    config::requireThat(is, reply_timeout_s > 0 && reply_timeout_s < 1.0 / rate_hz, "reply_timeout_s",
                        "expected a value in (0, one period), got " + config::formatNumber(reply_timeout_s));
    config::requireThat(is, tare_samples >= 0, "tare_samples", "expected >= 0, got " + std::to_string(tare_samples));
    config::requireThat(is, !frame_id.empty(), "frame_id", "expected a frame name");
    return is;
  }
};

struct FtEmulatorProcessParams {
  std::string can = "unix:ft";  // the test bus it listens on ("-<domain>" is appended)
  int base = 0x20;
  std::string calibration;      // the emulated sensor's own calibration file (relative to this one)
  double rate_hz = 1000;
  template <class A>
  void fields(A& r) {
    r.optional("can", can);
    r.optional("base", base);
    r.required("calibration", calibration);
    r.optional("rate_hz", rate_hz);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, can.rfind("unix:", 0) == 0 && can.size() > 5, "can", "expected unix:NAME, got '" + can + "'");
    config::requireThat(is, base >= 0 && base <= 0x7F, "base", "expected a base identifier 0..127, got " + std::to_string(base));
    config::requireThat(is, rate_hz > 0 && rate_hz <= 10000, "rate_hz", "expected a value in (0, 10000], got " + config::formatNumber(rate_hz));
    return is;
  }
};

// The platform's two wheel drives (CANopen CiA 402), publishing odom_pose and obeying cmd_vel as
// phri-sim's platform does. Geometry and limits as the platform's (the scenario's platform.base).
struct WheelDriverProcessParams {
  std::string can = "can1";           // a kernel interface, or unix:NAME (the test bus; "-<domain>" is appended)
  std::array<int, 2> nodes{1, 2};     // left, right
  double rate_hz = 50;                // one exchange per period (RPDO, SYNC, TPDOs), odom_pose published
  int encoder_counts_per_rev = 4096;
  double gear_ratio = 50;
  double wheel_radius_mm = 100, track_mm = 500;
  double max_wheel_speed_rad_s = 8, max_wheel_acceleration_rad_s2 = 12;
  double command_deadline_s = 0.04;   // phri-sim's platform's deadline: then to rest
  double reply_timeout_s = 0.004;
  double drive_silent_s = 0.04;       // a drive without a PDO for this long: both quick-stop
  int heartbeat_ms = 20;
  int drive_rpdo_deadline_ms = 100;   // the drives stop on their own when this driver falls silent
  double start_x_mm = 0, start_y_mm = 0, start_yaw_deg = 0;  // the odometry's origin (odom frame: the start pose)
  std::string frame_id = "odom";
  double connect_timeout_s = 10;
  template <class A>
  void fields(A& r) {
    r.optional("can", can);
    r.optional("nodes", nodes);
    r.optional("rate_hz", rate_hz);
    r.optional("encoder_counts_per_rev", encoder_counts_per_rev);
    r.optional("gear_ratio", gear_ratio);
    r.optional("wheel_radius_mm", wheel_radius_mm);
    r.optional("track_mm", track_mm);
    r.optional("max_wheel_speed_rad_s", max_wheel_speed_rad_s);
    r.optional("max_wheel_acceleration_rad_s2", max_wheel_acceleration_rad_s2);
    r.optional("command_deadline_s", command_deadline_s);
    r.optional("reply_timeout_s", reply_timeout_s);
    r.optional("drive_silent_s", drive_silent_s);
    r.optional("heartbeat_ms", heartbeat_ms);
    r.optional("drive_rpdo_deadline_ms", drive_rpdo_deadline_ms);
    r.optional("start_x_mm", start_x_mm);
    r.optional("start_y_mm", start_y_mm);
    r.optional("start_yaw_deg", start_yaw_deg);
    r.optional("frame_id", frame_id);
    r.optional("connect_timeout_s", connect_timeout_s);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, !can.empty(), "can", "expected an interface name or unix:NAME");
    for (int n : nodes) config::requireThat(is, n >= 1 && n <= 127, "nodes", "expected CANopen node ids 1..127, got " + std::to_string(n));
    config::requireThat(is, nodes[0] != nodes[1], "nodes", "expected two different node ids, got " + std::to_string(nodes[0]) + " twice");
    config::requireThat(is, rate_hz > 0 && rate_hz <= 1000, "rate_hz", "expected a value in (0, 1000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, encoder_counts_per_rev > 0, "encoder_counts_per_rev", "expected > 0, got " + std::to_string(encoder_counts_per_rev));
    config::requireThat(is, gear_ratio > 0, "gear_ratio", "expected > 0, got " + config::formatNumber(gear_ratio));
    config::requireThat(is, wheel_radius_mm > 0, "wheel_radius_mm", "expected > 0, got " + config::formatNumber(wheel_radius_mm));
    config::requireThat(is, track_mm > 0, "track_mm", "expected > 0, got " + config::formatNumber(track_mm));
    config::requireThat(is, max_wheel_speed_rad_s > 0, "max_wheel_speed_rad_s", "expected > 0, got " + config::formatNumber(max_wheel_speed_rad_s));
    config::requireThat(is, max_wheel_acceleration_rad_s2 > 0, "max_wheel_acceleration_rad_s2",
                        "expected > 0, got " + config::formatNumber(max_wheel_acceleration_rad_s2));
    config::requireThat(is, command_deadline_s > 1.0 / rate_hz, "command_deadline_s",
                        "expected more than one period, got " + config::formatNumber(command_deadline_s));
    config::requireThat(is, reply_timeout_s > 0 && reply_timeout_s < 1.0 / rate_hz, "reply_timeout_s",
                        "expected a value in (0, one period), got " + config::formatNumber(reply_timeout_s));
    config::requireThat(is, drive_silent_s > 1.0 / rate_hz, "drive_silent_s", "expected more than one period, got " + config::formatNumber(drive_silent_s));
    config::requireThat(is, heartbeat_ms > 0 && heartbeat_ms <= 65535, "heartbeat_ms", "expected 1..65535, got " + std::to_string(heartbeat_ms));
    config::requireThat(is, drive_rpdo_deadline_ms > 1000.0 / rate_hz && drive_rpdo_deadline_ms <= 65535, "drive_rpdo_deadline_ms",
                        "expected more than one period (ms) and at most 65535, got " + std::to_string(drive_rpdo_deadline_ms));
    config::requireThat(is, std::isfinite(start_x_mm) && std::isfinite(start_y_mm) && std::isfinite(start_yaw_deg), "start_x_mm",
                        "expected a finite start pose");
    config::requireThat(is, !frame_id.empty(), "frame_id", "expected a frame name");
    config::requireThat(is, connect_timeout_s >= 0, "connect_timeout_s", "expected >= 0, got " + config::formatNumber(connect_timeout_s));
    return is;
  }
  double countsPerRad() const { return encoder_counts_per_rev * gear_ratio / (2 * M_PI); }
};

struct WheelEmulatorProcessParams {
  std::string can = "unix:wheels";    // the test bus it listens on ("-<domain>" is appended)
  std::array<int, 2> nodes{1, 2};
  double rate_hz = 1000;              // how often the drives advance (ramps, heartbeats, deadlines) between frames
  template <class A>
  void fields(A& r) {
    r.optional("can", can);
    r.optional("nodes", nodes);
    r.optional("rate_hz", rate_hz);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, can.rfind("unix:", 0) == 0 && can.size() > 5, "can", "expected unix:NAME, got '" + can + "'");
    for (int n : nodes) config::requireThat(is, n >= 1 && n <= 127, "nodes", "expected CANopen node ids 1..127, got " + std::to_string(n));
    config::requireThat(is, rate_hz > 0 && rate_hz <= 10000, "rate_hz", "expected a value in (0, 10000], got " + config::formatNumber(rate_hz));
    return is;
  }
};

// The BarrettHand on its serial port (supervisory mode), on the gripper topics as phri-sim's hand.
struct Bh8DriverProcessParams {
  std::string serial = "/dev/ttyUSB0";  // the hand's RS-232 (through a USB adapter), or pty:NAME (its emulator's)
  int baud = 9600;                      // the hand's default; ignored by a pty
  double rate_hz = 30;                  // phri/gripper/state, the positions read between commands
  double prompt_timeout_s = 2.0;        // a command without motion
  double motion_timeout_s = 10.0;       // HI, C, O, M: the hand's own motion takes 1-3 s
  double connect_timeout_s = 10;
  template <class A>
  void fields(A& r) {
    r.optional("serial", serial);
    r.optional("baud", baud);
    r.optional("rate_hz", rate_hz);
    r.optional("prompt_timeout_s", prompt_timeout_s);
    r.optional("motion_timeout_s", motion_timeout_s);
    r.optional("connect_timeout_s", connect_timeout_s);
  }
  config::Issues validate() const {
    config::Issues is;
    requireSerialSpec(is, "serial", serial);
    config::requireThat(is, baud == 9600 || baud == 19200 || baud == 38400, "baud",
                        "expected one of the hand's rates 9600, 19200, 38400, got " + std::to_string(baud));
    config::requireThat(is, rate_hz > 0 && rate_hz <= 100, "rate_hz", "expected a value in (0, 100], got " + config::formatNumber(rate_hz));
    config::requireThat(is, prompt_timeout_s > 0, "prompt_timeout_s", "expected > 0, got " + config::formatNumber(prompt_timeout_s));
    config::requireThat(is, motion_timeout_s >= prompt_timeout_s, "motion_timeout_s",
                        "expected >= prompt_timeout_s, got " + config::formatNumber(motion_timeout_s));
    config::requireThat(is, connect_timeout_s >= 0, "connect_timeout_s", "expected >= 0, got " + config::formatNumber(connect_timeout_s));
    return is;
  }
};

struct Bh8EmulatorProcessParams {
  std::string serial = "pty:bh8";          // the pty it makes ("-<domain>" is appended)
  double rate_hz = 200;                    // how often it reads the line and advances the fingers
  std::array<int, 3> object_counts{-1, -1, -1};  // where each finger meets the object (encoder counts; -1: none)
  template <class A>
  void fields(A& r) {
    r.optional("serial", serial);
    r.optional("rate_hz", rate_hz);
    r.optional("object_counts", object_counts);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, serial.rfind("pty:", 0) == 0 && serial.size() > 4 && serial.find('/') == std::string::npos, "serial",
                        "expected pty:NAME, got '" + serial + "'");
    config::requireThat(is, rate_hz >= 20 && rate_hz <= 10000, "rate_hz", "expected a value in [20, 10000], got " + config::formatNumber(rate_hz));
    for (int c : object_counts)
      config::requireThat(is, c == -1 || (c > 0 && c <= 17800), "object_counts", "expected -1 (none) or 1..17800, got " + std::to_string(c));
    return is;
  }
};

}  // namespace phri::drivers
