// phri-base-control's input handling as a plain class (no DDS): the joint state becomes the arm's
// points for the VES, or a NaN hand (the VES then stops the platform) when it is missing, stale or
// bad; the scan becomes Ranges in mm, not fresh when it is old or its geometry is unusable. Each
// rejected sample names its field and why, once per sample.
#pragma once

#include "phri/base_control/process_params.hpp"
#include "phri/base_control/ves.hpp"
#include "phri/kinematics/kinematics.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace phri::base {

struct JointPositions {  // the newest joint_states sample
  const double* position = nullptr;
  std::size_t count = 0;
  double age_s = 0;
};

struct ScanSample {  // the newest scan, as sensor_msgs/LaserScan has it (metres)
  const float* ranges_m = nullptr;
  std::size_t count = 0;
  double angle_min_rad = 0, angle_increment_rad = 0;
  double age_s = 0;
  std::uint64_t sequence = 0;  // tells a new sample from the same one read again
};

struct OdometrySample {  // the newest odom_pose sample (ROS: metres, quaternion)
  double stamp_s = 0;
  double x_m = 0, y_m = 0, qz = 0, qw = 1;
  double age_s = 0;
  std::uint64_t sequence = 0;
  // Since its writer wrote it (DDS source time, wall clock): a process resumed after a stall
  // receives the samples queued meanwhile, fresh in reception (age_s) and old in content.
  double written_age_s = 0;
};

struct ArmStatusSample {  // the newest phri/arm/status
  bool following = true;  // the arm followed its task (no yield to an obstacle, no rejected input)
  double platform_scale = 1;  // the least share of the platform's motion the arm could cancel since its last status
  double age_s = 0;
  bool beyond_reach = false;  // the person led the hand beyond the arm's reach since its last status
  double led_speed_mm_s = 0;  // the hand's commanded linear speed (NaN: not in hand-velocity mode)
};

struct PlatformVelocity {  // platform frame
  double vx_mm_s = 0, vy_mm_s = 0, wz_rad_s = 0;
};

struct Rejection {
  const char* field = nullptr;  // nullptr: nothing rejected this tick
  const char* why = nullptr;
};

class BaseInputGate {
 public:
  static constexpr std::size_t kMaxRanges = 4096;

  BaseInputGate(const kin::ChainModel& model, const BaseProcessParams& params);

  // nullptr: none received yet.
  const ArmPoints& arm(const JointPositions* js);
  // Then the arm controller's status: the points say the arm does not follow when the status is
  // missing, older than arm_status_timeout_s, or says so. The speed the person leads the hand at
  // (ArmPoints::led_speed_mm_s, for VesParams::person_stop): NaN while no status was received or
  // the arm is not in hand-velocity mode; 0 when the status is old or the value infinite; else the
  // status's.
  const ArmPoints& armStatus(const ArmStatusSample* s);
  const Ranges& scan(const ScanSample* s);
  // Odometry, each new sample kept; the platform's velocity from the last two, or none when they
  // are missing, the newest is older than max_age_s (received or written: after a stall, a sample
  // queued meanwhile holds the velocity from before the drives braked), they lie more than max_span_s apart (a
  // velocity averaged over a stall says nothing about now) or are not finite.
  void odometry(const OdometrySample& s);
  bool measuredVelocity(double max_age_s, double max_span_s, PlatformVelocity& out) const;
  // What the last arm() or scan() call rejected.
  const Rejection& rejection() const { return rejection_; }

 private:
  const kin::ChainModel& model_;
  const BaseProcessParams& params_;
  kin::ChainData data_;
  kin::JointVector q_;
  ArmPoints points_;
  Ranges ranges_;
  std::vector<float> ranges_mm_;
  std::uint64_t rejected_sequence_ = ~std::uint64_t{0};
  struct Pose {
    double t = 0, x = 0, y = 0, yaw = 0, received_age = 0, written_age = 0;
    std::uint64_t sequence = 0;
    bool valid = false;
  };
  Pose odom_[2];  // [0] the newest
  Rejection rejection_;
};

}  // namespace phri::base
