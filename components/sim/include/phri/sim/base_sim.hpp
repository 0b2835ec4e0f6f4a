// The simulated mobile platform: differential drive (nonholonomic) or holonomic, with wheel (or
// axis) speed and acceleration limits, odometry, a circular footprint checked against the ground
// obstacles (a collision is a fault), and braking when the command stream goes silent.
#pragma once

#include "phri/sim/arm_sim.hpp"
#include "phri/sim/world.hpp"

#include <array>
#include <limits>
#include <random>

namespace phri::sim {

enum class DriveKind { Differential, Holonomic };
constexpr auto enumNames(DriveKind) {
  return std::array{config::EnumName<DriveKind>{"differential", DriveKind::Differential},
                    config::EnumName<DriveKind>{"holonomic", DriveKind::Holonomic}};
}

struct BaseParams {
  DriveKind kind = DriveKind::Differential;  // differential | holonomic
  double footprint_radius_mm = 300;   // Table C.1 R_robot = 30 (cm)
  // differential
  double wheel_radius_mm = 100, track_mm = 500;
  double max_wheel_speed_rad_s = 8, max_wheel_acceleration_rad_s2 = 12;
  // holonomic (per axis of the platform frame)
  double max_speed_mm_s = 800, max_yaw_rate_rad_s = 1.5;
  double max_acceleration_mm_s2 = 1200, max_yaw_acceleration_rad_s2 = 3;
  double command_period_s = 0.02, command_deadline_s = 0.04;
  double odometry_slip = 0;  // relative noise on each wheel's travel (seeded)
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
  bool holonomic() const { return kind == DriveKind::Holonomic; }
};

struct PlatformTwist {
  double vx_mm_s = 0, vy_mm_s = 0, wz_rad_s = 0;  // platform frame
};

class BaseSim {
 public:
  BaseSim(const BaseParams& p, const Pose2& start, unsigned seed = 1);
  // A velocity command at time t. Non-finite commands are refused; a lateral speed on a
  // differential drive is a bad command; excess speed or acceleration is recorded, and the drive
  // saturates at its limit as real drives do. `written_s` (optional): when its writer wrote it,
  // on any clock of that writer; its step is judged over the longer of the two intervals since the
  // last command, so that a late simulator, which applies a command later than it was sent, does
  // not count the controller's steps over its own lateness.
  bool command(const PlatformTwist& v, double t, double written_s = std::numeric_limits<double>::quiet_NaN());
  void commandDeadlineMissed(double t, double deadline_s);  // the DDS event; deadline_s: the limit reported
  // Advances by dt ending at t; checks the footprint against `world`.
  void step(double dt, double t, const Primitives& world);

  // The platform as its wheel driver's odometry measured it (an external base device): the pose
  // the next step starts from. Its commands are still judged here, against the last setpoint.
  void track(const Pose2& measured) { pose_ = odom_ = measured; }

  const Pose2& pose() const { return pose_; }      // ground truth
  const Pose2& odometry() const { return odom_; }  // what the wheels say
  const PlatformTwist& twist() const { return v_; }
  double clearance() const { return clearance_; }  // footprint to the nearest obstacle, mm
  // While in contact: the platform's own speed toward the obstacle it touches (mm/s; <= 0 when it
  // stands or moves away). Tells a platform that drives into an obstacle from one that a moving
  // obstacle walks into (passive safety: at contact the platform does not close the gap).
  double contactApproach() const { return contact_approach_mm_s_; }
  bool braking() const { return braking_; }
  double lastCommandTime() const { return last_cmd_t_; }
  std::vector<Fault> takeFaults();
  std::size_t faultCount() const { return fault_count_; }
  const BaseParams& params() const { return p_; }

 private:
  void fault(FaultKind k, int axis, double value, double limit, double t, std::string detail);
  // Wheel (or axis) speeds of a platform twist and back.
  Eigen::Vector3d toActuators(const PlatformTwist& v) const;
  PlatformTwist fromActuators(const Eigen::Vector3d& w) const;
  // The drives toward a setpoint for dt, and the pose and odometry over it.
  void advance(const Eigen::Vector3d& setpoint, double dt);

  BaseParams p_;
  Pose2 pose_, odom_;
  PlatformTwist v_;
  Eigen::Vector3d actuators_ = Eigen::Vector3d::Zero(), setpoint_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d held_ = Eigen::Vector3d::Zero();  // the setpoint when the watchdog fired
  double brake_at_ = 0;                             // sim time the watchdog fired (braking)
  Eigen::Vector3d speed_limit_, accel_limit_;
  double last_cmd_t_ = 0, last_written_s_ = std::numeric_limits<double>::quiet_NaN(), clearance_ = std::numeric_limits<double>::infinity(), contact_approach_mm_s_ = 0;
  bool commanded_ = false, braking_ = false, in_collision_ = false;
  std::mt19937 rng_;
  std::normal_distribution<double> slip_{0.0, 1.0};
  std::vector<Fault> faults_;
  std::size_t fault_count_ = 0;
};

}  // namespace phri::sim
