// Base control (chapter 6): the Virtual Elastic System between the arm and the platform, the
// dynamical-systems obstacle avoidance from range readings, and the decoupling twist for the arm.
// Frame {0} is the arm base on the platform: x forward, z up, the shoulder at y = -L_SB (right
// side); the platform turns about z through its origin. Units: mm, rad, s.
#pragma once

#include "phri/base_control/scan.hpp"
#include "phri/base_control/scan_memory.hpp"
#include "phri/base_control/scan_motion.hpp"
#include "phri/base_control/ves_params.hpp"
#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

#include <array>
#include <limits>
#include <vector>

namespace phri::base {

using kin::Vec3;

// What the person is told (the supervisor speaks it): Eq 6.27-6.28's move right / left, and slow
// down whenever phi1 or L2 is past its limit otherwise, or the person out-walks the arm's reach
// (VesParams::outwalked) (the robot cannot follow: a person who
// turns or walks faster than the platform must hear it, not find out).
enum class Advice { None, MoveRight, MoveLeft, SlowDown };
const char* toString(Advice a);

// Bits of VesState::near_limits (as in base.idl).
enum : std::uint32_t { kPhi1Low = 0x1, kPhi1High = 0x2, kL2Low = 0x4, kL2High = 0x8, kPhi3Low = 0x10, kPhi3High = 0x20 };

struct ArmPoints {  // in frame {0}
  Vec3 elbow = Vec3::Zero(), wrist = Vec3::Zero(), hand = Vec3::Zero();
  // Whether the arm follows its hand task (false: it had to yield it, to its reach or an obstacle,
  // or it rejected its input). The VES springs assume the hand holds its place in the world while
  // the platform moves; an arm that cannot hold it is dragged along, and the springs would drive on.
  bool following = true;
  // How much of the platform's motion the arm could cancel in its last steps, 0..1
  // (ArmCommand::platform_scale, phri/arm/status platform_scale): below 1 the platform drags the
  // hand off its commanded velocity, and the VES slows down by as much.
  double platform_scale = 1;
  // Whether someone holds the hand. A platform nobody holds stops: it does not drive on to relax
  // its springs after the person lets go (VesParams::stop_when_not_led).
  bool led = true;
  // The speed the person commands the hand at (the admittance's output, linear part, mm/s; live:
  // phri/force/twist). NaN: not known, so no stop is detected (VesParams::person_stop).
  double led_speed_mm_s = std::numeric_limits<double>::quiet_NaN();
  // The person leads the hand beyond the arm's reach (ArmCommand::beyond_reach; live: phri/arm/status):
  // held for VesParams::outwalked.after_s, the person is told to slow down and the platform goes at
  // its top speed.
  bool beyond_reach = false;
};

struct VesState {
  double phi1 = 0, phi1_rate = 0, phi1_steady = 0;
  double l2 = 0, l2_rate = 0, l2_steady = 0;
  double phi3 = 0, phi3_rate = 0, phi3_steady = 0;
  double m1 = 0, f2 = 0, f_lateral = 0;
  double f_way = 0;  // the repulsion against the way to the hand (Repulsion::f_way)
  std::uint32_t near_limits = 0;
  Advice advice = Advice::None;
  bool scan_stale = true;
  int invalid_ranges = 0;  // NaN or non-positive readings in the last scan (ignored)
  double free_ahead_mm = 0;  // corridor distance the guard allowed for
  bool guard_limited = false;  // the hard stage cut the VES's speed this step
  int moving_points = 0;       // laser points moving in the last scan (ScanMotion)
  bool held_for_arm = false;   // the arm did not follow: the platform decelerates to rest
  bool not_led = false;        // nobody leads the hand: the platform decelerates to rest
  bool person_stopped = false; // the person walked, then stood still: the platform decelerates to rest
  // A pull at walk speed as long as a walk, the hand held in place in the world (no walk yet):
  // the time and the hand's world motion so far (PersonStopParams).
  bool pull_in_place = false;
  double pull_s = 0, pull_moved_mm = 0;
  bool outwalked = false;      // the person out-walks the robot (OutwalkedParams): slow-down advice, top speed
  bool past_limits = false;    // phi1 or L2 outside its limits: the hand's admittance stiffens
  double follow_scale = 1;     // the VES's speeds were multiplied by this (ArmPoints::platform_scale, filtered)
};

struct BaseCommand {
  double vx_mm_s = 0, vy_mm_s = 0, wz_rad_s = 0;  // platform frame
  Eigen::Matrix<double, 6, 1> decoupling = Eigen::Matrix<double, 6, 1>::Zero();  // Eq 6.21, frame {0}
  bool stopped = false;  // stale scan or bad input: braking to rest
};

// Pure functions of the arm configuration (Eq 6.5-6.6, 6.13, 6.34).
double phi1Of(const ArmPoints& p, double shoulder_base_mm);
double l2Of(const ArmPoints& p, double shoulder_base_mm);
double phi3Of(const ArmPoints& p);

// Repulsion of one scan: M1, F2 (Eq 6.22-6.26) and the lateral force of Eq 6.29, from the virtual
// sensors (each the nearest valid reading of its sector, seen from the platform centre).
// f_way (phri's, not the thesis's): the same pushes as F2 projected on the direction way_rad (platform
// frame) instead of the heading; the VES passes the hand's direction from the platform centre. F2
// misses a way blocked beside or behind the platform (facing away from the obstacle that stops it),
// f_way does not (the speech rules' "pull hard", "still blocked" and "proceed"). 0 when way_rad is
// not finite.
struct Repulsion {
  double m1 = 0, f2 = 0, fy = 0, f_way = 0;
  int invalid = 0;
};
Repulsion repulsion(const DsParams& p, double shoulder_base_mm, const Ranges& scan, const BeamTable* beams = nullptr,
                    double way_rad = std::numeric_limits<double>::quiet_NaN());

// Free travel (mm) of a disc of `radius` along the unit direction (dx, dy) of the platform frame
// before it touches a scan point ahead of its centre; +inf when none lies in that corridor. A point
// the motion passes beside at `pass` mm or more from the centre does not count.
double freeTravel(const Ranges& scan, double radius, double pass, double dx, double dy, const BeamTable* beams = nullptr);

class VesController {
 public:
  explicit VesController(const VesParams& p);
  // One step: the arm's key points (frame {0}), the scan, dt.
  const BaseCommand& step(const ArmPoints& arm, const Ranges& scan, double dt);
  const VesState& state() const { return state_; }
  const BaseCommand& command() const { return cmd_; }  // the last one (step or brakeStep)
  void reset();
  // After a disruption (this controller stalled past its command deadline) the drives have braked:
  // the next step's acceleration limit counts from the platform's measured velocity (platform
  // frame), not from the last command, so the platform ramps back instead of jumping.
  void resumeFrom(double vx_mm_s, double vy_mm_s, double wz_rad_s);
  // The final stop (SIGTERM, an exception): the last command scaled down at the acceleration
  // limits, its curvature kept (a differential drive brakes on its arc), the decoupling twist with
  // it (Eq 6.21 is linear in the platform's twist). Zero within |v| / a_max; a zero command at once
  // would exceed the drives' acceleration.
  const BaseCommand& brakeStep(double dt);

 private:
  bool personStopped(const ArmPoints& arm, double dt);  // PersonStopParams, updated once per step
  struct Spring {
    double rate = 0;  // the VES state's derivative (integrated)
  };

  VesParams p_;
  VesState state_;
  BaseCommand cmd_;
  Spring s1_, s2_, s3_;
  double follow_ = 1;  // drops with the arm's task scale at once, recovers at VesParams::follow_recovery_1_s
  BeamTable beams_;
  ScanMotion motion_;
  ScanMemory memory_;
  DeadReckoning odo_;
  double clock_s_ = 0;            // the sum of the steps' dt
  double moving_seen_s_ = -1e9;   // when moving points were last seen
  bool walked_ = false;           // the person walked since they took the hand (PersonStopParams)
  bool stood_ = false;            // and stands now
  double beyond_for_s_ = 0;       // how long the arm has reported the hand beyond its reach
  double outwalked_until_s_ = -1; // VesState::outwalked holds until then (OutwalkedParams::hold_s)
  double walking_for_s_ = 0;      // how long the hand has been commanded at walk_speed_mm_s or faster
  double walk_from_x_mm_ = 0, walk_from_y_mm_ = 0;  // the hand in the world when that began (odo_)
  double still_for_s_ = 0;        // how long the hand has been commanded slower than still_speed_mm_s
  bool was_led_ = true;
  std::uint64_t last_scan_ = 0;   // the sequence of the last scan given to motion_
};

}  // namespace phri::base
