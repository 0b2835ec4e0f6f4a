#include "phri/scenario/runner.hpp"

namespace phri::scenario {
using config::formatNumber;

void checkExpectations(const Metrics& metrics, const std::map<std::string, Bound>& expect,
                       std::vector<std::string>& failures) {
  for (const auto& [key, bound] : expect) {
    const auto it = metrics.values.find(key);
    if (it == metrics.values.end() || !it->second) {
      failures.push_back(key + ": expected a value, got null");
      continue;
    }
    const double v = *it->second;
    if (bound.min && !(v >= *bound.min))
      failures.push_back(key + ": expected >= " + formatNumber(*bound.min) + ", got " + formatNumber(v));
    if (bound.max && !(v <= *bound.max))
      failures.push_back(key + ": expected <= " + formatNumber(*bound.max) + ", got " + formatNumber(v));
  }
}

void checkArmSafety(double max_v, double max_a, long violations, std::optional<double> min_clear,
                    std::vector<std::string>& failures) {
  if (max_v > 1) failures.push_back("max_joint_velocity_ratio: expected <= 1 (not a baseline), got " + formatNumber(max_v));
  if (max_a > 1 + 1e-9) failures.push_back("max_joint_acceleration_ratio: expected <= 1 (not a baseline), got " + formatNumber(max_a));
  if (violations > 0) failures.push_back("joint_position_violations: expected 0 (not a baseline), got " + std::to_string(violations));
  if (min_clear && !(*min_clear > 0))
    failures.push_back("min_obstacle_clearance_mm: expected > 0 (not a baseline), got " + formatNumber(*min_clear));
}

ScenarioResult runScenario(const Scenario& scenario, const std::string& out_dir) {
  return scenario.mobile() ? runMobileScenario(scenario, out_dir) : runArmScenario(scenario, out_dir);
}

}  // namespace phri::scenario
