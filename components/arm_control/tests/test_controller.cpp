// The arm controller: hard limits as a property over many random cases, nullspace behaviours
// doing what they claim, bad input, no allocation.
#include "phri/arm_control/controller.hpp"

#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>

namespace {
using namespace phri;
using namespace phri::arm;

kin::ChainModel lwa() {
  return kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
}

kin::JointVector randomQ(const kin::ChainModel& m, std::mt19937& rng, double margin = 0.0) {
  kin::JointVector q(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const auto& l = m.limits()[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(l.min_rad + margin, l.max_rad - margin)(rng);
  }
  return q;
}

double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

TEST(ArmController, ObstacleAvoidanceMovesTheForearmAway) {
  const auto model = lwa();
  ControllerParams p;
  p.joint_limits.enabled = false;
  p.singularity.enabled = false;
  p.obstacle_filter.enabled = false;
  p.hard_limits.enabled = false;
  ArmController ctl(model, p);
  kin::ChainData d(model);
  std::mt19937 rng(4);
  int improved = 0, cases = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ArmInput in;
    in.q = randomQ(model, rng, 0.3);
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kLinear;
    kin::forwardKinematics(model, d, in.q);
    const Vec3 E = kin::elbow(model, d), W = kin::wrist(model, d);
    // An obstacle 60 mm off the forearm's middle, perpendicular to it.
    const Vec3 axis = (W - E).normalized();
    Vec3 side = axis.cross(Vec3::UnitZ());
    if (side.norm() < 0.1) continue;
    side.normalize();
    const Vec3 o = 0.5 * (E + W) + 60 * side;
    in.obstacles[0] = {o, 10};
    in.obstacle_count = 1;
    ctl.reset();
    const auto& cmd = ctl.step(in, 0.01);
    const kin::JointVector q1 = in.q + cmd.qdot * 0.01;
    kin::forwardKinematics(model, d, q1);
    const double before = segmentDistance(E, W, o);
    const double after = segmentDistance(kin::elbow(model, d), kin::wrist(model, d), o);
    ++cases;
    improved += after > before ? 1 : 0;
  }
  EXPECT_GT(cases, 100);
  EXPECT_EQ(improved, cases);
}

// Property: whatever the task, obstacles and starting state, no command exceeds a velocity or an
// acceleration limit, and integrating the commands never leaves the position limits.
TEST(ArmController, HardStageHoldsEveryLimitOnRandomCases) {
  const auto model = lwa();
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 0.01;
  long steps = 0, infeasible = 0;
  for (int c = 0; c < 300; ++c) {
    ControllerParams p;
    p.joint_limits.enabled = rng() % 2;
    p.singularity.enabled = rng() % 2;
    p.obstacles.enabled = rng() % 2;
    p.damped_pseudo_inverse = rng() % 2;
    ArmController ctl(model, p);
    ArmInput in;
    in.q = randomQ(model, rng);
    in.mode = rng() % 5 == 0 ? Mode::JointMove : Mode::HandVelocity;
    in.joint_target = randomQ(model, rng);
    in.axis_mask = static_cast<std::uint8_t>(1 + rng() % 63);
    // Fast, often infeasible tasks: up to 400 mm/s and 2 rad/s.
    for (int i = 0; i < 3; ++i) in.hand_twist[i] = 400 * u(rng);
    for (int i = 3; i < 6; ++i) in.hand_twist[i] = 2 * u(rng);
    in.obstacle_count = static_cast<int>(rng() % 4);
    for (int j = 0; j < in.obstacle_count; ++j)
      in.obstacles[static_cast<std::size_t>(j)] = {Vec3(600 * u(rng), -500 + 500 * u(rng), 500 * u(rng)), 50 * (1 + u(rng))};
    kin::JointVector prev = kin::JointVector::Zero(7);
    for (int k = 0; k < 200; ++k) {
      if (k % 50 == 0) for (int i = 0; i < 3; ++i) in.hand_twist[i] = 400 * u(rng);  // sudden changes
      const ArmCommand& cmd = ctl.step(in, dt);
      ASSERT_TRUE(cmd.qdot.allFinite());
      for (int i = 0; i < 7; ++i) {
        const auto& l = model.limits()[static_cast<std::size_t>(i)];
        ASSERT_LE(std::abs(cmd.qdot[i]), l.max_velocity_rad_s) << "case " << c << " step " << k;
        ASSERT_LE(std::abs(cmd.qdot[i] - prev[i]), l.max_acceleration_rad_s2 * dt) << "case " << c << " step " << k;
      }
      prev = cmd.qdot;
      in.q += cmd.qdot * dt;
      for (int i = 0; i < 7; ++i) {
        const auto& l = model.limits()[static_cast<std::size_t>(i)];
        ASSERT_GE(in.q[i], l.min_rad - 1e-12) << "case " << c << " step " << k << " joint " << i;
        ASSERT_LE(in.q[i], l.max_rad + 1e-12) << "case " << c << " step " << k << " joint " << i;
      }
      ++steps;
      infeasible += cmd.status == StepStatus::Infeasible;
    }
  }
  EXPECT_EQ(steps, 60000);
  EXPECT_GT(infeasible, 1000);  // the cases do push the limits
}

// The position margin (HardLimitParams::position_margin_rad): joints pushed into their limits by
// fast tasks, with the position the controller sees a period old (as live, timer-triggered, before
// the joint-state gate moved it forward): with the margin no joint reaches the model's limit; with
// none the braking bound, which aims at the limit itself, overshoots it.
double closestToALimit(const kin::ChainModel& model, double margin_rad) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 0.01;
  double closest = 1e9;
  for (int c = 0; c < 60; ++c) {
    ControllerParams p;
    p.hard_limits.position_margin_rad = margin_rad;
    ArmController ctl(model, p);
    ArmInput in;
    kin::JointVector q = randomQ(model, rng), q_seen = q;
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kAll6;
    for (int i = 0; i < 3; ++i) in.hand_twist[i] = 400 * u(rng);
    for (int k = 0; k < 300; ++k) {
      in.q = q_seen;  // a period old
      const ArmCommand& cmd = ctl.step(in, dt);
      q_seen = q;
      q += cmd.qdot * dt;
      for (int i = 0; i < 7; ++i) {
        const auto& l = model.limits()[static_cast<std::size_t>(i)];
        closest = std::min({closest, q[i] - l.min_rad, l.max_rad - q[i]});
      }
    }
  }
  return closest;
}

TEST(ArmController, ThePositionMarginKeepsLateMeasuredJointsOffTheirLimits) {
  const auto model = lwa();
  const double without = closestToALimit(model, 0.0);
  const double with = closestToALimit(model, ControllerParams{}.hard_limits.position_margin_rad);
  std::printf("closest to a limit, a period late: %.2e rad without the margin, %.2e rad with it\n", without, with);
  EXPECT_LT(without, 0.0) << "without the margin a joint passes its limit";
  EXPECT_GT(with, 0.0);
}

// A command stream that stops: the drives keep the last command until its deadline
// (kCommandHoldPeriods) and then brake at their deceleration limit, as phri-sim's drives do. From
// any step of fast tasks pushing the joints into their limits, no joint passes a limit so, even
// with no position margin. With the braking bound counting 1.5 periods of hold, as it did before
// it counted the deadline, joints passed their limits by 20.6 mrad here.
TEST(ArmController, ALostCommandStreamNeverCarriesAJointPastItsLimit) {
  const auto model = lwa();
  std::mt19937 rng(303);
  std::uniform_real_distribution<double> u(-1, 1);
  const double dt = 0.01, tick = 0.001;
  double closest = 1e9;
  long stops = 0;
  for (int c = 0; c < 80; ++c) {
    ControllerParams p;
    p.hard_limits.position_margin_rad = 0.0;
    ArmController ctl(model, p);
    ArmInput in;
    in.q = randomQ(model, rng);
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kAll6;
    for (int i = 0; i < 3; ++i) in.hand_twist[i] = 400 * u(rng);
    for (int k = 0; k < 300; ++k) {
      const kin::JointVector v0 = ctl.step(in, dt).qdot;
      if (k % 10 == 9) {  // the stream stops here: hold, then brake (the controller's own run goes on)
        kin::JointVector q = in.q, v = v0;
        for (double t = 0; v.cwiseAbs().maxCoeff() > 0; t += tick) {
          if (t >= kCommandHoldPeriods * dt)
            for (int i = 0; i < 7; ++i) {
              const double dv = model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * tick;
              v[i] = std::abs(v[i]) <= dv ? 0.0 : v[i] - std::copysign(dv, v[i]);
            }
          q += v * tick;
          for (int i = 0; i < 7; ++i) {
            const auto& l = model.limits()[static_cast<std::size_t>(i)];
            closest = std::min({closest, q[i] - l.min_rad, l.max_rad - q[i]});
          }
        }
        ++stops;
      }
      in.q += v0 * dt;
    }
  }
  std::printf("closest to a limit after %ld lost command streams: %.2e rad\n", stops, closest);
  EXPECT_EQ(stops, 2400);
  EXPECT_GT(closest, -1e-9);
}

TEST(ArmController, InfeasibleTaskIsScaledKeepingItsDirection) {
  const auto model = lwa();
  ControllerParams p;
  p.joint_limits.enabled = p.singularity.enabled = p.obstacles.enabled = false;
  ArmController ctl(model, p);
  ArmInput in;
  in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kAll6;
  in.hand_twist << 450, 0, 0, 0, 0, 0;  // far beyond what the joints can do
  kin::ChainData d(model);
  kin::JointVector last;
  for (int k = 0; k < 100; ++k) last = ctl.step(in, 0.01).qdot;  // past the acceleration ramp
  const auto& cmd = ctl.step(in, 0.01);
  EXPECT_EQ(cmd.status, StepStatus::Infeasible);
  EXPECT_LT(cmd.scale, 1.0);
  kin::forwardKinematics(model, d, in.q);
  kin::computeJacobian(model, d);
  const Twist v = d.J * cmd.qdot;
  // The hand still moves along +x only, slower.
  EXPECT_GT(v[0], 0);
  EXPECT_LT(v.tail<5>().norm(), 1e-6 * v[0]);
}

TEST(ArmController, StaleTaskDeceleratesToRestWithinAccelerationLimits) {
  const auto model = lwa();
  ArmController ctl(model, ControllerParams{});
  ArmInput in;
  in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kLinear;
  in.hand_twist << 0, 80, 0, 0, 0, 0;
  for (int k = 0; k < 100; ++k) in.q += ctl.step(in, 0.01).qdot * 0.01;
  EXPECT_GT(ctl.previousCommand().norm(), 0.05);
  in.task_fresh = false;
  kin::JointVector prev = ctl.previousCommand();
  int k = 0;
  for (; k < 200 && ctl.previousCommand().cwiseAbs().maxCoeff() > 0; ++k) {
    const auto& cmd = ctl.step(in, 0.01);
    EXPECT_EQ(cmd.status, StepStatus::Held);
    for (int i = 0; i < 7; ++i)
      EXPECT_LE(std::abs(cmd.qdot[i] - prev[i]), model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * 0.01);
    prev = cmd.qdot;
    in.q += cmd.qdot * 0.01;
  }
  EXPECT_LT(k, 200);
  EXPECT_EQ(ctl.previousCommand().cwiseAbs().maxCoeff(), 0.0);
}

// A live loop skips a tick it overran: the drives hold the last command for two periods. Told the
// time that really passed, the controller keeps the hand on the integral of the twist over real
// time; counting periods instead, each skip would shift the rest of the path by a period's motion.
TEST(ArmController, SkippedTicksDoNotShiftTheHandsPath) {
  const auto model = lwa();
  const double dt = 0.01;
  auto endError = [&](bool told) {
    ArmController ctl(model, ControllerParams{});
    kin::ChainData d(model);
    ArmInput in;
    in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kLinear;
    kin::forwardKinematics(model, d, in.q);
    Vec3 ref = kin::hand(model, d);  // the twist integrated over the time the drives held each command
    std::mt19937 rng(11);
    double t = 0;
    int skips = 0;
    bool late = false;
    while (t < 3.0) {
      in.hand_twist << 40 * std::cos(t), 40 * std::sin(t), 10, 0, 0, 0;
      if (told && late) ctl.advanceReference(dt);
      const auto& cmd = ctl.step(in, dt);
      late = std::uniform_int_distribution<int>(0, 9)(rng) == 0;
      const double held = late ? 2 * dt : dt;
      skips += late ? 1 : 0;
      in.q += cmd.qdot * held;
      ref += in.hand_twist.head<3>() * held;
      t += held;
    }
    kin::forwardKinematics(model, d, in.q);
    EXPECT_GT(skips, 15);
    return (kin::hand(model, d) - ref).norm();
  };
  const double told = endError(true), counted = endError(false);
  std::printf("hand off the twist's integral after 3 s: %.3f mm told the real time, %.3f mm counting periods\n", told,
              counted);
  EXPECT_LT(told, 0.2);    // mm
  EXPECT_GT(counted, 3.0);  // each skip leaves up to 0.4 mm behind
}

// Anti-windup: a hand that could not follow the task for 2 s (its joints never moved: the task
// yielding, the arm at its reach) is not flown to where the twist's integral went once the twist
// stops; without the bound it travels the whole 200 mm of it.
TEST(ArmController, AHandThatCouldNotFollowIsNotPulledToAFarReference) {
  const auto model = lwa();
  const double dt = 0.01;
  auto travelAfter = [&](double max_error_mm) {
    ControllerParams p;
    p.task.tracking_max_error_mm = max_error_mm;
    ArmController ctl(model, p);
    kin::ChainData d(model);
    ArmInput in;
    in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kAll6;
    in.hand_twist << 0, 0, 100, 0, 0, 0;  // up, 100 mm/s
    for (int k = 0; k < 200; ++k) ctl.step(in, dt);  // the joints stay where they are
    kin::forwardKinematics(model, d, in.q);
    const Vec3 start = kin::hand(model, d);
    in.hand_twist.setZero();  // the person lets go
    for (int k = 0; k < 500; ++k) in.q += ctl.step(in, dt).qdot * dt;
    kin::forwardKinematics(model, d, in.q);
    return (kin::hand(model, d) - start).norm();
  };
  const double bounded = travelAfter(20), unbounded = travelAfter(1e9);
  std::printf("hand travel after the twist stopped: %.1f mm with the 20 mm bound, %.1f mm without\n", bounded, unbounded);
  EXPECT_LT(bounded, 21.0);
  EXPECT_GT(unbounded, 150.0);
}

// The joint state crosses our commands on the wire: a sample one or two commands behind is the
// drives following; braking, or NaN, is not.
TEST(ArmController, DrivesFollowRecentCommandsToleratesASampleTwoCommandsBehind) {
  const auto model = lwa();
  const double dt = 0.01;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    // Three commands ramping at the acceleration limits, a full step apart (what the hard stage allows).
    std::array<kin::JointVector, 3> recent;
    kin::JointVector step(7);
    recent[0] = kin::JointVector::Zero(7);
    for (int i = 0; i < 7; ++i) {
      recent[0][i] = 0.3 * u(rng);
      step[i] = (u(rng) > 0 ? 1 : -1) * model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * dt;
    }
    for (int c = 1; c < 3; ++c) recent[c] = recent[c - 1] + step;
    const kin::JointVector& newest = recent[2];
    // Two commands behind (plus sensor noise well inside a step): following.
    kin::JointVector two_behind = recent[0];
    two_behind[trial % 7] += 0.1 * model.limits()[static_cast<std::size_t>(trial % 7)].max_acceleration_rad_s2 * dt;
    EXPECT_TRUE(drivesFollowRecentCommands(model, two_behind, recent.data(), 3, dt));
    // Judged against the newest command alone, the same sample is off by two steps on every joint.
    EXPECT_FALSE(drivesFollowRecentCommands(model, two_behind, &newest, 1, dt));
    // One joint braked for 50 ms at its acceleration limit: off every command.
    kin::JointVector braked = newest;
    const int j = trial % 7;
    braked[j] -= std::copysign(5 * model.limits()[static_cast<std::size_t>(j)].max_acceleration_rad_s2 * dt, newest[j]);
    EXPECT_FALSE(drivesFollowRecentCommands(model, braked, recent.data(), 3, dt));
    kin::JointVector nan = recent[1];
    nan[trial % 7] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(drivesFollowRecentCommands(model, nan, recent.data(), 3, dt));
  }
  EXPECT_FALSE(drivesFollowRecentCommands(model, kin::JointVector::Zero(6), nullptr, 0, dt));  // wrong size
}

// Drives braking on their own: the first command goes on braking past the sample's age, and
// wherever in the next period it reaches them, it is within one acceleration step of them.
TEST(ArmController, BrakingContinuationIsWithinOneStepOfTheDrivesWheneverItArrives) {
  const auto model = lwa();
  const double dt = 0.01;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1), age_s(0.0, 0.03), within(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    kin::JointVector measured(7);
    for (int i = 0; i < 7; ++i) measured[i] = u(rng) * model.limits()[static_cast<std::size_t>(i)].max_velocity_rad_s;
    const double age = age_s(rng);
    const kin::JointVector c = brakingContinuation(model, measured, age + dt);
    for (int k = 0; k < 5; ++k) {
      const double arrival = age + within(rng) * dt;  // the drives have braked this long since the sample
      const kin::JointVector drives = brakingContinuation(model, measured, arrival);
      for (int i = 0; i < 7; ++i) {
        const double step = model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * dt;
        ASSERT_LE(std::abs(c[i] - drives[i]), step * (1 + 1e-12)) << "joint " << i << " trial " << trial;
        // Braking never reverses a joint.
        ASSERT_GE(c[i] * measured[i], 0.0);
        ASSERT_LE(std::abs(c[i]), std::abs(measured[i]));
      }
    }
  }
}

TEST(ArmController, BadInputIsRejectedAndTheArmHolds) {
  const auto model = lwa();
  ArmController ctl(model, ControllerParams{});
  ArmInput in;
  in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kLinear;
  in.hand_twist << 0, 50, 0, 0, 0, 0;
  for (int k = 0; k < 50; ++k) ctl.step(in, 0.01);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case { const char* field; std::function<void(ArmInput&)> spoil; };
  const Case cases[] = {
      {"q", [&](ArmInput& x) { x.q[3] = nan; }},
      {"q", [&](ArmInput& x) { x.q = kin::JointVector::Zero(5); }},
      {"hand_twist", [&](ArmInput& x) { x.hand_twist[1] = std::numeric_limits<double>::infinity(); }},
      {"hand_twist", [&](ArmInput& x) { x.hand_twist[0] = 1e6; }},
      {"force_twist", [&](ArmInput& x) { x.force_twist[4] = nan; }},
      {"decoupling_twist", [&](ArmInput& x) { x.decoupling_twist[0] = 1e9; }},
      {"obstacles.position_mm", [&](ArmInput& x) { x.obstacle_count = 1; x.obstacles[0] = {Vec3(nan, 0, 0), 10}; }},
      {"obstacles.effective_radius_mm", [&](ArmInput& x) { x.obstacle_count = 1; x.obstacles[0] = {Vec3(1, 2, 3), -5}; }},
      {"axis_mask", [&](ArmInput& x) { x.axis_mask = 0x80; }},
  };
  for (const auto& c : cases) {
    ArmInput bad = in;
    c.spoil(bad);
    EXPECT_STREQ(checkInput(bad, 7, ControllerParams{}.task), c.field);
    const kin::JointVector prev = ctl.previousCommand();
    const auto& cmd = ctl.step(bad, 0.01);
    EXPECT_EQ(cmd.status, StepStatus::BadInput) << c.field;
    EXPECT_TRUE(cmd.qdot.allFinite()) << c.field;
    // Braking toward rest, within the acceleration limits.
    EXPECT_LE(cmd.qdot.norm(), prev.norm() + 1e-12) << c.field;
    ctl.step(in, 0.01);  // recover
  }
  EXPECT_EQ(checkInput(in, 7, ControllerParams{}.task), nullptr);
}

TEST(ArmController, JointMoveReachesTheTarget) {
  const auto model = lwa();
  ArmController ctl(model, ControllerParams{});
  ArmInput in;
  in.q = kin::JointVector::Zero(7);
  in.q[3] = -0.5;
  in.mode = Mode::JointMove;
  in.joint_target = (kin::JointVector(7) << 0.5, -0.8, 0.4, -1.5, 0.2, 0.6, -0.3).finished();
  for (int k = 0; k < 3000; ++k) in.q += ctl.step(in, 0.01).qdot * 0.01;
  EXPECT_LT((in.q - in.joint_target).cwiseAbs().maxCoeff(), 1e-3);
}

// Allocation counter: interposed malloc (counts operator new and Eigen alike).
std::atomic<long> g_allocs{0};
std::atomic<bool> g_count{false};
}  // namespace
extern "C" void* __libc_malloc(std::size_t);
extern "C" void* malloc(std::size_t n) {
  if (g_count.load(std::memory_order_relaxed)) g_allocs.fetch_add(1);
  return __libc_malloc(n);
}
namespace {
TEST(ArmController, StepDoesNotAllocate) {
  const auto model = lwa();
  ArmController ctl(model, ControllerParams{});
  ArmInput in;
  in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
  in.joint_target = in.q;
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kAll6;
  in.hand_twist << 10, 20, -5, 0.05, 0, 0;
  in.obstacle_count = 10;
  kin::ChainData d(model);
  kin::forwardKinematics(model, d, in.q);
  const Vec3 elbow = kin::elbow(model, d);
  for (int j = 0; j < 10; ++j)  // 150-330 mm above the elbow, coming down at 100 mm/s
    in.obstacles[static_cast<std::size_t>(j)] = {elbow + Vec3(10 * j, 0, 150 + 20 * j), 30};
  ctl.step(in, 0.01);
  g_allocs = 0;
  g_count = true;
  int corrected = 0;  // steps through the clearance stage's solver
  for (int k = 0; k < 100; ++k) {
    in.mode = k % 3 == 0 ? Mode::TargetTracking : Mode::HandVelocity;
    const ArmCommand& cmd = ctl.step(in, 0.01);
    corrected += cmd.clearance == ClearanceOutcome::Nullspace || cmd.clearance == ClearanceOutcome::TaskYield;
    in.q += cmd.qdot * 0.01;
    for (int j = 0; j < 10; ++j) in.obstacles[static_cast<std::size_t>(j)].position_mm.z() -= 3.0;  // 300 mm/s: faster than the soft avoidance alone dodges
  }
  g_count = false;
  EXPECT_EQ(g_allocs.load(), 0);
  EXPECT_GT(corrected, 0);
}
}  // namespace
