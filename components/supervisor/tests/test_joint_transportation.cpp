// The joint-transportation state machine against a small closed loop: a person who moves the hand
// (lead and carry: the hand follows a scripted height), a hand that follows its target in target
// tracking, a gripper that takes 0.5 s to open or close and grasps a handle within reach, and a
// force sensor whose bias is re-zeroed 0.3 s after it is asked.
#include "phri/supervisor/joint_transportation.hpp"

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
  double dt = 0.02, capture_mm = 25;
  Point3 hand{500, -400, -300}, handle{560, -450, -420};
  double reach_mm = 1e9;  // the hand stays within this of the arm's base
  double fingers = 1;  // 0 open .. 1 closed
  int moving = 0;
  bool grasped = false;
  double zero_at = -1, bias_at = -100;
  int zero_requests = 0;
  bool sensor_answers = true;
  std::function<double(double)> person_z;  // the hand's height the person sets (lead, carry); NaN: they do not hold it
  std::function<bool(double)> seen = [](double) { return true; };
  // What the cameras make of the handle given the hand (default: where it is).
  std::function<Point3(const Point3& hand, const Point3& handle)> view = [](const Point3&, const Point3& h) { return h; };
  std::function<bool(double)> slips = [](double) { return false; };
  std::function<bool(double)> following = [](double) { return true; };
  std::function<Point3(TransportStep)> drift_mm_s;  // the hand dragged off its target (an arm that yields)
  std::vector<TransportStep> steps;
  std::vector<ArmOrder> modes;
  std::vector<GripperOrder> orders;
  ArmOrder mode = ArmOrder::None;
  TransportOutput last;
  struct Leads { double t; TransportStep step; bool leads; Point3 hand; };
  std::vector<Leads> leads;  // personLeads() after each step

  TransportOutput run(JointTransportationParams p, double seconds) {
    JointTransportation m(p);
    apply(m.start(0), 0);
    std::optional<Point3> target;
    for (double t = 0; t < seconds; t += dt) {
      if (mode == ArmOrder::TargetTracking && target)
        for (int k = 0; k < 3; ++k) hand[k] += std::clamp(2.0 * ((*target)[k] - hand[k]), -150.0, 150.0) * dt;
      if (drift_mm_s)
        for (int k = 0; k < 3; ++k) hand[k] += drift_mm_s(last.step)[k] * dt;
      if (const double n = std::hypot(hand[0], hand[1], hand[2]); n > reach_mm)
        for (int k = 0; k < 3; ++k) hand[k] *= reach_mm / n;
      if (mode == ArmOrder::HandVelocity && person_z && !std::isnan(person_z(t))) hand[2] += std::clamp(5.0 * (person_z(t) - hand[2]), -100.0, 100.0) * dt;
      if (moving != 0) {
        fingers = std::clamp(fingers + moving * dt / 0.5, 0.0, 1.0);
        if (moving > 0 && dist(hand, handle) <= capture_mm && fingers > 0.6) grasped = true, moving = 0;
        if (fingers == 0 || fingers == 1) moving = 0;
      }
      if (grasped && slips(t)) grasped = false;
      if (zero_at >= 0 && t >= zero_at) bias_at = t, zero_at = -1;
      TransportInput in;
      in.t_s = t;
      in.hand_valid = true, in.hand_mm = hand, in.following = following(t);
      in.object_seen = seen(t), in.handle_mm = view(hand, handle);
      in.gripper_valid = true, in.grasped = grasped, in.fingers_open = fingers < 0.05, in.fingers_moving = moving != 0;
      in.bias_valid = true, in.bias_age_s = t - bias_at;
      const TransportOutput& o = m.step(in);
      apply(o, t);
      leads.push_back({t, o.step, m.personLeads(), hand});
      if (o.target_mm) target = o.target_mm;
      if (grasped)  // the handle moves with the hand
        handle = hand;
      if (o.step == TransportStep::Done || o.step == TransportStep::Failed) return o;
    }
    return last;
  }
  void apply(const TransportOutput& o, double t) {
    last = o;
    if (o.step_changed) steps.push_back(o.step);
    if (o.mode != ArmOrder::None) modes.push_back(o.mode), mode = o.mode;
    if (o.gripper != GripperOrder::None) {
      orders.push_back(o.gripper);
      moving = o.gripper == GripperOrder::Open ? -1 : o.gripper == GripperOrder::Close ? 1 : 0;
      if (o.gripper == GripperOrder::Open) grasped = false;
      if (o.gripper == GripperOrder::Stop) moving = 0;
    }
    if (o.zero_bias) ++zero_requests, zero_at = sensor_answers ? t + 0.3 : -1;
  }
};

}  // namespace

TEST(JointTransportation, ArrivesGraspsLiftsCarriesAndReleasesInOrder) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : t < 9 ? -450.0 : t < 20 ? std::nan("") : -470.0; };
  // Lead at -300 mm, lowered to -450 at 5 s (arrival); while carrying the person holds the load
  // where the lift left it (NaN: the hand is not moved) and lowers it to -470 at 20 s.
  const TransportOutput o = l.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Done) << o.detail;
  const std::vector<TransportStep> want{TransportStep::Lead, TransportStep::Look, TransportStep::Open, TransportStep::Approach,
                                        TransportStep::Close, TransportStep::Zero, TransportStep::Lift, TransportStep::Settle,
                                        TransportStep::Carry,
                                        TransportStep::Release, TransportStep::Done};
  EXPECT_EQ(l.steps, want);
  const std::vector<ArmOrder> modes{ArmOrder::HandVelocity, ArmOrder::TargetTracking, ArmOrder::HandVelocity, ArmOrder::Hold};
  EXPECT_EQ(l.modes, modes);
  const std::vector<GripperOrder> orders{GripperOrder::Open, GripperOrder::Close, GripperOrder::Open};
  EXPECT_EQ(l.orders, orders);
  EXPECT_EQ(l.zero_requests, 3);  // the load's weight as bias, again at the lifted pose; the empty hand
  EXPECT_FALSE(l.grasped);
}

// The speech rules speak to the person while they lead: on the walk, and in the carry once they
// have moved the load carry_led_mm (until then the VES's spring is stretched by the robot's own
// reach: live and offline "You pull my hand so hard" was said as the carry began, the person still).
TEST(JointTransportation, ThePersonLeadsOnTheWalkAndOnceTheyMoveTheLoad) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : t < 9 ? -450.0 : t < 20 ? std::nan("") : -470.0; };
  const TransportOutput o = l.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Done) << o.detail;
  std::optional<Point3> carry_from;
  double first_led = -1;
  for (const auto& s : l.leads) {
    if (s.step == TransportStep::Lead) {
      EXPECT_TRUE(s.leads) << s.t;
    } else if (s.step == TransportStep::Carry) {
      if (!carry_from) carry_from = s.hand;
      if (s.leads && first_led < 0) first_led = s.t;
      EXPECT_EQ(s.leads, first_led >= 0) << s.t;  // once led, led
      if (!s.leads) {
        EXPECT_LT(dist(s.hand, *carry_from), 30.0) << s.t;
      }
    } else {
      EXPECT_FALSE(s.leads) << toString(s.step) << " " << s.t;
    }
  }
  ASSERT_TRUE(carry_from);
  EXPECT_GT(first_led, 20.0);  // the person still until 20 s: mute
  EXPECT_LT(first_led, 21.0);
}

TEST(JointTransportation, AHandLoweredLessThanTheDropIsNoArrival) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : -390.0; };  // 90 mm: below the 100 mm threshold
  const TransportOutput o = l.run({}, 20);
  EXPECT_EQ(o.step, TransportStep::Lead);
  EXPECT_EQ(l.steps, std::vector<TransportStep>{TransportStep::Lead});
}

TEST(JointTransportation, AShortDipIsNoArrival) {
  Loop l;
  l.person_z = [](double t) { return t > 5 && t < 5.6 ? -450.0 : -300.0; };  // dips, comes back before arrive_hold_s
  JointTransportationParams p;
  p.arrive_hold_s = 1.0;
  const TransportOutput o = l.run(p, 15);
  EXPECT_EQ(o.step, TransportStep::Lead);
}

TEST(JointTransportation, AHandThatDropsWhileTheArmYieldsIsNoArrival) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : -450.0; };
  l.following = [](double t) { return t < 5; };  // from the drop on the arm yields its task
  const TransportOutput o = l.run({}, 20);
  EXPECT_EQ(o.step, TransportStep::Lead);
  Loop m;  // the same drop with the arm following: an arrival
  m.person_z = l.person_z;
  m.run({}, 20);
  ASSERT_GE(m.steps.size(), 2u);
  EXPECT_EQ(m.steps[1], TransportStep::Look);
}

TEST(JointTransportation, AnObjectOutOfReachFailsAndHolds) {
  Loop l;
  l.person_z = [](double t) { return t < 2 ? -300.0 : -450.0; };
  l.handle = {1500, -450, -420};
  const TransportOutput o = l.run({}, 20);
  ASSERT_EQ(o.step, TransportStep::Failed);
  EXPECT_EQ(o.detail.rfind("the handle is ", 0), 0u) << o.detail;
  EXPECT_NE(o.detail.find("out of reach (reach_mm 700.0 mm)"), std::string::npos) << o.detail;
  EXPECT_EQ(l.modes.back(), ArmOrder::Hold);
  EXPECT_EQ(l.orders.back(), GripperOrder::Stop);
}

// Live with phri-perception: the hand coming to the handle hides the part of it nearest the hand, so
// the centre seen moves away from the hand, and within 40 mm the handle is not seen at all. The
// approach goes to where the look saw it (the object rests), and the grasp closes on it.
TEST(JointTransportation, AHandleTheHandHidesIsApproachedWhereTheLookSawIt) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : t < 9 ? -450.0 : t < 20 ? std::nan("") : -470.0; };
  l.view = [](const Point3& hand, const Point3& h) {
    const double d = dist(hand, h);
    if (d > 150) return h;
    Point3 away = h;  // up to 30 mm beyond the handle, along the hand's approach
    for (int k = 0; k < 3; ++k) away[k] += 30.0 * (1 - d / 150) * (h[k] - hand[k]) / std::max(d, 1e-9);
    return away;
  };
  const Point3 handle = l.handle;
  l.seen = [&l, handle](double) { return dist(l.hand, handle) > 40 || l.grasped; };
  const TransportOutput o = l.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Done) << o.detail;
  EXPECT_EQ(l.orders.front(), GripperOrder::Open);
}

// A handle beyond the arm's reach (the person stood too far from the object): the approach ends
// after approach_timeout_s with the distance said, the arm held, not at the task's timeout.
TEST(JointTransportation, AHandleOutOfTheArmsReachFailsTheApproach) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : -450.0; };
  l.reach_mm = 800;  // the handle is 835 mm from the base
  const TransportOutput o = l.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Failed);
  EXPECT_EQ(o.detail.rfind("the hand did not reach the handle within 15 s: it stays ", 0), 0u) << o.detail;
  EXPECT_NE(o.detail.find(" from it (tolerance 20.0 mm), out of the arm's reach"), std::string::npos) << o.detail;
  EXPECT_EQ(o.mode, ArmOrder::Hold);
  EXPECT_LT(o.detail.size(), 200u);
}

TEST(JointTransportation, NoHandleSeenAfterArrivingFails) {
  Loop l;
  l.person_z = [](double t) { return t < 2 ? -300.0 : -450.0; };
  l.seen = [](double) { return false; };
  const TransportOutput o = l.run({}, 20);
  ASSERT_EQ(o.step, TransportStep::Failed);
  EXPECT_EQ(o.detail, "no handle seen after arriving (phri/perception/tracked_object)");
}

TEST(JointTransportation, ALoadThatSlipsWhileCarriedFailsWithoutOpening) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : t < 9 ? -450.0 : std::nan(""); };
  l.slips = [](double t) { return t > 16; };
  const TransportOutput o = l.run({}, 40);
  ASSERT_EQ(o.step, TransportStep::Failed);
  EXPECT_EQ(o.detail, "the object slipped from the hand during carry");
  EXPECT_EQ(l.orders.back(), GripperOrder::Stop);
}

TEST(JointTransportation, ABiasNeverReZeroedFailsHoldingTheLoad) {
  Loop l;
  l.person_z = [](double t) { return t < 5 ? -300.0 : -450.0; };
  l.sensor_answers = false;
  const TransportOutput o = l.run({}, 40);
  ASSERT_EQ(o.step, TransportStep::Failed);
  EXPECT_EQ(o.detail, "the force sensor's bias was not re-zeroed within 3 s (phri/force/status)");
  EXPECT_TRUE(l.grasped);  // the fingers stop where they are: the load stays in the hand
  EXPECT_EQ(l.orders.back(), GripperOrder::Stop);
}

TEST(JointTransportation, MissingHandOrGripperStateFails) {
  JointTransportation m({});
  m.start(0);
  TransportInput in;
  in.t_s = 0.1;
  in.gripper_valid = true;
  EXPECT_EQ(m.step(in).detail, "the arm's status is missing (phri/arm/status): where the hand is is unknown");
  JointTransportation g({});
  g.start(0);
  in.hand_valid = true, in.gripper_valid = false;
  EXPECT_EQ(g.step(in).detail, "the gripper's state is missing (phri/gripper/state)");
  EXPECT_EQ(g.step(in).mode, ArmOrder::None);  // said once
}

// The fingers closed on nothing: where the hand was tells a hand dragged off while they closed
// (offline, an arm at its reach yielding its task; it had come within 12 mm) from a handle that was
// not where it was seen.
TEST(JointTransportation, AGraspThatClosesOnNothingSaysWhereTheHandWas) {
  const auto lead = [](double t) { return t < 5 ? -300.0 : t < 9 ? -450.0 : std::nan(""); };
  Loop dragged;
  dragged.person_z = lead;
  dragged.drift_mm_s = [](TransportStep s) { return s == TransportStep::Close ? Point3{0, 150, 0} : Point3{0, 0, 0}; };
  const Loop* d = &dragged;
  dragged.following = [d](double) { return d->last.step != TransportStep::Close; };
  TransportOutput o = dragged.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Failed) << o.detail;
  EXPECT_EQ(o.detail, "no grasp: the fingers closed on nothing; the hand was 12.5 mm from the handle when they began and 50.9 mm "
                      "when they stopped, the arm not following its task meanwhile");
  Loop off;
  off.person_z = lead;
  off.view = [](const Point3&, const Point3& h) { return Point3{h[0] + 40, h[1], h[2]}; };  // seen 40 mm off
  o = off.run({}, 60);
  ASSERT_EQ(o.step, TransportStep::Failed) << o.detail;
  EXPECT_EQ(o.detail, "no grasp: the fingers closed on nothing; the hand was 12.6 mm from the handle when they began and 4.5 mm "
                      "when they stopped");
}
