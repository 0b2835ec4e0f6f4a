#include "phri/supervisor/track_grasp_drop.hpp"

#include <cmath>
#include <cstdio>

namespace phri::supervisor {
double distance(const Point3& a, const Point3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
std::string formatMm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f mm", v);
  return b;
}

namespace {
Point3 up(const Point3& p, double mm) { return {p[0], p[1], p[2] + mm}; }
}  // namespace

const char* toString(GraspStep s) {
  switch (s) {
    case GraspStep::Open: return "open";
    case GraspStep::Approach: return "approach";
    case GraspStep::Close: return "close";
    case GraspStep::Lift: return "lift";
    case GraspStep::Carry: return "carry";
    case GraspStep::Lower: return "lower";
    case GraspStep::Release: return "release";
    case GraspStep::Retreat: return "retreat";
    case GraspStep::Done: return "done";
    case GraspStep::Failed: return "failed";
  }
  return "?";
}

const GraspOutput& TrackGraspDrop::start(double t_s) {
  out_ = {};
  started_s_ = t_s;
  attempt_ = 1;
  have_object_ = false;
  within_since_s_ = -1;
  last_seen_s_ = t_s;
  go(GraspStep::Open, t_s);
  out_.gripper = GripperOrder::Open;
  return out_;
}

void TrackGraspDrop::go(GraspStep s, double t, std::string detail) {
  out_.step = s;
  out_.step_changed = true;
  out_.detail = std::move(detail);
  step_since_s_ = t;
  within_since_s_ = -1;
}

void TrackGraspDrop::fail(double t, std::string why) {
  go(GraspStep::Failed, t, std::move(why));
  out_.target_mm.reset();
  out_.gripper = GripperOrder::Stop;
}

bool TrackGraspDrop::reached(const GraspInput& in, const Point3& target) const {
  return in.hand_valid && distance(in.hand_mm, target) <= p_.goal_tolerance_mm;
}

const GraspOutput& TrackGraspDrop::step(const GraspInput& in) {
  out_.gripper = GripperOrder::None;  // orders are given once, in the step that changes
  out_.step_changed = false;
  if (out_.step == GraspStep::Done || out_.step == GraspStep::Failed) return out_;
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
  // The object's track and its velocity (low-pass of the finite differences), for the lead.
  if (in.object_seen) {
    if (have_object_ && t > handle_t_) {
      const double dt = t - handle_t_, a = dt / (p_.velocity_filter_s + dt);
      for (int k = 0; k < 3; ++k) velocity_[k] += a * ((in.handle_mm[k] - handle_[k]) / dt - velocity_[k]);
    }
    handle_ = in.handle_mm, handle_t_ = t, have_object_ = true, last_seen_s_ = t;
  }
  const bool before_grasp = out_.step == GraspStep::Open || out_.step == GraspStep::Approach || out_.step == GraspStep::Close;
  if (before_grasp && t - last_seen_s_ > p_.lost_timeout_s) {
    fail(t, "the object is lost (unseen for more than " + std::to_string(static_cast<int>(std::lround(1000 * p_.lost_timeout_s))) + " ms)");
    return out_;
  }
  if (before_grasp) {
    if (have_object_)
      out_.target_mm = Point3{handle_[0] + p_.lead_s * velocity_[0], handle_[1] + p_.lead_s * velocity_[1],
                              handle_[2] + p_.lead_s * velocity_[2]};
    else
      out_.target_mm = in.hand_mm;  // nothing seen yet: stay
  }
  const bool carrying = out_.step == GraspStep::Lift || out_.step == GraspStep::Carry || out_.step == GraspStep::Lower;
  if (carrying && !in.grasped) {
    fail(t, std::string("the object slipped from the hand during ") + toString(out_.step));
    return out_;
  }
  switch (out_.step) {
    case GraspStep::Open:
      if (in.fingers_open && !in.fingers_moving) go(GraspStep::Approach, t);
      break;
    case GraspStep::Approach: {
      const double e = have_object_ ? distance(in.hand_mm, handle_) : 1e9;
      if (e <= p_.tolerance_mm) {
        if (within_since_s_ < 0) within_since_s_ = t;
        if (t - within_since_s_ >= p_.confirm_s) {
          go(GraspStep::Close, t);
          out_.gripper = GripperOrder::Close;
          out_.grasp_error_mm = e;
        }
      } else {
        within_since_s_ = -1;
      }
      break;
    }
    case GraspStep::Close:
      if (in.grasped) {
        grasp_point_ = in.hand_mm;
        // Where the handle sits against the hand: the hand aims so that the object reaches the goal.
        for (int k = 0; k < 3; ++k) drop_[k] = p_.goal_mm[k] - (handle_[k] - in.hand_mm[k]);
        go(GraspStep::Lift, t, "grasped; the hand was " + formatMm(out_.grasp_error_mm) + " from the handle when it closed");
        out_.target_mm = up(grasp_point_, p_.lift_mm);
      } else if ((!in.fingers_moving && t - step_since_s_ > 0.2) || t - step_since_s_ > p_.close_timeout_s) {
        if (attempt_ >= p_.attempts) {
          fail(t, "no grasp after " + std::to_string(attempt_) + " attempt(s): the fingers closed on nothing");
          return out_;
        }
        ++attempt_;
        go(GraspStep::Open, t, "missed: open and approach again");
        out_.gripper = GripperOrder::Open;
      }
      break;
    case GraspStep::Lift:
      out_.target_mm = up(grasp_point_, p_.lift_mm);
      if (reached(in, *out_.target_mm)) go(GraspStep::Carry, t), out_.target_mm = up(drop_, p_.lift_mm);
      break;
    case GraspStep::Carry:
      out_.target_mm = up(drop_, p_.lift_mm);
      if (reached(in, *out_.target_mm)) go(GraspStep::Lower, t), out_.target_mm = drop_;
      break;
    case GraspStep::Lower:
      out_.target_mm = drop_;
      if (in.hand_valid && distance(in.hand_mm, drop_) <= p_.place_tolerance_mm) {
        go(GraspStep::Release, t);
        out_.gripper = GripperOrder::Open;
      }
      break;
    case GraspStep::Release:
      out_.target_mm = drop_;
      if (!in.grasped && in.fingers_open && !in.fingers_moving) go(GraspStep::Retreat, t), out_.target_mm = up(drop_, p_.lift_mm);
      break;
    case GraspStep::Retreat:
      out_.target_mm = up(drop_, p_.lift_mm);
      if (reached(in, *out_.target_mm)) go(GraspStep::Done, t, "dropped at the goal");
      break;
    case GraspStep::Done:
    case GraspStep::Failed: break;
  }
  return out_;
}

}  // namespace phri::supervisor
