// Internal: one beam of a scan as a point in the platform frame (shared by the repulsion and the
// platform guard).
#pragma once

#include "phri/base_control/ves.hpp"

#include <cmath>
#include <limits>

namespace phri::base::detail {
// Beam b's reading as a point in the platform frame; false for no usable reading.
inline bool beamPoint(const Ranges& scan, const BeamTable* t, int b, double& x, double& y) {
  double r = scan.ranges_mm[b];
  if (std::isnan(r) || r == 0.0 || r == std::numeric_limits<double>::infinity() || (std::isfinite(r) && r < 0))
    return false;
  if (r == -std::numeric_limits<double>::infinity()) r = 0;  // closer than range_min: at the laser
  double c, s;
  if (t) {
    c = t->cos[static_cast<std::size_t>(b)], s = t->sin[static_cast<std::size_t>(b)];
  } else {
    const double a = scan.angle_min_rad + b * scan.angle_increment_rad + scan.mount[2];
    c = std::cos(a), s = std::sin(a);
  }
  x = scan.mount[0] + r * c, y = scan.mount[1] + r * s;
  return true;
}
}  // namespace phri::base::detail
