// Offline scenario runner: the controller against a kinematic arm at a fixed dt, in one process,
// deterministically (seeded noise). Writes DIR/metrics.json, DIR/trace.csv and PNG plots.
#pragma once

#include "phri/arm_control/controller.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/sim/ft_sensor.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phri::arm {

struct ScenarioObstacle {
  std::string name;
  std::array<double, 3> position_mm{};
  std::array<double, 3> velocity_mm_s{};
  double radius_mm = 0;
  double appear_s = 0;
  double vanish_s = 1e9;
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct HandStart {
  std::array<double, 3> position_mm{};
  std::array<double, 3> rpy_deg{};
  double psi_deg = 0;
  std::array<int, 3> branch{-1, -1, -1};
  void read(config::Reader& r);
};

struct InitialState {
  std::vector<double> q_deg;      // either the joints ...
  std::optional<HandStart> hand;  // ... or a hand pose + arm angle (closed-form IK)
  void read(config::Reader& r);
};

struct TwistProfile {
  std::string kind = "constant";  // constant | ellipse (Eq 4.33)
  std::array<double, 3> linear_mm_s{};
  std::array<double, 3> angular_rad_s{};
  double ax_mm_s = 40, ay_mm_s = 60, omega_rad_s = 0.2;  // ellipse: vx = ax cos(wt - pi/2), vy = -ay sin(wt - pi/2)
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct TargetPath {
  std::array<double, 3> start_mm{};
  std::array<double, 3> velocity_mm_s{};
  double circle_radius_mm = 0;   // optional circular motion in the horizontal plane
  double circle_omega_rad_s = 0;
  void read(config::Reader& r);
};

struct TaskSpec {
  std::string mode = "hand_velocity";  // hold | hand_velocity | target_tracking | joint_move
  std::vector<std::string> axes;       // vx vy vz wx wy wz
  TwistProfile twist;
  TargetPath target;
  std::vector<double> joint_target_deg;
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct NoiseSpec {
  double amplitude_mm = 0;  // uniform in [-a, a] per coordinate (the thesis's +-20 mm)
  double dropout = 0;       // probability that an obstacle is missing from a sample
  unsigned seed = 1;
  void read(config::Reader& r);
  config::Issues validate() const;
};

// How phri-sim plays the scenario live (ignored by the offline runner).
struct SimSpec {
  double rate_hz = 1000;             // arm integration
  double joint_state_rate_hz = 100;  // joint_states publication
  double controller_rate_hz = 100;   // the arm controller's rate: command deadline = 2 periods
  double obstacle_rate_hz = 30;      // phri/perception/arm_obstacles publication
  std::optional<sim::FtSensorParams> ft_sensor;  // when given: force/raw from the wrist sensor model
  void read(config::Reader& r);
  config::Issues validate() const;
};

// Contact with a fragile horizontal surface (Fig 5.3-5.5): the wrist sensor (the simulator's error
// model), calibrated first as `phri calibrate force` would (over the sample grid, sensor means), its
// compensation, and the admittance holding the contact force along z while the task moves x, y.
struct Pull {  // a person's pull on the hand (Fig 5.6), arm base frame
  std::array<double, 3> force_n{};
  double from_s = 0, to_s = 0;
  void read(config::Reader& r);
};

struct ContactSpec {
  std::optional<double> surface_z_mm;  // in the arm base frame; none: nothing underneath
  std::vector<Pull> pulls;
  double stiffness_n_mm = 0.4;         // a stretched, floating paper sheet: soft
  std::string compensation = "polynomial";  // polynomial | mass_com | none
  std::array<int, 2> degree{6, 4};
  std::array<int, 2> grid{9, 7};
  sim::FtSensorParams sensor;
  force::AdmittanceParams admittance;  // force_axis fz with its setpoint
  double settle_s = 2;                 // contact metrics from then on
  bool compare_uncompensated = true;   // also run without compensation; both force traces in one plot
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct Bound {
  std::optional<double> min, max;
  void read(config::Reader& r);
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
  ControllerParams controller;
  TaskSpec task;
  std::vector<ScenarioObstacle> obstacles;
  NoiseSpec noise;
  SimSpec sim;
  std::optional<ContactSpec> contact;
  std::map<std::string, Bound> expect;
  void read(config::Reader& r);
  config::Issues validate() const;

  std::string file;  // where it was loaded from
};

Scenario loadScenario(const std::string& file);

struct Metrics {
  std::map<std::string, std::optional<double>> values;  // null -> nullopt
};

struct ScenarioResult {
  Metrics metrics;
  std::vector<std::array<double, 3>> contact_trace;  // t, true contact force, compensated reading (N)
  std::vector<std::string> failures;  // expectations not met (and, for non-baselines, the safety rules)
};

// Pieces shared with the live runner, the mobile runner and the simulator (one scenario schema).
// The `expect:` bounds against the metrics: one failure line per bound not met.
void checkExpectations(const Metrics& metrics, const std::map<std::string, Bound>& expect,
                       std::vector<std::string>& failures);
// What every non-baseline must keep: velocity and acceleration ratios <= 1, no position
// violation, and (when given) a positive obstacle clearance.
void checkArmSafety(double max_velocity_ratio, double max_acceleration_ratio, long position_violations,
                    std::optional<double> min_clearance_mm, std::vector<std::string>& failures);
kin::ChainModel scenarioRobot(const Scenario& scenario);
kin::JointVector initialConfiguration(const Scenario& scenario, const kin::ChainModel& model);
std::uint8_t maskOf(const std::vector<std::string>& axes);
Mode modeOf(const std::string& mode);
Twist twistAt(const TwistProfile& profile, double t);
Vec3 targetAt(const TargetPath& path, double t);
Vec3 obstacleAt(const ScenarioObstacle& obstacle, double t);  // centre at scenario time t
// Link capsules (S-E, E-W, W-H, radius link_radius) to an obstacle sphere: surface distance.
double linkClearance(const Vec3& S, const Vec3& E, const Vec3& W, const Vec3& H, const Vec3& centre,
                     double link_radius, double obstacle_radius);

// Runs the scenario; writes the run folder when out_dir is non-empty.
ScenarioResult runScenario(const Scenario& scenario, const std::string& out_dir);

}  // namespace phri::arm
