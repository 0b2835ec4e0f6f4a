// The offline runner with the platform (chapter 6): the arm controller on a platform driven by the
// VES, a laser ray-cast against the ground world, and a human who leads the hand by a spring-damper
// pull turned into a hand twist by the admittance. Deterministic (seeded), one process, the same
// run-folder layout as the arm runner (metrics.json, trace.csv, PNG plots incl. a top view).
#pragma once

#include "phri/arm_control/scenario.hpp"
#include "phri/base_control/ves.hpp"
#include "phri/force_sensing/admittance.hpp"
#include "phri/sim/base_sim.hpp"
#include "phri/sim/ft_sensor.hpp"
#include "phri/sim/laser.hpp"

namespace phri::base {

struct PlatformStart {
  double x_mm = 0, y_mm = 0, yaw_deg = 0;
  void read(config::Reader& r);
};

struct GraspObject {  // an object with a handle to grasp (world frame)
  std::string name;
  std::array<double, 3> handle_mm{};
  double appear_s = 0, vanish_s = 1e9;
  void read(config::Reader& r);
};

struct PlatformSpec {  // the `platform:` section of a scenario
  PlatformStart start;
  double arm_base_height_mm = 1000;  // frame {0} above the floor, on the platform's turning axis
  std::array<double, 3> arm_mount_rpy_deg{};  // the chain's base frame in {0} (x forward, z up)
  double control_rate_hz = 50;       // VES and platform commands
  std::vector<std::string> hand_axes{"vx", "vy", "vz"};  // the hand task's axes (angular ones held)
  sim::BaseParams base;
  sim::LaserParams laser;
  VesParams ves;
  std::vector<sim::GroundObstacleSpec> ground_obstacles;
  std::optional<sim::HumanSpec> human;
  std::vector<GraspObject> objects;  // live: phri-sim reports the nearest visible one's handle
  force::AdmittanceParams admittance;
  sim::FtSensorParams ft_sensor;  // live runs only (the offline runner feeds the pull directly)
  unsigned seed = 1;
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct MobileScenario {
  std::string name, description, robot;
  double dt_s = 0.01, duration_s = 10;
  bool baseline = false;
  double link_radius_mm = 40;
  arm::InitialState initial;
  arm::ControllerParams controller;
  std::vector<arm::ScenarioObstacle> arm_obstacles;  // world frame
  PlatformSpec platform;
  std::map<std::string, arm::Bound> expect;
  std::string file;
  void read(config::Reader& r);
  config::Issues validate() const;
};

// True when the scenario file has a `platform:` section (the CLI dispatches on it).
bool isMobileScenario(const std::string& file);
MobileScenario loadMobileScenario(const std::string& file);
const std::set<std::string>& mobileMetricNames();
arm::ScenarioResult runMobileScenario(const MobileScenario& scenario, const std::string& out_dir);

// Top view (like Fig 6.19): obstacles, platform path and footprints, hand and human paths.
struct TopView {
  std::vector<sim::Pose2> platform;
  std::vector<Eigen::Vector2d> hand, human;
  std::vector<sim::GroundObstacleSpec> obstacles;
  double footprint_radius_mm = 300;
};
void plotTopView(const std::string& png, const std::string& title, const TopView& v);

}  // namespace phri::base
