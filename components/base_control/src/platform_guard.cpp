#include "phri/base_control/platform_guard.hpp"

#include "beam_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {
using detail::beamPoint;

double freeTravel(const Ranges& scan, double radius, double dx, double dy, const BeamTable* table) {
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < scan.count; ++b) {
    double x, y;
    if (!beamPoint(scan, table, b, x, y)) continue;
    const double along = x * dx + y * dy, across = -x * dy + y * dx;
    if (std::abs(across) >= radius) continue;
    const double travel = along - std::sqrt(radius * radius - across * across);
    if (along > 0 || travel > -radius) best = std::min(best, std::max(0.0, travel));
  }
  return best;
}

bool platformGuard(const VesParams& p, const Ranges& scan, const BeamTable* beams, double dt, double& vx, double& vy,
                   double& free_ahead_mm) {
  const double speed = std::hypot(vx, vy);
  if (!(speed > 1e-9)) return false;
  const double free = freeTravel(scan, p.ds.robot_radius_mm + p.guard_margin_mm, vx / speed, vy / speed, beams);
  free_ahead_mm = free;
  const double a = p.max_acceleration_mm_s2, T = dt;
  const double vmax = std::isfinite(free) ? std::max(0.0, a * (-T + std::sqrt(T * T + 2.0 * free / a))) : speed;
  double cap = std::min(speed, vmax);
  if (vx < 0 && !p.holonomic()) cap = std::min(cap, p.max_reverse_mm_s);
  if (cap < speed) {
    vx *= cap / speed, vy *= cap / speed;
    return true;
  }
  return false;
}

}  // namespace phri::base
