#include "phri/base_control/platform_guard.hpp"

#include "beam_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {
using detail::beamPoint;

namespace {
// A point (x, y) in the corridor of a disc of `radius` moving along (dx, dy): lowers `best` to the
// travel before the disc touches it. Only a point ahead of the centre (along > 0) comes closer: one
// beside or behind, even within the margin, recedes. A point the straight motion passes beside at
// `pass` or more from the centre never blocks (the scan's points: the footprint plus half the
// margin). Before, every point inside the margin not behind the centre blocked all travel, and the
// platform of Fig 6.13, parallel to the boxes 77 mm off, could not drive on past their end.
inline void corridorPoint(double x, double y, double radius, double pass, double dx, double dy, double& best) {
  const double along = x * dx + y * dy, across = -x * dy + y * dx;
  if (!(along > 0) || std::abs(across) >= std::min(radius, pass)) return;
  const double travel = along - std::sqrt(radius * radius - across * across);
  best = std::min(best, std::max(0.0, travel));
}
}  // namespace

double freeTravel(const Ranges& scan, double radius, double pass, double dx, double dy, const BeamTable* table) {
  double best = std::numeric_limits<double>::infinity();
  for (int b = 0; b < scan.count; ++b) {
    double x, y;
    if (beamPoint(scan, table, b, x, y)) corridorPoint(x, y, radius, pass, dx, dy, best);
  }
  return best;
}

bool platformGuard(const VesParams& p, const Ranges& scan, const BeamTable* beams, double dt, double& vx, double& vy,
                   double& free_ahead_mm, const std::vector<MovingPoint>* moving,
                   const std::vector<MovingPoint>* remembered) {
  const double speed = std::hypot(vx, vy);
  if (!(speed > 1e-9)) return false;
  const double radius = p.ds.robot_radius_mm + p.guard_margin_mm, dx = vx / speed, dy = vy / speed;
  const double pass = p.ds.robot_radius_mm + 0.5 * p.guard_margin_mm;
  double free = freeTravel(scan, radius, pass, dx, dy, beams);
  if (moving) {
    const double horizon = speed / p.max_acceleration_mm_s2 + dt;  // until the platform could stop
    // Anywhere it can reach by then: the estimate sees only the motion along its surface's
    // normal, so at least assumed_speed_mm_s in any direction.
    for (const MovingPoint& m : *moving) {
      const double reach = std::max(std::hypot(m.vx_mm_s, m.vy_mm_s), p.moving.assumed_speed_mm_s) * horizon;
      corridorPoint(m.x_mm, m.y_mm, radius + reach, radius + reach, dx, dy, free);  // moving: the whole margin
    }
  }
  if (remembered)
    for (const MovingPoint& m : *remembered) corridorPoint(m.x_mm, m.y_mm, radius, pass, dx, dy, free);
  free_ahead_mm = free;
  const double a = p.max_acceleration_mm_s2, T = dt;
  const double vmax = std::isfinite(free) ? std::max(0.0, a * (-T + std::sqrt(T * T + 2.0 * free / a))) : speed;
  double cap = std::min(speed, vmax);
  // Backwards (the laser does not see behind) at most max_reverse_mm_s: the whole velocity scaled
  // so that its backward part stays within it (a holonomic platform keeps its direction).
  if (vx < -p.max_reverse_mm_s) cap = std::min(cap, speed * p.max_reverse_mm_s / -vx);
  if (cap < speed) {
    vx *= cap / speed, vy *= cap / speed;
    return true;
  }
  return false;
}

}  // namespace phri::base
