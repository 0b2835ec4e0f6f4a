#include "phri/sim/laser.hpp"

#include <cmath>

namespace phri::sim {

template <class A>
void LaserParams::fields(A& r) {
  r.optional("beams", beams);
  r.optional("fov_deg", fov_deg);
  r.optional("range_min_mm", range_min_mm);
  r.optional("range_max_mm", range_max_mm);
  r.optional("noise_sd_mm", noise_sd_mm);
  r.optional("rate_hz", rate_hz);
  r.optional("mount_xy_yaw", mount_xy_yaw);
}

config::Issues LaserParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, beams >= 1 && beams <= 4096, "beams", "expected 1..4096, got " + std::to_string(beams));
  requireThat(is, fov_deg > 0 && fov_deg <= 360, "fov_deg", "expected in (0, 360], got " + formatNumber(fov_deg));
  requireThat(is, range_min_mm >= 0 && range_max_mm > range_min_mm, "range_max_mm",
              "expected > range_min_mm (" + formatNumber(range_min_mm) + "), got " + formatNumber(range_max_mm));
  requireThat(is, noise_sd_mm >= 0, "noise_sd_mm", "expected >= 0, got " + formatNumber(noise_sd_mm));
  requireThat(is, rate_hz > 0, "rate_hz", "expected > 0, got " + formatNumber(rate_hz));
  return is;
}

LaserSim::LaserSim(const LaserParams& p, unsigned seed) : p_(p), rng_(seed) {
  for (int i = 0; i < p_.beams; ++i) {
    const double a = p_.angleMin() + i * p_.angleIncrement();
    cos_.push_back(std::cos(a));
    sin_.push_back(std::sin(a));
  }
}

void LaserSim::scan(const Primitives& world, const Pose2& platform, std::vector<float>& ranges_mm) {
  ranges_mm.resize(static_cast<std::size_t>(p_.beams));
  const double c = std::cos(platform.yaw_rad), s = std::sin(platform.yaw_rad);
  const Vec2 origin = platform.position() + Vec2(c * p_.mount_xy_yaw[0] - s * p_.mount_xy_yaw[1],
                                                 s * p_.mount_xy_yaw[0] + c * p_.mount_xy_yaw[1]);
  const double yaw = platform.yaw_rad + p_.mount_xy_yaw[2] * M_PI / 180.0;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  for (std::size_t i = 0; i < cos_.size(); ++i) {
    const Vec2 dir(cy * cos_[i] - sy * sin_[i], sy * cos_[i] + cy * sin_[i]);
    double r = castRay(world, origin, dir, p_.range_max_mm);
    if (std::isfinite(r)) r += p_.noise_sd_mm * noise_(rng_);
    if (r < p_.range_min_mm) r = -std::numeric_limits<double>::infinity();
    else if (r > p_.range_max_mm) r = std::numeric_limits<double>::infinity();
    ranges_mm[i] = static_cast<float>(r);
  }
}

PHRI_CONFIG_FIELDS(LaserParams)

}  // namespace phri::sim
