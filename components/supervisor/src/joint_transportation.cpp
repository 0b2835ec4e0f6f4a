#include "phri/supervisor/joint_transportation.hpp"

#include "phri/core/config.hpp"

#include <cmath>
#include <cstdio>

namespace phri::supervisor {

JointTransportationParams transportParams(const std::map<std::string, double>& q) {
  JointTransportationParams p;
  p.arrive_drop_mm = q.at("arrive_drop_mm"), p.arrive_hold_s = q.at("arrive_hold_s"), p.reach_mm = q.at("reach_mm");
  p.tolerance_mm = q.at("tolerance_mm"), p.lift_mm = q.at("lift_mm");
  p.release_drop_mm = q.at("release_drop_mm"), p.release_hold_s = q.at("release_hold_s");
  p.min_carry_s = q.at("min_carry_s"), p.timeout_s = q.at("timeout_s");
  return p;
}

const char* toString(TransportStep s) {
  switch (s) {
    case TransportStep::Lead: return "lead";
    case TransportStep::Look: return "look";
    case TransportStep::Open: return "open";
    case TransportStep::Approach: return "approach";
    case TransportStep::Close: return "close";
    case TransportStep::Zero: return "zero";
    case TransportStep::Lift: return "lift";
    case TransportStep::Settle: return "settle";
    case TransportStep::Carry: return "carry";
    case TransportStep::Release: return "release";
    case TransportStep::Done: return "done";
    case TransportStep::Failed: return "failed";
  }
  return "?";
}

const TransportOutput& JointTransportation::start(double t_s) {
  out_ = {};
  started_s_ = t_s;
  have_object_ = false;
  highest_z_ = -1e18;
  zero_asked_s_ = -1;
  carry_led_ = false;
  go(TransportStep::Lead, t_s);
  out_.mode = ArmOrder::HandVelocity;
  return out_;
}

void JointTransportation::go(TransportStep s, double t, std::string detail) {
  out_.step = s;
  out_.step_changed = true;
  out_.detail = std::move(detail);
  step_since_s_ = t;
  within_since_s_ = -1;
}

void JointTransportation::fail(double t, std::string why) {
  go(TransportStep::Failed, t, std::move(why));
  out_.target_mm.reset();
  out_.mode = ArmOrder::Hold;
  out_.gripper = GripperOrder::Stop;
}

void JointTransportation::askZero(double t) {
  out_.zero_bias = true;
  zero_asked_s_ = t;
}

// After askZero: true once force sensing reports a bias newer than the request; fails past
// zero_timeout_s.
bool JointTransportation::zeroed(const TransportInput& in) {
  if (in.bias_valid && in.bias_age_s < in.t_s - zero_asked_s_) return true;
  if (in.t_s - zero_asked_s_ > p_.zero_timeout_s)
    fail(in.t_s, "the force sensor's bias was not re-zeroed within " + std::to_string(static_cast<int>(p_.zero_timeout_s)) +
                     " s (phri/force/status)");
  return false;
}

// The hand drop_mm below the highest it was in this step, for hold_s.
bool JointTransportation::lowered(const TransportInput& in, double drop_mm, double hold_s) {
  highest_z_ = std::max(highest_z_, in.hand_mm[2]);
  if (!in.following || in.hand_mm[2] > highest_z_ - drop_mm) {
    within_since_s_ = -1;
    return false;
  }
  if (within_since_s_ < 0) within_since_s_ = in.t_s;
  return in.t_s - within_since_s_ >= hold_s;
}

const TransportOutput& JointTransportation::step(const TransportInput& in) {
  out_.mode = ArmOrder::None;  // orders are given once, in the step that changes
  out_.gripper = GripperOrder::None;
  out_.zero_bias = false;
  out_.step_changed = false;
  if (out_.step == TransportStep::Done || out_.step == TransportStep::Failed) return out_;
  const double t = in.t_s;
  if (t - started_s_ > p_.timeout_s) {
    fail(t, "timed out after " + std::to_string(static_cast<int>(p_.timeout_s)) + " s in step " + toString(out_.step));
    return out_;
  }
  if (!in.hand_valid) {
    fail(t, kHandStateMissing);
    return out_;
  }
  if (!in.gripper_valid) {
    fail(t, kGripperStateMissing);
    return out_;
  }
  // What perception sees counts until the look ends; from then on the handle is where it was seen
  // (it rests until grasped; the hand reaching for it hides it, and a partly hidden handle's
  // centre moves away from the hand: chased, it was never within tolerance, live).
  const bool seeing = out_.step == TransportStep::Lead || out_.step == TransportStep::Look;
  if (in.object_seen && seeing) handle_ = in.handle_mm, have_object_ = true, last_seen_s_ = t;
  const bool holding = out_.step == TransportStep::Zero || out_.step == TransportStep::Lift || out_.step == TransportStep::Settle ||
                       out_.step == TransportStep::Carry;
  if (holding && !in.grasped) {
    fail(t, std::string("the object slipped from the hand during ") + toString(out_.step));
    return out_;
  }
  switch (out_.step) {
    case TransportStep::Lead:
      if (lowered(in, p_.arrive_drop_mm, p_.arrive_hold_s)) {
        hold_ = in.hand_mm;
        go(TransportStep::Look, t, "the person lowered the hand " + formatMm(highest_z_ - in.hand_mm[2]) + ": arrived");
        out_.mode = ArmOrder::TargetTracking;  // the hand stays where the person left it
        out_.target_mm = hold_;
      }
      break;
    case TransportStep::Look:
      out_.target_mm = hold_;
      if (!in.object_seen) {
        within_since_s_ = -1, look_sum_ = {}, look_n_ = 0;
      } else if (distance(in.hand_mm, handle_) > p_.reach_mm) {
        fail(t, "the handle is " + formatMm(distance(in.hand_mm, handle_)) + " from the hand, out of reach (reach_mm " + formatMm(p_.reach_mm) + ")");
        return out_;
      } else {
        if (within_since_s_ < 0) within_since_s_ = t, look_sum_ = {}, look_n_ = 0;
        for (int i = 0; i < 3; ++i) look_sum_[static_cast<std::size_t>(i)] += in.handle_mm[static_cast<std::size_t>(i)];
        ++look_n_;
        if (t - within_since_s_ >= p_.look_s) {
          for (int i = 0; i < 3; ++i) handle_[static_cast<std::size_t>(i)] = look_sum_[static_cast<std::size_t>(i)] / look_n_;
          char at[96];
          std::snprintf(at, sizeof at, "the handle at (%.0f, %.0f, %.0f) mm, the mean of %d sightings", handle_[0], handle_[1], handle_[2], look_n_);
          go(TransportStep::Open, t, at);
          out_.gripper = GripperOrder::Open;
        }
      }
      if (out_.step == TransportStep::Look && t - step_since_s_ > p_.lost_timeout_s + p_.look_s + 2) {
        fail(t, "no handle seen after arriving (phri/perception/tracked_object)");
        return out_;
      }
      break;
    case TransportStep::Open:
      out_.target_mm = hold_;
      if (in.fingers_open && !in.fingers_moving) go(TransportStep::Approach, t);
      break;
    case TransportStep::Approach: {
      out_.target_mm = handle_;
      const double e = distance(in.hand_mm, handle_);
      if (e <= p_.tolerance_mm) {
        if (within_since_s_ < 0) within_since_s_ = t;
        if (t - within_since_s_ >= p_.confirm_s) {
          go(TransportStep::Close, t);
          out_.gripper = GripperOrder::Close;
          out_.grasp_error_mm = e;
          close_yielded_ = false;
        }
      } else {
        within_since_s_ = -1;
      }
      // The arm stretched as far as it goes short of the handle (a person who stood too far from
      // the object left it there, offline): no waiting for the task's timeout in silence.
      if (out_.step == TransportStep::Approach && t - step_since_s_ > p_.approach_timeout_s) {
        fail(t, "the hand did not reach the handle within " + config::formatNumber(p_.approach_timeout_s) + " s: it stays " + formatMm(e) +
                    " from it (tolerance " + formatMm(p_.tolerance_mm) + "), out of the arm's reach");
        return out_;
      }
      break;
    }
    case TransportStep::Close:
      out_.target_mm = handle_;
      close_yielded_ = close_yielded_ || !in.following;
      if (in.grasped) {
        grasp_point_ = in.hand_mm;
        go(TransportStep::Zero, t, "grasped; the hand was " + formatMm(out_.grasp_error_mm) + " from the handle when it closed");
        out_.target_mm = grasp_point_;
        askZero(t);
      } else if ((!in.fingers_moving && t - step_since_s_ > 0.2) || t - step_since_s_ > p_.close_timeout_s) {
        // Where the hand was, so that a hand the arm let drift off (offline: at its reach, yielding its
        // task while the fingers closed) is told from a handle that was not where it was seen.
        fail(t, "no grasp: the fingers closed on nothing; the hand was " + formatMm(out_.grasp_error_mm) +
                    " from the handle when they began and " + formatMm(distance(in.hand_mm, handle_)) + " when they stopped" +
                    (close_yielded_ ? ", the arm not following its task meanwhile" : ""));
        return out_;
      }
      break;
    case TransportStep::Zero:
      out_.target_mm = grasp_point_;
      if (zeroed(in)) {
        go(TransportStep::Lift, t, "the load's weight taken as the sensor's bias");
        out_.target_mm = Point3{grasp_point_[0], grasp_point_[1], grasp_point_[2] + p_.lift_mm};
      }
      break;
    case TransportStep::Lift: {
      const Point3 up{grasp_point_[0], grasp_point_[1], grasp_point_[2] + p_.lift_mm};
      out_.target_mm = up;
      // Up is what counts: the load's weight re-zeroed in the sensor's frame leaves a residual as the
      // hand turns a little, which the admittance adds to the tracking (live: 15-20 mm aside).
      if (in.hand_mm[2] >= up[2] - p_.goal_tolerance_mm) {
        go(TransportStep::Settle, t);
        hold_ = in.hand_mm;
        out_.target_mm = hold_;
        askZero(t);
      }
      break;
    }
    case TransportStep::Settle:
      out_.target_mm = hold_;
      if (zeroed(in)) {
        go(TransportStep::Carry, t, "the bias re-zeroed at the lifted pose");
        out_.target_mm.reset();
        out_.mode = ArmOrder::HandVelocity;
        highest_z_ = in.hand_mm[2];
      }
      break;
    case TransportStep::Carry: {
      if (!carry_led_ && distance(in.hand_mm, hold_) >= p_.carry_led_mm) carry_led_ = true;
      const bool low = lowered(in, p_.release_drop_mm, p_.release_hold_s);
      if (low && t - step_since_s_ >= p_.min_carry_s) {
        go(TransportStep::Release, t, "the person lowered the load " + formatMm(highest_z_ - in.hand_mm[2]));
        out_.mode = ArmOrder::Hold;
        out_.gripper = GripperOrder::Open;
      }
      break;
    }
    case TransportStep::Release:
      if (!in.grasped && in.fingers_open && !in.fingers_moving) {
        go(TransportStep::Done, t, "released");
        askZero(t);  // the hand is empty: the load's bias goes
      }
      break;
    case TransportStep::Done:
    case TransportStep::Failed: break;
  }
  return out_;
}

}  // namespace phri::supervisor
