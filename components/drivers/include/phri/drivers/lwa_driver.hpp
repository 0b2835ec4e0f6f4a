// The Light Weight Arm's driver logic: seven PowerCube modules on one CAN port, driven in velocity
// mode at the control rate. Defence in depth beneath the arm controller's hard stage: the driver
// itself refuses a command past the robot file's position, velocity or acceleration limits, brakes
// to rest at the acceleration limits on a stale command stream (the deadline phri-sim's drives
// use), and halts every module on bus-off, on a module's error state or on a module that stops
// answering, naming the joint. Pure of DDS: the process (phri-lwa-driver) is a thin adapter.
#pragma once

#include "phri/drivers/can_port.hpp"
#include "phri/drivers/powercube_protocol.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace phri::drivers {

// A joint's limits in SI units, as the robot file gives them (phri-lwa-driver copies
// kin::JointLimits in): the drivers' libraries use the standard library only.
struct JointLimit {
  double min_rad = 0, max_rad = 0;
  double max_velocity_rad_s = 0, max_acceleration_rad_s2 = 0;
};

struct LwaDriverConfig {
  std::vector<int> addresses;                 // the module's bus address of each joint, base first
  std::vector<JointLimit> limits;             // the robot file's (Table 2.2 for the LWA)
  std::vector<std::string> joint_names;
  double command_period_s = 0.01;             // the controller's period: accelerations judged over at least this
  int max_skipped_commands = 2;               // a step that skipped commands is judged over their periods, up to this many
  double command_deadline_s = 0.03;           // silence longer than this: brake to rest (phri-sim's deadline)
  double reply_timeout_s = 0.004;             // each cycle waits this long at most for the modules' replies
  double module_silent_s = 0.03;              // a module unanswered this long: halt (one deadline)
  double homing_timeout_s = 10.0;
  double startup_timeout_s = 0.0;             // the first module's first answer may take this long (booting)
  // Set-up's requests (start, home, reset; not the loop's) wait this long for each reply: a busy
  // host delays them (15 processes starting on two cores: a homing reply took more than 50 ms).
  double setup_reply_timeout_s = 0.5;
  double tolerance = 1e-6;                    // relative slack on the limits, as phri-sim's
  bool enable_module_watchdog = true;         // the modules halt on their own when the driver falls silent
};

enum class LwaState { Off, Ready, Running, Braking, Halted };
const char* toString(LwaState s);

// Why a cycle did not pass the command on.
enum class CycleResult {
  Ok,            // the command went to the modules
  NoCommand,     // none yet: holding at rest
  Stale,         // the command stream is older than the deadline: braking to rest
  Refused,       // the command broke a limit: braking to rest (see message)
  Halted,        // every module halted (latched until reset): see message
};
const char* toString(CycleResult r);

struct JointCommandIn {
  const double* velocity_rad_s = nullptr;  // nq values; null: no command yet
  int size = 0;
  double received_s = -1;                  // when it arrived (the driver's clock)
  std::uint64_t sequence = 0;              // the controller's sequence number; 0: none
  // The sequence number of the first command after a silence (the stream's start; 0: unknown): a
  // controller that starts from rest takes its k-th command's step from zero over k periods.
  std::uint64_t stream_start_sequence = 0;
};

struct LwaReadback {
  std::vector<double> q, qdot;         // from the modules' acknowledges and ActVel replies
  std::vector<double> commanded;       // what the driver sent this cycle
  std::vector<std::uint32_t> state_word;
  std::int64_t stamp_ns = 0;           // the newest reply's reception time
  bool complete = false;               // every module answered this cycle
};

struct LwaCounters {
  std::uint64_t cycles = 0, refused_commands = 0, stale_cycles = 0, missed_replies = 0,
                bad_frames = 0, error_frames = 0, send_failures = 0;
};

class LwaDriver {
 public:
  // Throws std::invalid_argument ("expected 7 addresses, got 6") on a config that does not fit.
  LwaDriver(CanPort& port, LwaDriverConfig config, std::function<double()> clock);

  // Set-up, blocking (not in the loop): finds each module, checks its state (a module in error is
  // reset once), writes the robot file's limits into it, reads its position. The modules'
  // watchdogs are armed by the first cycle (then refreshed every cycle).
  // Throws std::runtime_error naming the joint and what failed.
  void start();
  // Homes every module that is not homed yet, one after the other. Throws on a timeout or an error.
  void home();
  // One control cycle at time now_s: checks the command, sends the velocities, reads back.
  CycleResult cycle(const JointCommandIn& cmd, double now_s);
  // Brings every module to rest at the limits and halts them (the process's safe stop).
  void stop();
  // Clears a latched halt after the cause is gone (resets the modules). False with a message if not.
  bool reset(std::string& why);

  LwaState state() const { return state_; }
  const std::string& message() const { return message_; }  // the last refusal or halt, with the joint
  int haltedJoint() const { return halted_joint_; }         // -1: none
  const LwaReadback& readback() const { return rb_; }
  const LwaCounters& counters() const { return counters_; }
  int nq() const { return static_cast<int>(cfg_.addresses.size()); }

 private:
  bool request(const CanFrame& f, int joint, powercube::Reply& reply, double timeout_s, std::string& why);
  void haltAll(const std::string& why, int joint);
  std::string jointName(int j) const;
  bool checkCommand(const JointCommandIn& cmd, double dt);
  double judgedOver(const JointCommandIn& cmd, double cycle_dt) const;
  void brake(double dt);
  void exchange(double now_s);
  void armWatchdogs();

  CanPort& port_;
  LwaDriverConfig cfg_;
  std::function<double()> clock_;
  LwaState state_ = LwaState::Off;
  std::string message_;
  int halted_joint_ = -1;
  std::vector<double> out_;      // the velocity the modules were last told
  double maxAbsOut() const;
  std::vector<double> last_reply_s_;
  std::vector<std::uint32_t> config_;  // each module's Config word, read at start
  bool watchdogs_armed_ = false;
  std::vector<char> got_ack_, got_vel_;  // the cycle's replies per module (preallocated: no allocation in the loop)
  double last_cycle_s_ = -1;
  std::uint64_t applied_sequence_ = 0;  // the last command passed on, if the cycle before passed one (0: none)
  LwaReadback rb_;
  LwaCounters counters_;
};

}  // namespace phri::drivers
