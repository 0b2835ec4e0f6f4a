// The track-grasp-drop state machine against a small closed loop: a hand that follows its target
// with the arm's saturated proportional law, an object on a circle at 50 mm/s, and a gripper that
// takes 0.5 s to open or close and grasps only a handle within the fingers' reach.
#include "phri/supervisor/track_grasp_drop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <functional>
#include <vector>

using namespace phri::supervisor;

namespace {
double dist(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

struct Loop {
  double gain_1_s = 2, max_speed = 150, capture_mm = 25, dt = 0.02;
  Point3 hand{500, -400, -400};
  double fingers = 1;  // 0 open .. 1 closed
  int moving = 0;      // -1 opening, +1 closing
  bool grasped = false, held = false, released = false;
  Point3 object{}, offset{};
  std::function<bool(double)> seen = [](double) { return true; };
  std::function<bool(double)> can_grasp = [](double) { return true; };
  std::vector<GripperOrder> orders;
  std::vector<GraspStep> steps;
  double grasp_error = -1;

  bool line = false;  // on a straight line at 50 mm/s instead
  Point3 objectAt(double t) const {
    if (line) return {550, -600 + 50 * t, -380};
    const double w = 50.0 / 120.0;
    return {580 + 120 * (std::cos(w * t) - 1), -480 + 120 * std::sin(w * t), -380};
  }
  void order(GripperOrder o) {
    if (o == GripperOrder::None) return;
    orders.push_back(o);
    moving = o == GripperOrder::Open ? -1 : o == GripperOrder::Close ? 1 : 0;
    if (o == GripperOrder::Open) grasped = false;
  }
  GraspOutput run(TrackGraspDropParams p, double seconds) {
    TrackGraspDrop m(p);
    order(m.start(0).gripper);
    steps.push_back(m.current());
    std::optional<Point3> target;
    GraspOutput o;
    for (double t = 0; t < seconds; t += dt) {
      if (!held && !released) object = objectAt(t);
      if (target) {
        Point3 v;
        double n = 0;
        for (int k = 0; k < 3; ++k) v[k] = gain_1_s * ((*target)[k] - hand[k]), n += v[k] * v[k];
        n = std::sqrt(n);
        for (int k = 0; k < 3; ++k) hand[k] += (n > max_speed ? v[k] * max_speed / n : v[k]) * dt;
      }
      if (held)
        for (int k = 0; k < 3; ++k) object[k] = hand[k] + offset[k];
      fingers = std::clamp(fingers + moving * dt / 0.5, 0.0, 1.0);
      const bool between = held || dist(hand, object) <= capture_mm;
      if (moving == 1 && between && can_grasp(t) && fingers >= 0.6) grasped = true, moving = 0, fingers = 0.6;
      if (moving == 1 && fingers >= 1) moving = 0;  // closed on nothing
      if (moving == -1 && fingers <= 0) moving = 0;
      if (grasped && !held) held = true, grasp_error = dist(hand, object), offset = {object[0] - hand[0], object[1] - hand[1], object[2] - hand[2]};
      if (!grasped && held) held = false, released = true;
      GraspInput in;
      in.t_s = t;
      in.hand_valid = true, in.hand_mm = hand;
      in.object_seen = seen(t), in.handle_mm = object;
      in.gripper_valid = true, in.grasped = grasped, in.fingers_open = fingers <= 0, in.fingers_moving = moving != 0;
      o = m.step(in);
      order(o.gripper);
      if (o.step_changed) steps.push_back(o.step);
      target = o.target_mm;
      if (o.step == GraspStep::Done || o.step == GraspStep::Failed) break;
    }
    return o;
  }
};
}  // namespace

TEST(TrackGraspDrop, GraspsTheMovingObjectWithinToleranceAndDropsItAtTheGoal) {
  Loop l;
  TrackGraspDropParams p;
  p.goal_mm = {450, -250, -380};
  const GraspOutput o = l.run(p, 90);
  ASSERT_EQ(o.step, GraspStep::Done) << o.detail;
  EXPECT_EQ(o.detail, "dropped at the goal");
  EXPECT_EQ(l.steps, (std::vector<GraspStep>{GraspStep::Open, GraspStep::Approach, GraspStep::Close, GraspStep::Lift,
                                             GraspStep::Carry, GraspStep::Lower, GraspStep::Release, GraspStep::Retreat,
                                             GraspStep::Done}));
  EXPECT_EQ(l.orders, (std::vector<GripperOrder>{GripperOrder::Open, GripperOrder::Close, GripperOrder::Open}));
  EXPECT_LE(l.grasp_error, p.tolerance_mm + 1);  // it closed within tolerance; the hand moved on a little while closing
  EXPECT_FALSE(l.held);
  EXPECT_LE(dist(l.object, p.goal_mm), p.goal_tolerance_mm + 1);
}

TEST(TrackGraspDrop, WithoutTheLeadTheHandLagsTheMovingObjectBeyondTolerance) {
  // Behind an object moving straight at 50 mm/s the hand settles v / gain = 25 mm behind it: never
  // within 20 mm, so the task times out. With the lead it grasps from the same start.
  TrackGraspDropParams p;
  p.goal_mm = {450, -250, -380};
  p.timeout_s = 30;
  Loop with;
  with.line = true, with.hand = {550, -700, -380};
  EXPECT_EQ(with.run(p, 60).step, GraspStep::Done);
  Loop l;
  l.line = true, l.hand = {550, -700, -380};
  p.lead_s = 0;
  const GraspOutput o = l.run(p, 60);
  EXPECT_EQ(o.step, GraspStep::Failed);
  EXPECT_EQ(o.detail, "timed out after 30 s in step approach");
  EXPECT_EQ(l.orders, (std::vector<GripperOrder>{GripperOrder::Open, GripperOrder::Stop}));
}

TEST(TrackGraspDrop, AMissedGraspIsRetriedThenFailsWithTheReason) {
  Loop l;
  l.can_grasp = [](double) { return false; };  // the fingers never stall on it
  TrackGraspDropParams p;
  p.goal_mm = {450, -250, -380};
  const GraspOutput o = l.run(p, 90);
  EXPECT_EQ(o.step, GraspStep::Failed);
  EXPECT_EQ(o.detail, "no grasp after 3 attempt(s): the fingers closed on nothing");
  EXPECT_EQ(l.orders, (std::vector<GripperOrder>{GripperOrder::Open, GripperOrder::Close, GripperOrder::Open, GripperOrder::Close,
                                                 GripperOrder::Open, GripperOrder::Close, GripperOrder::Stop}));
  // A miss then a grasp: the second attempt succeeds.
  Loop k;
  k.can_grasp = [](double t) { return t > 2.5; };
  EXPECT_EQ(k.run(p, 90).step, GraspStep::Done);
  EXPECT_EQ(std::count(k.orders.begin(), k.orders.end(), GripperOrder::Close), 2);
}

TEST(TrackGraspDrop, ALostObjectASlipAndMissingInputsFailWithTheReason) {
  TrackGraspDropParams p;
  p.goal_mm = {450, -250, -380};
  Loop lost;
  lost.seen = [](double t) { return t < 0.3; };
  EXPECT_EQ(lost.run(p, 90).detail, "the object is lost (unseen for more than 1000 ms)");
  // The object slips while carried.
  TrackGraspDrop m(p);
  m.start(0);
  GraspInput in;
  in.hand_valid = in.gripper_valid = in.object_seen = true;
  in.hand_mm = in.handle_mm = {500, -400, -400};
  in.fingers_open = true;
  double t = 0;
  auto step = [&] {
    in.t_s = (t += 0.02);
    return m.step(in);
  };
  EXPECT_EQ(step().step, GraspStep::Approach);
  in.fingers_open = false;
  while (m.current() == GraspStep::Approach) step();
  EXPECT_EQ(m.current(), GraspStep::Close);
  in.grasped = true;
  EXPECT_EQ(step().step, GraspStep::Lift);
  in.grasped = false;
  const GraspOutput& o = step();
  EXPECT_EQ(o.step, GraspStep::Failed);
  EXPECT_EQ(o.detail, "the object slipped from the hand during lift");
  EXPECT_EQ(o.gripper, GripperOrder::Stop);
  EXPECT_FALSE(o.target_mm);
  // No arm status: nothing to aim from.
  TrackGraspDrop n(p);
  n.start(0);
  GraspInput none;
  none.t_s = 0.02;
  none.gripper_valid = true;
  EXPECT_EQ(n.step(none).detail, "the arm's status is missing (phri/arm/status): where the hand is is unknown");
  TrackGraspDrop g(p);
  g.start(0);
  GraspInput nog;
  nog.t_s = 0.02;
  nog.hand_valid = true;
  EXPECT_EQ(g.step(nog).detail, "the gripper's state is missing (phri/gripper/state)");
}
