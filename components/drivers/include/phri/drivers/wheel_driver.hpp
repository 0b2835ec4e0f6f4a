// The wheel drives of the differential platform as CANopen CiA 402 nodes in profile velocity mode:
// set-up over SDO (mode, ramps, PDO mapping, the heartbeat, the drive's own RPDO deadline), NMT
// start, the CiA 402 state machine to "operation enabled", then each cycle the target velocities
// (RPDO1) and a SYNC, the status, velocity and position back (TPDO1, TPDO2), odometry from the
// positions. Defence in depth: a stale cmd_vel stream brings the platform to rest at the drives'
// deceleration; a command past the wheel limits is refused (rest); a drive fault, an emergency
// message, or a drive that falls silent for one deadline quick-stops both, naming the wheel.
#pragma once

#include "phri/drivers/can_port.hpp"
#include "phri/drivers/canopen.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace phri::drivers {

struct WheelDriverConfig {
  std::array<int, 2> nodes{1, 2};                 // left, right
  double counts_per_rad = 4096 * 50 / (2 * 3.14159265358979323846);  // encoder 4096/rev through a 50:1 gear
  double wheel_radius_mm = 100, track_mm = 500;   // phri-sim's platform model
  double max_wheel_speed_rad_s = 8, max_wheel_acceleration_rad_s2 = 12;
  double command_deadline_s = 0.03;
  double reply_timeout_s = 0.004;
  double drive_silent_s = 0.03;                   // no TPDO for one deadline: halt
  int heartbeat_ms = 20;
  int drive_rpdo_deadline_ms = 100;               // the drive quick-stops on its own when the driver falls silent
  double tolerance = 1e-6;
};

enum class WheelResult { Ok, NoCommand, Stale, Refused, Halted };
const char* toString(WheelResult r);

struct Odometry {
  double x_mm = 0, y_mm = 0, theta_rad = 0;
  double v_mm_s = 0, w_rad_s = 0;
  std::array<double, 2> wheel_rad_s{};
  bool fresh = false;     // both drives answered this cycle's SYNC (else the pose is the last one)
  double measured_s = -1; // the SYNC the pose was measured at (the driver's clock)
};

struct TwistIn {
  bool present = false;
  double v_mm_s = 0, w_rad_s = 0;
  double received_s = -1;
  // When its writer wrote it (any clock of the writer; NaN: unknown). A step is judged over the
  // longer of the driver's cycle and the interval between the writer's stamps, so that two
  // commands arriving within one cycle (a late one and its successor) are not read as one step
  // taken in one period.
  double written_s = std::numeric_limits<double>::quiet_NaN();
};

class WheelDriver {
 public:
  WheelDriver(CanPort& port, WheelDriverConfig cfg, std::function<double()> clock);
  // Throw std::runtime_error naming the wheel and the step. configure(): NMT reset, boot-up, the
  // SDO set-up; enable(): NMT start and the CiA 402 state machine to "operation enabled", after
  // which the drives' RPDO deadline runs (call cycle() from then on); start(): both.
  void configure();
  void enable();
  void start() {
    configure();
    enable();
  }
  WheelResult cycle(const TwistIn& cmd, double now_s);
  void stop();   // quick stop, then disable
  const Odometry& odometry() const { return odom_; }
  const std::string& message() const { return message_; }
  bool halted() const { return halted_; }
  int haltedWheel() const { return halted_wheel_; }

 private:
  bool sdo(int wheel, const CanFrame& req, canopen::SdoReply& rep, std::string& why);
  void sdoWrite(int wheel, std::uint16_t index, std::uint8_t sub, std::uint32_t value, int bytes, const char* what);
  // RPDOs, SYNC, and the TPDOs back within reply_timeout_s; true when all four came.
  bool exchange(std::uint16_t controlword, const std::array<std::int32_t, 2>& target, double now_s);
  void take(const CanFrame& in, double now_s, std::array<bool, 2>& got1, std::array<bool, 2>& got2);
  void halt(const std::string& why, int wheel);
  std::string wheelName(int w) const;

  CanPort& port_;
  WheelDriverConfig cfg_;
  std::function<double()> clock_;
  Odometry odom_;
  std::array<std::uint16_t, 2> status_{};
  std::array<std::int32_t, 2> position_{}, last_position_{};
  std::array<bool, 2> have_position_{};
  std::array<double, 2> last_seen_s_{-1, -1};
  std::array<double, 2> out_rad_s_{};
  double last_cycle_s_ = -1, sync_s_ = -1;
  double last_written_s_ = std::numeric_limits<double>::quiet_NaN();
  bool halted_ = false;
  int halted_wheel_ = -1;
  std::string message_;
};

}  // namespace phri::drivers
