#include "phri/base_control/drive_follow.hpp"

#include <cmath>

namespace phri::base {

bool drivesFollow(const BaseCommand& last, const PlatformVelocity& measured, const VesParams& p, double window_s) {
  const double lin = std::hypot(last.vx_mm_s - measured.vx_mm_s, last.vy_mm_s - measured.vy_mm_s);
  const double yaw = std::abs(last.wz_rad_s - measured.wz_rad_s);
  // Written so that a NaN anywhere reads as "not following": the caller then continues from the
  // measured velocity only if that one is finite (the gate returns finite velocities only).
  return lin <= p.max_acceleration_mm_s2 * window_s && yaw <= p.max_yaw_acceleration_rad_s2 * window_s;
}

}  // namespace phri::base
