// The joint transportation task (§6.5, Fig 6.17) as a state machine over what the supervisor hears:
// the hand (phri/arm/status), the tracked handle, the gripper's state and the force sensor's bias.
// Each step says the arm's mode (once per change), its target in target tracking, the gripper's
// command and a bias re-zeroing (once). Pure: the supervisor process puts it on the topics. Arm
// base frame, mm, s.
//
// lead     the person leads the robot by its hand (hand velocity; the platform follows through the
//          VES); the hand lowered arrive_drop_mm below the highest it was on this walk for
//          arrive_hold_s, the arm following its task all along (a hand that dips as the arm yields
//          to an obstacle or cannot follow is no signal): the person says "here" (Fig 6.17-J). The arm holds the hand where it is;
// look     the handle seen (fresh) for look_s and within reach_mm of the hand; its position is then
//          the mean of what was seen over look_s, kept from here on: the object rests until
//          grasped, and the hand coming to it hides it from the cameras (look, then reach);
// open     the hand opens; approach: the hand within tolerance_mm of the handle for confirm_s
//          (not by approach_timeout_s: fail, the handle out of the arm's reach);
// close    the fingers stall on the handle (the grasp); they close on nothing or time out: fail;
// zero     the object weighs on the wrist sensor: its bias is re-zeroed so the load does not read
//          as a pull (the force sensing's status says when);
// lift     toward the grasp point + lift_mm, up within goal_tolerance_mm of it;
// settle   the bias re-zeroed again at the lifted pose (the hand turned a little while lifting, and
//          the load's weight reads differently in the sensor's frame: live a 2 N residual moved the
//          free hand 30 mm before the person took the load); then carry: hand velocity again, the
//          person leads with the object (Fig 6.17-M..U);
// carry    the speech rules speak once the hand is carry_led_mm from where the carry began (the
//          VES's spring is still stretched by the robot's reach until the person moves the load);
//          the hand lowered release_drop_mm below the highest it was while carrying, for
//          release_hold_s (and at least min_carry_s into the carry): the person put the load down;
// release  the arm holds, the hand opens; the fingers open: the bias is re-zeroed (the hand is
//          empty again); done.
// Fails when the object is unseen or out of reach after arriving, slips while carried, the hand's
// or the gripper's state is missing, or the task takes longer than timeout_s. A failure holds the
// arm and stops the fingers where they are (a held object stays held).
#pragma once

#include "phri/supervisor/track_grasp_drop.hpp"  // Point3, GripperOrder

#include <map>
#include <optional>
#include <string>

namespace phri::supervisor {

struct JointTransportationParams {
  double arrive_drop_mm = 100;
  double arrive_hold_s = 0.5;
  double look_s = 0.5;
  double reach_mm = 700;
  double tolerance_mm = 20;
  double confirm_s = 0.2;
  double close_timeout_s = 2.5;
  double approach_timeout_s = 15;  // the hand not within tolerance_mm of the handle by then: out of reach
  double zero_timeout_s = 3;
  double lift_mm = 100;
  double goal_tolerance_mm = 15;
  double release_drop_mm = 100;
  double release_hold_s = 0.5;
  double min_carry_s = 2;
  double carry_led_mm = 30;  // the hand this far from where the carry began: the person has taken the load
  double lost_timeout_s = 1.0;
  double timeout_s = 600;
};

// From a task request's parameters as TaskManager checked them (every one present, in range).
JointTransportationParams transportParams(const std::map<std::string, double>& parameters);

enum class TransportStep { Lead, Look, Open, Approach, Close, Zero, Lift, Settle, Carry, Release, Done, Failed };
const char* toString(TransportStep s);

enum class ArmOrder { None, Hold, HandVelocity, TargetTracking };

struct TransportInput {
  double t_s = 0;
  bool hand_valid = false;
  Point3 hand_mm{};
  bool following = true;     // the arm follows its task (not yielding to an obstacle, not infeasible)
  bool object_seen = false;
  Point3 handle_mm{};
  bool gripper_valid = false;
  bool grasped = false;
  bool fingers_open = false;
  bool fingers_moving = false;
  bool bias_valid = false;   // phri/force/status fresh
  double bias_age_s = 1e9;   // since the bias was last re-zeroed
};

struct TransportOutput {
  ArmOrder mode = ArmOrder::None;     // a mode request this step (TargetTracking starts at target_mm)
  std::optional<Point3> target_mm;    // target tracking: where the hand goes
  GripperOrder gripper = GripperOrder::None;
  bool zero_bias = false;             // request a bias re-zeroing this step
  TransportStep step = TransportStep::Lead;
  bool step_changed = false;
  std::string detail;
  double grasp_error_mm = -1;
};

class JointTransportation {
 public:
  explicit JointTransportation(const JointTransportationParams& p) : p_(p) {}
  // The first output: hand velocity (the person leads).
  const TransportOutput& start(double t_s);
  const TransportOutput& step(const TransportInput& in);
  TransportStep current() const { return out_.step; }
  // The person leads (lead, carry): the speech rules of §6.5 speak to them. From the arrival until
  // the person has moved the load carry_led_mm the robot's own reach sets the VES (an arm stretched
  // to the handle is no pull) and they are mute.
  bool personLeads() const { return out_.step == TransportStep::Lead || (out_.step == TransportStep::Carry && carry_led_); }

 private:
  void go(TransportStep s, double t, std::string detail = "");
  void fail(double t, std::string why);
  bool lowered(const TransportInput& in, double drop_mm, double hold_s);
  void askZero(double t);
  bool zeroed(const TransportInput& in);

  JointTransportationParams p_;
  TransportOutput out_;
  double started_s_ = 0, step_since_s_ = 0, within_since_s_ = -1, last_seen_s_ = -1e9, zero_asked_s_ = -1;
  double highest_z_ = -1e18;
  bool have_object_ = false;
  Point3 handle_{}, hold_{}, grasp_point_{};
  bool close_yielded_ = false;  // the arm did not follow its task while the fingers closed
  bool carry_led_ = false;  // the hand moved carry_led_mm from hold_ in the carry
  Point3 look_sum_{};  // the handle's positions seen while looking, summed (look_n_ of them)
  int look_n_ = 0;
};

}  // namespace phri::supervisor
