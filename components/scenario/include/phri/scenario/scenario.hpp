// The scenario schema: one Scenario for every offline and live run. An arm scenario has a task,
// obstacles in the arm base frame, noise, live-play rates and an optional contact section; a
// scenario with a `platform:` section is a mobile one (arm + platform + laser + human, arm
// obstacles in the world frame). Plain aggregates read strictly from YAML (file:line: key errors)
// and the pure functions of a scenario's time line. No runner here: the simulator reads this
// without linking any controller.
#pragma once

#include "phri/arm_control/params.hpp"
#include "phri/base_control/ves_params.hpp"
#include "phri/force_sensing/admittance_params.hpp"
#include "phri/force_sensing/model_kind.hpp"
#include "phri/kinematics/kinematics.hpp"
#include "phri/sim/base_sim.hpp"
#include "phri/sim/bh8.hpp"
#include "phri/supervisor/speech_params.hpp"
#include "phri/sim/ft_sensor.hpp"
#include "phri/sim/neck_sim.hpp"
#include "phri/sim/transport_person.hpp"
#include "phri/sim/laser.hpp"
#include "phri/sim/world.hpp"

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace phri::scenario {

using arm::Mode;
using arm::Twist;
using kin::JointVector;
using kin::Vec3;

struct Obstacle {
  std::string name;
  std::array<double, 3> position_mm{};
  std::array<double, 3> velocity_mm_s{};
  double radius_mm = 0;
  double appear_s = 0;
  double vanish_s = 1e9;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct HandStart {
  std::array<double, 3> position_mm{};
  std::array<double, 3> rpy_deg{};
  double psi_deg = 0;
  std::array<int, 3> branch{-1, -1, -1};
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct InitialState {
  std::vector<double> q_deg;      // either the joints ...
  std::optional<HandStart> hand;  // ... or a hand pose + arm angle (closed-form IK)
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

enum class TwistKind { Constant, Ellipse };
constexpr auto enumNames(TwistKind) {
  return std::array{config::EnumName<TwistKind>{"constant", TwistKind::Constant},
                    config::EnumName<TwistKind>{"ellipse", TwistKind::Ellipse}};
}

struct TwistProfile {
  TwistKind kind = TwistKind::Constant;  // constant | ellipse (Eq 4.33)
  std::array<double, 3> linear_mm_s{};
  std::array<double, 3> angular_rad_s{};
  double ax_mm_s = 40, ay_mm_s = 60, omega_rad_s = 0.2;  // ellipse: vx = ax cos(wt - pi/2), vy = -ay sin(wt - pi/2)
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

// A hand-task axis; its bit in a HandTwistCommand's axis_mask is 1 << its value.
enum class TaskAxis { Vx, Vy, Vz, Wx, Wy, Wz };
constexpr auto enumNames(TaskAxis) {
  using N = config::EnumName<TaskAxis>;
  return std::array{N{"vx", TaskAxis::Vx}, N{"vy", TaskAxis::Vy}, N{"vz", TaskAxis::Vz},
                    N{"wx", TaskAxis::Wx}, N{"wy", TaskAxis::Wy}, N{"wz", TaskAxis::Wz}};
}

struct TargetPath {
  std::array<double, 3> start_mm{};
  std::array<double, 3> velocity_mm_s{};
  double circle_radius_mm = 0;   // optional circular motion in the horizontal plane
  double circle_omega_rad_s = 0;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

// Live: phri-sim asks phri-supervisor for this task (with these parameters) instead of playing the
// task itself; the supervisor then requests the arm's mode and sends the hand twist or target.
struct SupervisorTaskSpec {
  std::string task;
  std::map<std::string, double> parameters;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct TaskSpec {
  arm::Mode mode = arm::Mode::HandVelocity;  // hold | hand_velocity | target_tracking | joint_move
  std::vector<TaskAxis> axes;          // vx vy vz wx wy wz
  TwistProfile twist;
  TargetPath target;
  std::vector<double> joint_target_deg;
  std::optional<SupervisorTaskSpec> supervisor;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct NoiseSpec {
  double amplitude_mm = 0;  // uniform in [-a, a] per coordinate (the thesis's +-20 mm)
  double dropout = 0;       // probability that an obstacle is missing from a sample
  unsigned seed = 1;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// How phri-sim plays the scenario live (ignored by the offline runner); every rate and divider of
// both players and of `phri run` comes from here.
// Where a live arm scenario's obstacles come from: phri-sim's ground truth with the noise model, or
// phri-perception seeing them in the simulator's stereo images (docs/perception.md).
enum class ObstacleSource { Truth, Images };
constexpr auto enumNames(ObstacleSource) {
  return std::array{config::EnumName<ObstacleSource>{"truth", ObstacleSource::Truth},
                    config::EnumName<ObstacleSource>{"images", ObstacleSource::Images}};
}

// Who stands for a device in a live run: phri-sim's model, or a driver (phri-lwa-driver on its
// emulated or real modules, whose joint_states phri-sim then follows for its world and truth;
// phri-urg-driver on the URG emulator that phri-sim's ray cast feeds; phri-ft-driver on the F/T
// emulator that phri-sim's sensor reading feeds).
enum class DeviceSource { Simulated, External };
constexpr auto enumNames(DeviceSource) {
  return std::array{config::EnumName<DeviceSource>{"simulated", DeviceSource::Simulated},
                    config::EnumName<DeviceSource>{"external", DeviceSource::External}};
}

struct SimSpec {
  double rate_hz = 1000;             // the simulator's loop: integration of arm and platform
  double joint_state_rate_hz = 100;  // joint_states (and sim/ground_truth) publication
  double controller_rate_hz = 100;   // the arm controller's rate: command deadline = 2 periods
  double obstacle_rate_hz = 30;      // phri/perception/arm_obstacles (and tracked_object) publication
  double task_rate_hz = 50;          // phri/arm/hand_twist publication
  double odom_rate_hz = 50;          // odom_pose publication (mobile)
  std::optional<sim::FtSensorParams> ft_sensor;  // when given: force/raw from the wrist sensor model
  ObstacleSource arm_obstacles_from = ObstacleSource::Truth;  // live runs: truth | images (phri-perception)
  // live, grasp: truth: phri-sim publishes the object on phri/perception/tracked_object; images:
  // phri-perception sees it (phri run starts it; the neck looks at the object's class; needs
  // arm_obstacles_from: images, one source for what the cameras see)
  ObstacleSource task_object_from = ObstacleSource::Truth;
  // Live: t = 0 waits until the arm controller (and in a mobile scenario phri-base-control) reports
  // every input fresh. false for a partial system whose chain never completes (another base
  // controller, no decoupling twist): the clock starts at the controller's first command in mode.
  bool start_waits_for_inputs = true;
  DeviceSource arm_device = DeviceSource::Simulated;    // live: simulated | external (phri run --arm-device)
  // live, mobile: external: phri-sim's ray cast goes to phri/sim/laser_truth for a laser emulator,
  // and `scan` comes from the laser's driver (phri run --laser-device)
  DeviceSource laser_device = DeviceSource::Simulated;
  // live: external: phri-sim's wrist sensor reading goes to sim/ft_truth for an F/T emulator, and
  // force/raw comes from the sensor's driver (phri run --ft-device)
  DeviceSource ft_device = DeviceSource::Simulated;
  // live, mobile: external: the wheel driver obeys cmd_vel and publishes odom_pose; phri-sim still
  // judges the commands and follows the driver's odometry (phri run --base-device)
  DeviceSource base_device = DeviceSource::Simulated;
  // live, grasp: external: the BH8's driver obeys phri/gripper/command and publishes
  // phri/gripper/state; phri-sim hands the object to the hand's emulator on sim/hand_object and
  // holds it while the driver says grasped (phri run --hand-device)
  DeviceSource hand_device = DeviceSource::Simulated;
  // live: the pan-tilt neck that phri-perception's look_at commands on phri/perception/neck_command
  // (speed and acceleration limited, clamped to its range; it starts where it is first pointed)
  sim::NeckSimParams neck;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};


// Contact with a fragile horizontal surface (Fig 5.3-5.5): the wrist sensor (the simulator's error
// model), calibrated first as `phri calibrate force` would (over the sample grid, sensor means), its
// compensation, and the admittance holding the contact force along z while the task moves x, y.
struct Pull {  // a person's pull on the hand (Fig 5.6), arm base frame
  std::array<double, 3> force_n{};
  double from_s = 0, to_s = 0;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct ContactSpec {
  std::optional<double> surface_z_mm;  // in the arm base frame; none: nothing underneath
  std::vector<Pull> pulls;
  double stiffness_n_mm = 0.4;         // a stretched, floating paper sheet: soft
  force::ModelKind compensation = force::ModelKind::Polynomial;  // polynomial | mass_com | none
  std::array<int, 2> degree{6, 4};
  std::array<int, 2> grid{9, 7};
  // Sample angles instead of the uniform grid (Fig 5.2's asymmetric 5 x 5: roll -180, -68.8, 0,
  // 57.3, 180; pitch -90, -30, 0, 45, 90); both or neither.
  std::vector<double> grid_roll_deg, grid_pitch_deg;
  sim::FtSensorParams sensor;
  force::AdmittanceParams admittance;  // force_axis fz with its setpoint
  double settle_s = 2;                 // contact metrics from then on
  bool compare_uncompensated = true;   // also run without compensation; both force traces in one plot
  // Zero the sensor at the start pose before the contact (the mean of 50 readings with nothing
  // touching becomes the zero, on top of the compensation or alone), as one tares a sensor.
  bool zero_at_start = false;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct Bound {
  std::optional<double> min, max;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct PlatformStart {
  double x_mm = 0, y_mm = 0, yaw_deg = 0;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct GraspObject {  // an object with a handle to grasp (world frame)
  std::string name;
  std::array<double, 3> handle_mm{};
  double appear_s = 0, vanish_s = 1e9;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
};

struct PlatformSpec {  // the `platform:` section of a scenario
  PlatformStart start;
  double arm_base_height_mm = 1000;  // frame {0} above the floor, on the platform's turning axis
  std::array<double, 3> arm_mount_rpy_deg{};  // the chain's base frame in {0} (x forward, z up)
  double control_rate_hz = 50;       // VES and platform commands
  std::vector<TaskAxis> hand_axes{TaskAxis::Vx, TaskAxis::Vy, TaskAxis::Vz};  // the hand task's axes (angular ones held)
  sim::BaseParams base;
  sim::LaserParams laser;
  base::VesParams ves;
  std::vector<sim::GroundObstacleSpec> ground_obstacles;
  std::optional<sim::HumanSpec> human;
  std::vector<GraspObject> objects;  // live: phri-sim reports the nearest visible one's handle
  force::AdmittanceParams admittance;
  sim::FtSensorParams ft_sensor;  // live runs only (the offline runner feeds the pull directly)
  supervisor::SpeechRuleParams speech;  // the supervisor's speech rules (§6.5) on this run's VES state
  std::optional<double> pass_x_mm;  // metrics: the platform has passed the blocking obstacles past this x (world)
  // Live: phri-sim asks phri-supervisor for this task and requests no mode itself.
  std::optional<SupervisorTaskSpec> supervisor_task;
  // The joint transportation (Fig 6.17): `human` leads the robot to objects[0] (grasped with the
  // scenario's `grasp:` BH8 and handle), lowers the hand, lets go, takes the lifted object's other
  // handle and carries it with the robot to destination_mm; supervisor_task joint_transportation.
  std::optional<sim::TransportPersonSpec> transport;
  unsigned seed = 1;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// An object to grasp (section 4.5, Fig 4.9), live only: phri-sim moves it on task.target's path
// until the hand grasps it (then it moves with the hand and weighs on the wrist sensor) and has the
// BH8 on the gripper topics; task.supervisor (track_grasp_drop) says what to do with it. mm.
struct GraspSpec {
  double object_diameter_mm = 40;   // the handle, between the fingers
  double object_mass_kg = 0.3;
  double capture_mm = 25;           // the handle is between the fingers when the hand is this close
  sim::Bh8Params gripper;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string robot;  // relative to the scenario file
  double dt_s = 0.01;
  double duration_s = 10;
  bool baseline = false;
  double link_radius_mm = 40;
  InitialState initial;
  arm::ControllerParams controller;
  // Arm scenarios (no platform):
  TaskSpec task;
  std::vector<Obstacle> obstacles;  // arm base frame
  NoiseSpec noise;
  SimSpec sim;
  std::optional<ContactSpec> contact;
  std::optional<GraspSpec> grasp;
  // Mobile scenarios:
  std::vector<Obstacle> arm_obstacles;  // world frame
  std::optional<PlatformSpec> platform;
  std::map<std::string, Bound> expect;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
  bool mobile() const { return platform.has_value(); }

  std::string file;  // where it was loaded from
};

Scenario loadScenario(const std::string& file);

// Where phri-sim publishes its wrist sensor's reading: force/raw, or sim/ft_truth for an F/T
// emulator when the sensor's driver publishes force/raw (sim.ft_device: external).
inline const char* wrenchTopic(const Scenario& sc) {
  return sc.sim.ft_device == DeviceSource::External ? "sim/ft_truth" : "force/raw";
}

// The metrics an `expect:` may bound, per kind of scenario.
const std::set<std::string>& armMetricNames();
const std::set<std::string>& mobileMetricNames();

// The time line of a scenario, pure functions of it.
kin::ChainModel scenarioRobot(const Scenario& scenario);
kin::JointVector initialConfiguration(const Scenario& scenario, const kin::ChainModel& model);
// The arm controller's parameters as the scenario runs them: on a platform the arm's reach is a hard
// limit 4 mm inside the VES's L2 max (ReachParams), so the arm never stretches singular.
arm::ControllerParams controllerParams(const Scenario& scenario, const kin::ChainModel& model);
std::uint8_t maskOf(const std::vector<TaskAxis>& axes);
Twist twistAt(const TwistProfile& profile, double t);
Vec3 targetAt(const TargetPath& path, double t);
Vec3 obstacleAt(const Obstacle& obstacle, double t);  // centre at scenario time t
// Link capsules (S-E, E-W, W-H, radius link_radius) to an obstacle sphere: surface distance.
double linkClearance(const Vec3& S, const Vec3& E, const Vec3& W, const Vec3& H, const Vec3& centre,
                     double link_radius, double obstacle_radius);

}  // namespace phri::scenario
