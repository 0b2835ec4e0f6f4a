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
  // Weight of the plain centring term of Eq 4.6 (the "1 +"): 1 is the thesis, which centres every
  // joint at the same speed cap even mid-range; 0 leaves only the term that grows near the limits,
  // so mid-range joints are free for the task and obstacle avoidance.
  double mid_range_weight = 0;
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
  // Above joint-limit and singularity avoidance: their parts that oppose the obstacles' combined
  // motion are removed. false: all behaviours summed with equal caps (the thesis).
  bool priority = true;
  // The thesis's definitions as options (docs/thesis-notes.md): the distance to the infinite line
  // through each part (Eq 4.19-4.22 as printed) instead of to the part itself, and Eq 4.32 as
  // printed, K_r1 / (1 + exp((K_off + d - R) / K_r2)), instead of Fig 4.7's reading.
  bool infinite_line = false;
  bool printed_eq_4_32 = false;
};

// Clearance as a hard constraint (a velocity damper, after the task and the soft behaviours): for
// each link segment and each of its nearest obstacles, the surface gap g may shrink at most at
// approach_speed_mm_s (g - safety_margin_mm) / (influence_mm - safety_margin_mm); below the margin
// the segment must move away. Met in the task's nullspace when it can be; otherwise the task
// components that reduce clearance yield; otherwise the arm moves away as fast as its limits allow.
struct ClearanceParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = true;
  double link_radius_mm = 40;       // links as capsules around the S-E, E-W, W-H segments
  double safety_margin_mm = 20;     // surface gap to keep (covers the filtered points. noise)
  double influence_mm = 150;        // gaps above this are not constrained
  double approach_speed_mm_s = 400; // how fast a gap may shrink at the influence distance
  int obstacles_per_segment = 3;    // nearest obstacles constrained per segment, [1, 4]
  // The constrained points are tracked (matched to the last step's points of the same segment within
  // 60 mm) by an alpha-beta filter with alpha = dt / (filter_time_s + dt), beta = alpha^2 / (2 - alpha):
  // seen with +-20 mm of noise, a raw point would ask the arm for jumps no acceleration limit allows,
  // and the estimated approach speed of a moving obstacle tightens its row. 0: raw points, static.
  double filter_time_s = 0.15;
};

// The arm's reach as a hard constraint in the same stage: the shoulder-wrist distance L2 may grow at
// most at gain_1_s (L2_max - L2) within influence_mm of L2_max = max_fraction (|SE| + |EW|). A
// stretched arm is singular: the damped pseudo-inverse can then move the hand neither out nor back
// in, and a platform driving toward the hand drags it along. Near the limit the hand lags instead.
// Off by default (a fixed arm may use its whole workspace); a mobile scenario turns it on at the
// VES's L2 max (the mobile runner and phri run do), as should an arm on a platform.
struct ReachParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool enabled = false;
  double max_fraction = 0.91;  // of the full stretch (LWA: 765 mm -> 696 mm)
  double influence_mm = 60;
  // A hand commanded over the floor faster than this at the limit is led beyond the reach
  // (ArmCommand::beyond_reach: the person out-walks the arm); slower is the admittance settling.
  double beyond_speed_mm_s = 20;
  double gain_1_s = 5;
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
  // The position limits it brakes to lie this far inside the model's (the drives' own limits): the
  // braking bound arrives at its limit exactly, and live a command's latency let q2 of Fig 6.13
  // reach the drive's limit (a position fault in phri-sim).
  double position_margin_rad = 0.005;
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
  // Anti-windup: the reference stays within this of the hand. A hand that cannot follow for
  // seconds (the task yielding to clearance, at its reach) otherwise left the reference metres
  // away, and the hand flew to it once the person let go (1.2 m up, mobile_fig6_14 at 90 mm/s).
  double tracking_max_error_mm = 20.0;
  double tracking_max_error_rad = 0.1;
  // The hand twist the controller follows (task + force - platform share) is saturated to these
  // norms, direction kept: a person walking faster than the arm can follow makes the hand lag,
  // never freezes it.
  double hand_max_speed_mm_s = 500;
  double hand_max_rate_rad_s = 3;
  // Incoming twists beyond these are physically impossible and rejected (the arm brakes).
  double absurd_speed_mm_s = 5000;
  double absurd_rate_rad_s = 30;
};

struct ControllerParams {
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  JointLimitParams joint_limits;
  SingularityParams singularity;
  ObstacleParams obstacles;
  ObstacleFilterParams obstacle_filter;
  ClearanceParams clearance;
  ReachParams reach;
  HardLimitParams hard_limits;
  TaskParams task;
  bool damped_pseudo_inverse = true;  // false: the thesis's plain Moore-Penrose (baselines)
  double epsilon = 1e-3;              // Eq 4.7, 4.11
};

}  // namespace phri::arm
