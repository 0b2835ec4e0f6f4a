// The dynamical-systems obstacle avoidance from laser ranges (Eq 6.22-6.26, 6.29): virtual
// distance sensors over the scan, each the nearest valid reading of its sector, push the VES.
#include "beam_point.hpp"
#include "phri/base_control/ves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {
using detail::beamPoint;

const BeamTable& BeamTable::update(const Ranges& scan) {
  if (count == scan.count && angle_min == scan.angle_min_rad && increment == scan.angle_increment_rad &&
      yaw == scan.mount[2])
    return *this;
  count = scan.count, angle_min = scan.angle_min_rad, increment = scan.angle_increment_rad, yaw = scan.mount[2];
  cos.resize(static_cast<std::size_t>(std::max(0, count)));
  sin.resize(cos.size());
  for (int b = 0; b < count; ++b) {
    const double a = angle_min + b * increment + yaw;
    cos[static_cast<std::size_t>(b)] = std::cos(a), sin[static_cast<std::size_t>(b)] = std::sin(a);
  }
  return *this;
}

Repulsion repulsion(const DsParams& p, double L_SB, const Ranges& scan, const BeamTable* table, double way_rad) {
  Repulsion out;
  if (scan.count <= 0 || !scan.ranges_mm) return out;
  const int sectors = std::min(p.sectors, scan.count);
  for (int s = 0; s < sectors; ++s) {
    const int b0 = s * scan.count / sectors, b1 = (s + 1) * scan.count / sectors;
    // The sector's nearest valid reading, as a point in the platform frame.
    double best = std::numeric_limits<double>::infinity();
    double bx = 0, by = 0;
    for (int b = b0; b < b1; ++b) {
      const double r = scan.ranges_mm[b];
      if (std::isnan(r) || r == 0.0 || (std::isfinite(r) && r < 0)) {
        ++out.invalid;  // no meaning: ignored (and counted)
        continue;
      }
      double x, y;
      if (!beamPoint(scan, table, b, x, y)) continue;  // +inf: no return within range
      const double d = x * x + y * y;
      if (d < best) best = d, bx = x, by = y;
    }
    best = std::sqrt(best);
    if (!std::isfinite(best)) continue;
    const double theta = std::atan2(by, bx);                // Eq 6.23: phi - psi_i = -theta_i
    const double d = std::max(0.0, best - p.robot_radius_mm);  // from the platform's edge
    if (d > p.range_cutoff_mm) continue;
    const double lambda = p.beta1 * std::exp(-d / p.beta2_mm);  // Eq 6.24
    const double reach = theta > 0 ? p.robot_radius_mm : L_SB;  // Eq 6.25: the shoulder on the right
    const double sigma = std::atan(std::tan(0.5 * p.delta_theta_rad) + reach / std::max(d, 1.0));
    out.m1 += lambda * (-theta) * std::exp(-theta * theta / (2 * sigma * sigma));  // Eq 6.22
    const double push = p.kappa * std::exp(-d / p.d_mm);
    out.f2 += push * std::cos(theta);  // Eq 6.26, positive = pushed back (see docs/thesis-notes.md)
    out.fy -= push * std::sin(theta);  // Eq 6.29, y
    if (std::isfinite(way_rad)) out.f_way += push * std::cos(theta - way_rad);  // phri's: against the way to the hand
  }
  return out;
}

}  // namespace phri::base
