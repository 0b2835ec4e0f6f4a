#pragma once

#include "phri/sim/world.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace phri::scenario {
// One subplot per joint, the series against its [lo, hi] band (dashed red), written as PNG.
void plotJointSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                     const std::vector<std::vector<double>>& series, const std::vector<double>& lo,
                     const std::vector<double>& hi);
// The same with a label per subplot.
void plotSeries(const std::string& png, const std::string& title, const std::vector<double>& t,
                const std::vector<std::vector<double>>& series, const std::vector<std::string>& labels,
                const std::vector<double>& lo, const std::vector<double>& hi);

// Top view (like Fig 6.19): obstacles, platform path and footprints, hand and human paths.
struct TopView {
  std::vector<sim::Pose2> platform;
  std::vector<Eigen::Vector2d> hand, human;
  std::vector<sim::GroundObstacleSpec> obstacles;
  double footprint_radius_mm = 300;
};
void plotTopView(const std::string& png, const std::string& title, const TopView& v);

}  // namespace phri::scenario
