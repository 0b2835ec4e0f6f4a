#include "phri/kinematics/kinematics.hpp"

#include <cmath>

namespace phri::kin {

Vec3 rotationLog(const Mat3& R) {
  // Directly from R's skew part below 90 degrees, where it is well conditioned; Eigen's quaternion
  // route beyond.
  const Vec3 v = 0.5 * Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // sin(angle) axis
  const double c = 0.5 * (R.trace() - 1.0), s2 = v.squaredNorm();                   // cos(angle), sin^2
  if (c > 0.0) {
    if (s2 < 1e-12) return (1.0 + s2 / 6.0) * v;  // angle / sin(angle) to O(angle^4)
    const double s = std::sqrt(s2);
    return (std::atan2(s, c) / s) * v;
  }
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Mat3 rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R) {
  // Eq 3.11-3.19 with the names of the errata: pitch about y, yaw about z, roll about x.
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(std::abs(R(2, 0)) - 1.0) < 1e-12) {
    const double yaw = 0;
    const double roll = R(2, 0) < 0 ? std::atan2(R(0, 1), R(1, 1)) : -std::atan2(R(0, 1), R(1, 1));
    return {roll, pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

}  // namespace phri::kin
