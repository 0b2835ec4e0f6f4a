// The arm controller's parameters (chapter 4, Table C.1) and its task vocabulary: plain aggregates
// read from YAML. No algorithm here, so scenario files and processes can read them without linking
// the controller.
#pragma once

#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

#include <array>
#include <cstdint>

namespace phri::arm {

using kin::JointVector;
using kin::Vec3;
using Twist = Eigen::Matrix<double, 6, 1>;  // [vx vy vz (mm/s), wx wy wz (rad/s)], arm base frame

constexpr int kMaxObstacles = 128;

enum class Mode : std::uint8_t { Hold, HandVelocity, TargetTracking, JointMove };
const char* toString(Mode m);
constexpr auto enumNames(Mode) {  // the names scenario files use
  return std::array{config::EnumName<Mode>{"hold", Mode::Hold}, config::EnumName<Mode>{"hand_velocity", Mode::HandVelocity},
                    config::EnumName<Mode>{"target_tracking", Mode::TargetTracking},
                    config::EnumName<Mode>{"joint_move", Mode::JointMove}};
}

struct JointLimitParams {  // Eq 4.2-4.8, Table C.1
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;
  double k_j1 = 0.4, k_j2 = 0.05;
  double k_j3_rad_s = 0.3;  // the largest nullspace speed it adds (errata: Eq 4.7 tends to K_j3)
  double k_j4 = 0.2;
};

struct SingularityParams {  // Eq 4.3, 4.9-4.12
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;
  double k_s1_rad_s = 0.3;  // errata: a speed like K_j3 (Table C.1's 1e-5 is negligible with mm)
  double k_s2 = 0.2;        // on the gradient of log(mu), 1/rad (unit-free; see docs/thesis-notes.md)
};

struct ObstacleParams {  // Eq 4.13-4.32
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;
  double k_off_mm = 200;     // safe distance (Table C.1: 70; re-tuned, see docs/thesis-notes.md)
  double k_r1 = 2, k_r2_mm = 6;
  double k_o3_rad_s = 0.3;   // scaling like Eq 4.7, per segment
  double k_o4 = 0.001;       // saturates early: the obstacle gradients are small (1/mm^2 scale)
  bool segment_se = true, segment_ew = true, segment_wh = true, point_e = true, point_w = true;
};

struct ObstacleFilterParams {  // Eq 4.34-4.37
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;
  double k_f1_s = 3.0, k_f2 = 0.1;
};

struct HardLimitParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;  // off only in offline baseline scenarios (the process refuses it)
};

struct TaskParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  double target_gain_1_s = 1.0;            // target tracking: v = gain * (target - hand), saturated
  double target_max_speed_mm_s = 100;
  double joint_move_gain_1_s = 1.0;        // joint move: qdot = gain * (target - q), saturated
  double joint_move_speed_fraction = 0.5;  // of each joint's velocity limit
  // Closed-loop correction toward the integral of the commanded twist (CLIK): recovers the drift of
  // explicit integration and of steps where the hard stage had to scale the task. 0 = the thesis's open loop.
  double tracking_gain_1_s = 5.0;
  double hand_max_speed_mm_s = 500;        // incoming twists above this are rejected as absurd
  double hand_max_rate_rad_s = 3;
};

struct ControllerParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  JointLimitParams joint_limits;
  SingularityParams singularity;
  ObstacleParams obstacles;
  ObstacleFilterParams obstacle_filter;
  HardLimitParams hard_limits;
  TaskParams task;
  bool damped_pseudo_inverse = true;  // false: the thesis's plain Moore-Penrose (baselines)
  double epsilon = 1e-3;              // Eq 4.7, 4.11
};

}  // namespace phri::arm
