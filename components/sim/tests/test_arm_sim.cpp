// The simulated arm: exact integration, every excess recorded, braking on a silent command stream.
#include "phri/sim/arm_sim.hpp"
#include "phri/sim/writer_watch.hpp"

#include <gtest/gtest.h>

namespace {
using namespace phri;
using sim::ArmSim;
using sim::FaultKind;

kin::ChainModel lwa() {
  return kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
}

TEST(ArmSim, IntegratesTheCommandedVelocity) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {});
  kin::JointVector v = kin::JointVector::Zero(7);
  v[0] = 0.01;  // within the acceleration step of one period (3.64 rad/s^2 * 10 ms)
  arm.command(v, 0);
  for (int k = 1; k <= 10; ++k) arm.step(0.001, k * 0.001);
  EXPECT_NEAR(arm.q()[0], 0.0001, 1e-15);
  EXPECT_EQ(arm.faultCount(), 0u);
}

TEST(ArmSim, RecordsVelocityAndAccelerationExcess) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {});
  kin::JointVector v = kin::JointVector::Zero(7);
  v[1] = 2.0;  // 2 rad/s: above 52.2 deg/s, and a step far above the acceleration limit
  arm.command(v, 0);
  const auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].kind, FaultKind::JointVelocity);
  EXPECT_EQ(faults[0].joint, 1);
  EXPECT_EQ(faults[1].kind, FaultKind::JointAcceleration);
  // The drive moves within its limits anyway: it ramps at its acceleration limit up to its maximum
  // velocity, never to the 2 rad/s asked for.
  const auto& l = m.limits()[1];
  arm.step(0.001, 0.001);
  EXPECT_NEAR(arm.qdot()[1], l.max_acceleration_rad_s2 * 0.001, 1e-12);
  for (int k = 2; k <= 1000; ++k) {
    if (k % 10 == 0) arm.command(v, k * 0.001);  // still asking for 2 rad/s at 100 Hz
    arm.step(0.001, k * 0.001);
  }
  EXPECT_DOUBLE_EQ(arm.qdot()[1], l.max_velocity_rad_s);
  for (const auto& f : arm.takeFaults()) EXPECT_EQ(f.kind, FaultKind::JointVelocity);  // the ramp itself is no fault
}

TEST(ArmSim, BrakesAtTheAccelerationLimitWhenCommandsStop) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {0.01, 0.02, 1e-6});
  kin::JointVector v = kin::JointVector::Zero(7);
  double t = 0;
  for (int k = 0; k < 30; ++k) {  // ramp joint 1 to 0.9 rad/s within the limits
    v[0] = std::min(0.9, v[0] + 0.03);
    arm.command(v, t);
    for (int s = 0; s < 10; ++s) arm.step(0.001, t += 0.001);
  }
  ASSERT_EQ(arm.faultCount(), 0u);
  const double silent_from = t;
  while (arm.qdot()[0] > 0 && t < silent_from + 2) arm.step(0.001, t += 0.001);
  // At rest within the deadline plus v / a_max.
  const double a = m.limits()[0].max_acceleration_rad_s2;
  EXPECT_LE(t - silent_from, 0.02 + 0.9 / a + 0.002);
  const auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::CommandDeadline);
  EXPECT_TRUE(arm.braking());
}

// Two commands the network delivers together are two periods' steps; after braking on a deadline
// the drives ramp back to the commands at their limits, never faster.
TEST(ArmSim, JudgesStepsOverTheirIntervalAndRampsBackAfterBraking) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {0.01, 0.02, 1e-6});
  const double step = m.limits()[0].max_acceleration_rad_s2 * 0.01;
  kin::JointVector v = kin::JointVector::Zero(7);
  double t = 0;
  for (int k = 0; k < 20; ++k) {
    v[0] += step;
    arm.command(v, t);
    for (int s = 0; s < 10; ++s) arm.step(0.001, t += 0.001);
  }
  v[0] += step;  // this one is delivered late, together with the next: 20.5 ms after the last
  for (int s = 0; s < 9; ++s) arm.step(0.001, t += 0.001);
  v[0] += step;
  arm.command(v, t += 0.0015);
  EXPECT_EQ(arm.faultCount(), 0u);
  // Two steps in one period: an excess.
  v[0] += 2 * step;
  arm.command(v, t + 0.01);
  auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::JointAcceleration);
  t += 0.01;
  // Silent: the drives brake. A command arrives after 50 ms at the old speed: ramp back, not a jump.
  for (int s = 0; s < 50; ++s) arm.step(0.001, t += 0.001);
  ASSERT_TRUE(arm.braking());
  arm.takeFaults();
  const double braked = arm.qdot()[0];
  arm.command(v, t);
  EXPECT_TRUE(arm.rampingBack());
  EXPECT_EQ(arm.qdot()[0], braked);
  double prev = braked;
  int ticks = 0;
  while (arm.rampingBack() && ticks < 1000) {
    arm.step(0.001, t += 0.001);
    EXPECT_LE(arm.qdot()[0] - prev, m.limits()[0].max_acceleration_rad_s2 * 0.001 * (1 + 1e-12));
    prev = arm.qdot()[0];
    ++ticks;
    if (ticks % 10 == 0) arm.command(v, t);  // the stream goes on meanwhile
  }
  EXPECT_FALSE(arm.rampingBack());
  EXPECT_EQ(arm.qdot()[0], v[0]);
  EXPECT_EQ(arm.takeFaults().size(), 0u);
}

TEST(ArmSim, PositionExcessOncePerExcursionAndBadCommandsRefused) {
  const auto m = lwa();
  kin::JointVector q0 = kin::JointVector::Zero(7);
  q0[5] = m.limits()[5].max_rad - 0.001;
  ArmSim arm(m, q0, {});
  kin::JointVector v = kin::JointVector::Zero(7);
  v[5] = 0.02;
  for (int k = 1; k <= 200; ++k) {
    if (k % 10 == 1) arm.command(v, (k - 1) * 0.001);  // a controller at 100 Hz
    arm.step(0.001, k * 0.001);
  }
  auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::JointPosition);
  EXPECT_EQ(faults[0].joint, 5);
  kin::JointVector bad = v;
  bad[2] = NAN;
  EXPECT_FALSE(arm.command(bad, 0.2));
  EXPECT_FALSE(arm.command(kin::JointVector::Zero(5), 0.2));
  faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 2u);
  EXPECT_EQ(faults[0].kind, FaultKind::BadCommand);
  EXPECT_EQ(faults[1].detail, "expected 7 velocities, got 5");
  // The module stopped at its limit though still commanded outward.
  EXPECT_EQ(arm.qdot()[5], 0.0);
  EXPECT_LE(arm.q()[5], m.limits()[5].max_rad + 1e-6);
  // Commanded back inside, it moves again (the last good setpoint held meanwhile).
  v[5] = -0.02;
  for (int k = 201; k <= 300; ++k) {
    if (k % 10 == 1) arm.command(v, (k - 1) * 0.001);
    arm.step(0.001, k * 0.001);
  }
  EXPECT_EQ(arm.qdot()[5], -0.02);
  EXPECT_LT(arm.q()[5], m.limits()[5].max_rad);
}
}  // namespace

namespace {
TEST(WriterWatch, ReportsASecondWriterOncePerRise) {
  phri::sim::WriterWatch w("phri/arm/joint_velocity_command");
  EXPECT_FALSE(w.check(0, 0.0));
  EXPECT_FALSE(w.check(1, 0.1));
  const auto f = w.check(2, 0.2);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->kind, phri::sim::FaultKind::BadCommand);
  EXPECT_EQ(f->detail, "2 writers on phri/arm/joint_velocity_command: commands from more than one controller");
  EXPECT_DOUBLE_EQ(f->t_s, 0.2);
  EXPECT_FALSE(w.check(2, 0.3));  // once
  EXPECT_TRUE(w.check(3, 0.4));   // a third
  EXPECT_FALSE(w.check(1, 0.5));  // back to one
  EXPECT_TRUE(w.check(2, 0.6));   // and a second again
}
}  // namespace

// As the platform's drives: a step that a host stall made late spans the watchdog's instant; the
// modules kept their speed until it and braked after it, as in small steps.
TEST(ArmSim, ALateStepBrakesOnlyFromTheWatchdogsInstant) {
  const auto m = lwa();
  for (const bool dds_event : {false, true}) {
    ArmSim fine(m, kin::JointVector::Zero(7), {0.01, 0.02, 1e-6}), late(m, kin::JointVector::Zero(7), {0.01, 0.02, 1e-6});
    kin::JointVector v = kin::JointVector::Zero(7);
    const double step = 0.5 * m.limits()[0].max_acceleration_rad_s2 * 0.01;
    double t = 0;
    for (int k = 0; k < 20; ++k) {
      v[0] += step;
      for (ArmSim* a : {&fine, &late}) {
        a->command(v, t);
        for (int s = 1; s <= 10; ++s) a->step(0.001, t + s * 0.001);
      }
      t += 0.01;
    }
    t -= 0.01;  // the last command's time; both stepped 10 ms past it
    for (int s = 11; s <= 16; ++s) fine.step(0.001, t + s * 0.001), late.step(0.001, t + s * 0.001);
    if (dds_event) late.commandDeadlineMissed(t + 0.016, 0.018);
    for (int s = 17; s <= 40; ++s) {
      if (dds_event && s == 19) fine.commandDeadlineMissed(t + 0.018, 0.018);
      fine.step(0.001, t + s * 0.001);
    }
    late.step(0.024, t + 0.040);
    ASSERT_TRUE(late.braking());
    const double a = m.limits()[0].max_acceleration_rad_s2, braked_for = dds_event ? 0.022 : 0.020;
    EXPECT_NEAR(late.qdot()[0], v[0] - a * braked_for, 1e-12) << (dds_event ? "DDS event" : "own watchdog");
    EXPECT_NEAR(late.qdot()[0], fine.qdot()[0], 1e-12);
    EXPECT_NEAR(late.q()[0], fine.q()[0], 1e-3);  // one step at its end speed: a h^2 / 2 = 7e-4 rad
  }
}

// Following a driver (an external arm): the measured velocity lags the setpoint by the driver's
// cycle; a command stream within the limits is no fault although each step against the lagging
// measurement reads about twice its size (judged against the measurement, as before, it faulted).
// The driver braked (it refused a command): its modules slow down while the last setpoint stays
// high. The controller continues from the measurement; that step is judged from the nearer of the
// two, a step far from both is still a fault.
TEST(ArmSim, FollowingADriverThatBrakedJudgesFromTheMeasurementToo) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {});
  const double a = m.limits()[3].max_acceleration_rad_s2;
  kin::JointVector cmd = kin::JointVector::Zero(7), measured = kin::JointVector::Zero(7);
  for (int k = 1; k <= 10; ++k) {
    cmd[3] = 0.9 * a * 0.01 * k;
    arm.command(cmd, k * 0.01);
    arm.step(0.01, k * 0.01);
    arm.track(kin::JointVector::Zero(7), measured);
    measured[3] = cmd[3];
  }
  ASSERT_EQ(arm.faultCount(), 0u);
  measured[3] = cmd[3] - 3 * a * 0.01;  // three braking cycles later
  arm.step(0.03, 0.13);
  arm.track(kin::JointVector::Zero(7), measured);
  cmd[3] = measured[3] + 0.9 * a * 0.01;  // resuming from the measurement
  arm.command(cmd, 0.14);
  EXPECT_EQ(arm.faultCount(), 0u);
  cmd[3] += 2.0 * a * 0.01;  // far from the setpoint and the measurement
  arm.command(cmd, 0.15);
  const auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::JointAcceleration);
  EXPECT_NEAR(faults[0].value, 2.0 * a, 1e-9);
}

TEST(ArmSim, FollowingADriverJudgesCommandsAgainstTheLastSetpoint) {
  const auto m = lwa();
  ArmSim arm(m, kin::JointVector::Zero(7), {});
  const double a = m.limits()[3].max_acceleration_rad_s2;  // joint 4: 2.876 rad/s^2
  kin::JointVector cmd = kin::JointVector::Zero(7), measured = kin::JointVector::Zero(7);
  for (int k = 1; k <= 20; ++k) {
    cmd[3] = 0.9 * a * 0.01 * k;  // a ramp at 90 % of the limit
    arm.command(cmd, k * 0.01);
    // As phri-sim's player: each tick steps, then follows the driver, whose modules read back the
    // setpoint before this one.
    for (int s = 1; s <= 10; ++s) {
      arm.step(0.001, k * 0.01 + s * 0.001);
      arm.track(kin::JointVector::Zero(7), measured);
    }
    measured[3] = cmd[3];
  }
  EXPECT_EQ(arm.faultCount(), 0u);
  // A step past the limit is still a fault against the setpoint.
  cmd[3] += 2.0 * a * 0.01;
  arm.command(cmd, 0.21);
  const auto faults = arm.takeFaults();
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].kind, FaultKind::JointAcceleration);
  EXPECT_NEAR(faults[0].value, 2.0 * a, 1e-9);
}
