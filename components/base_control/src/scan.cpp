#include "phri/base_control/scan.hpp"

#include <cmath>

namespace phri::base {

void DeadReckoning::move(double vx, double vy, double wz, double dt) {
  if (!(dt > 0) || !std::isfinite(vx + vy + wz)) return;
  const double mid = yaw_rad + 0.5 * wz * dt, c = std::cos(mid), s = std::sin(mid);
  x_mm += (c * vx - s * vy) * dt, y_mm += (s * vx + c * vy) * dt;
  yaw_rad = std::remainder(yaw_rad + wz * dt, 2 * M_PI);
}

}  // namespace phri::base
