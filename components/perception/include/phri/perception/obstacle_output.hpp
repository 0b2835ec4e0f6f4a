// From tracks to what the arm controller reads: each obstacle-like track (obstacles and the person)
// as points with an effective radius (Eq 4.15-4.16: several points along a long object, spaced
// by at most its radius, each covering its part), and the nearest target or handle.
#pragma once

#include "phri/perception/params.hpp"
#include "phri/perception/tracker.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace phri::perception {

struct OutputPoint {
  std::uint32_t id = 0;  // track id * 16 + point index along it
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();
  double effective_radius_mm = 0;
};

// Appends the points of one track; at most max_points in all (the rest are counted, not sent).
void appendObstaclePoints(const Track& track, const ColorClass& cls, std::vector<OutputPoint>& out, std::size_t max_points,
                          int* dropped);

}  // namespace phri::perception
