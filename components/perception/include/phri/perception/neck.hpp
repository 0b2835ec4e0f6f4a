// The pan-tilt neck that carries the stereo pair (ARoS, Dumbo: chapter 2). Pan turns about the
// neck's z (up), tilt about the panned y (left; positive looks down). Its forward kinematics put
// the left camera's optical frame (z along the view, x right, y down) in the arm base frame {0}.
// Units: mm, rad (deg in config).
#pragma once

#include "phri/core/config.hpp"

#include <Eigen/Geometry>

#include <array>

namespace phri::perception {

struct NeckParams {
  std::array<double, 3> pan_axis_in_base_mm{0, 250, 450};  // pan axis origin in {0}
  double tilt_above_pan_mm = 80;                            // tilt axis above the pan origin
  std::array<double, 3> camera_in_tilt_mm{40, 60, 30};      // left camera centre in the tilt frame
  double pan_min_deg = -150, pan_max_deg = 150;
  double tilt_min_deg = -30, tilt_max_deg = 60;
  double max_speed_deg_s = 90;  // each joint
  // Dumbo: the neck stands on the platform, not on the arm's base. pan_axis_in_base_mm is then
  // in the platform frame {P} (x forward, y left, z up), and {0} is placed in {P} by these.
  bool on_platform = false;
  std::array<double, 3> arm_base_in_platform_mm{0, -250, 600};
  std::array<double, 3> arm_base_in_platform_rpy_deg{0, 0, 0};  // roll about x, pitch y, yaw z
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct NeckState {
  double pan_rad = 0, tilt_rad = 0;
};

// The left camera's optical frame in {0} (through {P} when the neck is on the platform).
Eigen::Isometry3d cameraInBase(const NeckParams& p, const NeckState& q);
// The frame the neck stands on (its pan axis given there) in {0}: {P}, or {0} itself.
Eigen::Isometry3d neckMountInBase(const NeckParams& p);

// look_at: the joint angles that put `target_base_mm` on the left camera's optical axis, within
// the limits (a fixed-point solve that accounts for the camera's offset from the axes).
NeckState lookAtAngles(const NeckParams& p, const Eigen::Vector3d& target_base_mm);
// One step of the look_at mode: toward the goal at the speed limit, clamped to the limits.
NeckState stepToward(const NeckParams& p, const NeckState& now, const NeckState& goal, double dt_s);

}  // namespace phri::perception
