#include "phri/perception/neck.hpp"

#include <algorithm>
#include <cmath>

namespace phri::perception {

template <class A>
void NeckParams::fields(A& a) {
  a.optional("pan_axis_in_base_mm", pan_axis_in_base_mm);
  a.optional("tilt_above_pan_mm", tilt_above_pan_mm);
  a.optional("camera_in_tilt_mm", camera_in_tilt_mm);
  a.optional("pan_min_deg", pan_min_deg);
  a.optional("pan_max_deg", pan_max_deg);
  a.optional("tilt_min_deg", tilt_min_deg);
  a.optional("tilt_max_deg", tilt_max_deg);
  a.optional("max_speed_deg_s", max_speed_deg_s);
  a.optional("on_platform", on_platform);
  a.optional("arm_base_in_platform_mm", arm_base_in_platform_mm);
  a.optional("arm_base_in_platform_rpy_deg", arm_base_in_platform_rpy_deg);
}
PHRI_CONFIG_FIELDS(NeckParams)

config::Issues NeckParams::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, pan_min_deg < pan_max_deg && pan_min_deg >= -180 && pan_max_deg <= 180, "pan_max_deg",
              "expected pan_min_deg < pan_max_deg within [-180, 180], got " + formatNumber(pan_min_deg) + ".." +
                  formatNumber(pan_max_deg));
  requireThat(is, tilt_min_deg < tilt_max_deg && tilt_min_deg >= -90 && tilt_max_deg <= 90, "tilt_max_deg",
              "expected tilt_min_deg < tilt_max_deg within [-90, 90], got " + formatNumber(tilt_min_deg) + ".." +
                  formatNumber(tilt_max_deg));
  requireThat(is, max_speed_deg_s > 0, "max_speed_deg_s", "expected > 0, got " + formatNumber(max_speed_deg_s));
  return is;
}

namespace {
constexpr double kDeg = M_PI / 180.0;

// Optical axes (z forward, x right, y down) from the neck's (x forward, y left, z up).
Eigen::Matrix3d opticalFromNeck() {
  Eigen::Matrix3d m;
  m << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  return m;  // rows: optical x, y, z in neck coordinates
}
}  // namespace

Eigen::Isometry3d neckMountInBase(const NeckParams& p) {
  if (!p.on_platform) return Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_in_platform = Eigen::Isometry3d::Identity();
  const auto& t = p.arm_base_in_platform_mm;
  const auto& r = p.arm_base_in_platform_rpy_deg;
  base_in_platform.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  base_in_platform.linear() = (Eigen::AngleAxisd(r[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(r[1] * kDeg, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(r[0] * kDeg, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  return base_in_platform.inverse();
}

Eigen::Isometry3d cameraInBase(const NeckParams& p, const NeckState& q) {
  Eigen::Isometry3d pan = Eigen::Isometry3d::Identity();
  pan.translation() = Eigen::Vector3d(p.pan_axis_in_base_mm[0], p.pan_axis_in_base_mm[1], p.pan_axis_in_base_mm[2]);
  pan.linear() = Eigen::AngleAxisd(q.pan_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d tilt = Eigen::Isometry3d::Identity();
  tilt.translation() = Eigen::Vector3d(0, 0, p.tilt_above_pan_mm);
  tilt.linear() = Eigen::AngleAxisd(q.tilt_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.translation() = Eigen::Vector3d(p.camera_in_tilt_mm[0], p.camera_in_tilt_mm[1], p.camera_in_tilt_mm[2]);
  cam.linear() = opticalFromNeck().transpose();  // columns: optical axes in the tilt frame
  return neckMountInBase(p) * pan * tilt * cam;
}

NeckState lookAtAngles(const NeckParams& p, const Eigen::Vector3d& target) {
  NeckState q;
  for (int it = 0; it < 6; ++it) {
    // The target in the camera frame; turn each joint by the angle it is off the optical axis.
    const Eigen::Vector3d c = cameraInBase(p, q).inverse() * target;
    if (c.z() <= 1e-6) {  // behind: aim the pan straight at it first
      const Eigen::Vector3d t = neckMountInBase(p).inverse() * target;  // in the frame the neck stands on
      const Eigen::Vector3d d = t - Eigen::Vector3d(p.pan_axis_in_base_mm[0], p.pan_axis_in_base_mm[1], 0);
      q.pan_rad = std::atan2(d.y(), d.x());
      continue;
    }
    q.pan_rad += std::atan2(-c.x(), c.z());
    q.tilt_rad += std::atan2(c.y(), std::hypot(c.x(), c.z()));
  }
  q.pan_rad = std::clamp(std::remainder(q.pan_rad, 2 * M_PI), p.pan_min_deg * kDeg, p.pan_max_deg * kDeg);
  q.tilt_rad = std::clamp(q.tilt_rad, p.tilt_min_deg * kDeg, p.tilt_max_deg * kDeg);
  return q;
}

NeckState stepToward(const NeckParams& p, const NeckState& now, const NeckState& goal, double dt_s) {
  const double step = p.max_speed_deg_s * kDeg * dt_s;
  NeckState out;
  out.pan_rad = std::clamp(now.pan_rad + std::clamp(goal.pan_rad - now.pan_rad, -step, step), p.pan_min_deg * kDeg,
                           p.pan_max_deg * kDeg);
  out.tilt_rad = std::clamp(now.tilt_rad + std::clamp(goal.tilt_rad - now.tilt_rad, -step, step), p.tilt_min_deg * kDeg,
                            p.tilt_max_deg * kDeg);
  return out;
}

}  // namespace phri::perception
