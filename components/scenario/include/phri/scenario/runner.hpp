// The offline runners: a scenario against the pure controllers and the simulator's models, in one
// process at a fixed dt, deterministically (seeded noise). Each writes a run folder (metrics.json,
// trace.csv, plots) when given one.
#pragma once

#include "phri/force_sensing/compensation.hpp"
#include "phri/scenario/scenario.hpp"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace phri::scenario {

struct Metrics {
  std::map<std::string, std::optional<double>> values;  // null -> nullopt
};

struct ScenarioResult {
  Metrics metrics;
  std::vector<std::array<double, 3>> contact_trace;  // t, true contact force, compensated reading (N)
  std::vector<std::string> failures;  // expectations not met (and, for non-baselines, the safety rules)
  // The paths a live run is compared with, in memory: the arm runner's hand (the initial position,
  // then after every step; arm base frame), the mobile runner's platform (as in its trace.csv).
  std::vector<Vec3> hand_path;
  std::vector<JointVector> joint_path;  // the arm runner's joints, at the same instants as hand_path
  std::vector<Eigen::Vector2d> platform_path;
  std::vector<double> platform_yaw_rad;  // with platform_path
};

// The `expect:` bounds against the metrics: one failure line per bound not met.
void checkExpectations(const Metrics& metrics, const std::map<std::string, Bound>& expect,
                       std::vector<std::string>& failures);
// What every non-baseline must keep: velocity and acceleration ratios <= 1, no position
// violation, and (when given) a positive obstacle clearance.
void checkArmSafety(double max_velocity_ratio, double max_acceleration_ratio, long position_violations,
                    std::optional<double> min_clearance_mm, std::vector<std::string>& failures);

// Runs the scenario (the arm or the mobile runner by its kind); writes the run folder when out_dir
// is non-empty.
ScenarioResult runScenario(const Scenario& scenario, const std::string& out_dir);
ScenarioResult runArmScenario(const Scenario& scenario, const std::string& out_dir);
// A contact scenario's sensor calibrated as the offline run does (as `phri calibrate force` would:
// the mean of 50 readings at each orientation of the grid), on a sensor of the scenario's model.
force::Calibration contactCalibration(const Scenario& scenario);
ScenarioResult runMobileScenario(const Scenario& scenario, const std::string& out_dir);

}  // namespace phri::scenario
