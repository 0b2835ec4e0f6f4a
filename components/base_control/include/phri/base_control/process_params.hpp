// phri-base-control's config file (one field list: the process reads it, `phri run` writes it).
#pragma once

#include "phri/base_control/ves_params.hpp"

#include <array>
#include <string>

namespace phri::base {

struct BaseProcessParams {
  std::string robot;  // relative to the config file
  double rate_hz = 50;
  std::array<double, 3> laser_mount_xy_yaw{};  // mm, mm, deg on the platform
  double joint_state_timeout_s = 0.05;
  // The arm controller's status (phri/arm/status, 10 Hz) older than this, or one saying the arm does
  // not follow its task: the platform decelerates to rest (it never moves without a live arm
  // controller that holds the hand).
  double arm_status_timeout_s = 0.3;
  // Odometry that differs from the last command by more than the VES's acceleration limits reach in
  // this window: the drives do not follow (commands lost on the way), so the VES continues from the
  // measured velocity. 6 periods at 50 Hz: latency, the odometry period and its finite difference.
  double drive_follow_window_s = 0.12;
  // After this process stalled past its command deadline without fresh odometry, the longest it
  // waits for some before resuming from rest: at least the drives' braking time from full speed.
  double resume_odometry_wait_s = 0.5;
  base::VesParams ves;
  template <class A>
  void fields(A& r) {
    r.required("robot", robot);
    r.optional("rate_hz", rate_hz);
    r.optional("laser_mount_xy_yaw", laser_mount_xy_yaw);
    r.optional("joint_state_timeout_s", joint_state_timeout_s);
    r.optional("arm_status_timeout_s", arm_status_timeout_s);
    r.optional("drive_follow_window_s", drive_follow_window_s);
    r.optional("resume_odometry_wait_s", resume_odometry_wait_s);
    r.optional("ves", ves);
  }
  config::Issues validate() const {
    config::Issues is;
    config::requireThat(is, rate_hz > 0 && rate_hz <= 1000, "rate_hz",
                        "expected a value in (0, 1000], got " + config::formatNumber(rate_hz));
    config::requireThat(is, joint_state_timeout_s > 0, "joint_state_timeout_s", "expected > 0");
    config::requireThat(is, arm_status_timeout_s > 0 && arm_status_timeout_s <= 5, "arm_status_timeout_s",
                        "expected a value in (0, 5], got " + config::formatNumber(arm_status_timeout_s));
    config::requireThat(is, drive_follow_window_s > 0 && drive_follow_window_s <= 1, "drive_follow_window_s",
                        "expected a value in (0, 1], got " + config::formatNumber(drive_follow_window_s));
    config::requireThat(is, resume_odometry_wait_s > 0 && resume_odometry_wait_s <= 5, "resume_odometry_wait_s",
                        "expected a value in (0, 5], got " + config::formatNumber(resume_odometry_wait_s));
    return is;
  }
};

}  // namespace phri::base
