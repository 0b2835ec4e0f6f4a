// The pan-tilt neck as the simulator's device (chapter 2): each joint follows its commanded angle
// as fast as its speed and acceleration limits allow, stopping at its range; a command outside the
// range is clamped (and counted), a non-finite one ignored (the joint brakes to rest). Pure:
// phri-sim puts it on phri/perception/neck_command and neck_state.
#pragma once

#include "phri/core/config.hpp"

#include <cstdint>

namespace phri::sim {

struct NeckSimParams {
  double pan_min_deg = -150, pan_max_deg = 150;   // as perception's neck (config/perception)
  double tilt_min_deg = -30, tilt_max_deg = 60;
  double max_speed_deg_s = 120;                   // each joint; phri-perception's look_at asks for 90
  double max_accel_deg_s2 = 600;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

struct NeckJointState {
  double angle_rad = 0, speed_rad_s = 0;
};

struct NeckSimState {
  NeckJointState pan, tilt;
  std::uint32_t clamped_commands = 0;    // commands outside the range, clamped to it
  std::uint32_t ignored_commands = 0;    // non-finite commands, ignored
};

// One joint toward `goal_rad` over dt: the speed that still stops at the goal with the
// acceleration limit, capped at max_speed, reached at most at max_accel (no overshoot).
NeckJointState stepNeckJoint(const NeckJointState& s, double goal_rad, double max_speed_rad_s, double max_accel_rad_s2,
                             double dt);

class NeckSim {
 public:
  explicit NeckSim(const NeckSimParams& p);
  // At rest at these angles (clamped to the range).
  void reset(double pan_rad, double tilt_rad);
  // The newest command; kept until the next one.
  void command(double pan_rad, double tilt_rad);
  void step(double dt);
  const NeckSimState& state() const { return s_; }

 private:
  NeckSimParams p_;
  double pan_lo_, pan_hi_, tilt_lo_, tilt_hi_;  // the range in rad
  double goal_pan_ = 0, goal_tilt_ = 0;
  NeckSimState s_;
};

}  // namespace phri::sim
