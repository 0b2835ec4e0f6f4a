#include "phri/sim/neck_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace phri::sim;

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kDt = 0.001;

// Steps until both joints are within 1e-6 rad of the goal and at rest; the time it took.
double settle(NeckSim& n, double pan, double tilt, double limit_s = 10) {
  n.command(pan, tilt);
  double t = 0;
  while (t < limit_s) {
    n.step(kDt), t += kDt;
    const auto& s = n.state();
    if (std::abs(s.pan.angle_rad - pan) < 1e-6 && std::abs(s.tilt.angle_rad - tilt) < 1e-6 && s.pan.speed_rad_s == 0 &&
        s.tilt.speed_rad_s == 0)
      return t;
  }
  return t;
}
}  // namespace

TEST(NeckSim, ALongTurnTakesTheTrapezoidsTimeAndStopsOnTheGoal) {
  NeckSimParams p;  // 120 deg/s, 600 deg/s^2
  NeckSim n(p);
  const double t = settle(n, 90 * kDeg, 0);
  // 0.2 s to reach 120 deg/s (12 deg), 12 deg to stop, 66 deg at full speed: 0.2 + 0.55 + 0.2 s.
  EXPECT_NEAR(t, 0.95, 0.01);
  EXPECT_NEAR(n.state().pan.angle_rad, 90 * kDeg, 1e-6);
  EXPECT_EQ(n.state().tilt.angle_rad, 0.0);
}

TEST(NeckSim, NeverExceedsItsSpeedAccelerationOrRangeUnderRandomCommands) {
  NeckSimParams p;
  NeckSim n(p);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> pan(-200 * kDeg, 200 * kDeg), tilt(-60 * kDeg, 90 * kDeg), hold(0.005, 0.5);
  const double v = p.max_speed_deg_s * kDeg, a = p.max_accel_deg_s2 * kDeg;
  NeckJointState last_pan = n.state().pan, last_tilt = n.state().tilt;
  double max_overshoot = 0;
  for (int c = 0; c < 400; ++c) {
    n.command(pan(rng), tilt(rng));
    for (int k = 0, steps = static_cast<int>(hold(rng) / kDt); k < steps; ++k) {
      n.step(kDt);
      const auto& s = n.state();
      for (auto [now, before] : {std::pair{s.pan, last_pan}, std::pair{s.tilt, last_tilt}}) {
        ASSERT_LE(std::abs(now.speed_rad_s), v + 1e-12);
        ASSERT_LE(std::abs(now.speed_rad_s - before.speed_rad_s), a * kDt + 1e-12);
      }
      max_overshoot = std::max({max_overshoot, s.pan.angle_rad - p.pan_max_deg * kDeg, p.pan_min_deg * kDeg - s.pan.angle_rad,
                                s.tilt.angle_rad - p.tilt_max_deg * kDeg, p.tilt_min_deg * kDeg - s.tilt.angle_rad});
      last_pan = s.pan, last_tilt = s.tilt;
    }
  }
  // Braking from full speed at the acceleration limit may pass the goal by a fraction of a step.
  EXPECT_LE(max_overshoot, a * kDt * kDt);
  EXPECT_GT(n.state().clamped_commands, 100u);
}

TEST(NeckSim, ACommandOutsideTheRangeIsClampedAndCounted) {
  NeckSim n(NeckSimParams{});
  settle(n, 170 * kDeg, -45 * kDeg);
  EXPECT_NEAR(n.state().pan.angle_rad, 150 * kDeg, 1e-6);
  EXPECT_NEAR(n.state().tilt.angle_rad, -30 * kDeg, 1e-6);
  EXPECT_EQ(n.state().clamped_commands, 1u);
}

TEST(NeckSim, ANonFiniteCommandIsIgnoredAndTheNeckBrakesToRest) {
  NeckSimParams p;
  NeckSim n(p);
  n.command(90 * kDeg, 0);
  for (int k = 0; k < 300; ++k) n.step(kDt);  // at full speed now
  ASSERT_NEAR(n.state().pan.speed_rad_s, p.max_speed_deg_s * kDeg, 1e-9);
  const double at = n.state().pan.angle_rad;
  n.command(std::numeric_limits<double>::quiet_NaN(), 0);
  EXPECT_EQ(n.state().ignored_commands, 1u);
  for (int k = 0; k < 400; ++k) n.step(kDt);
  EXPECT_EQ(n.state().pan.speed_rad_s, 0.0);
  // Braked at the acceleration limit: v^2 / (2 a) past where the command was ignored.
  const double v = p.max_speed_deg_s * kDeg, a = p.max_accel_deg_s2 * kDeg;
  EXPECT_NEAR(n.state().pan.angle_rad - at, v * v / (2 * a), 0.01);
  EXPECT_TRUE(std::isfinite(n.state().pan.angle_rad));
}

TEST(NeckSim, ValidateSaysWhatIsWrong) {
  EXPECT_TRUE(NeckSimParams{}.validate().empty());
  NeckSimParams p;
  p.tilt_max_deg = -40, p.max_accel_deg_s2 = 0;
  const auto is = p.validate();
  ASSERT_EQ(is.size(), 2u);
  EXPECT_EQ(is[0].key, "tilt_max_deg");
  EXPECT_EQ(is[0].message, "expected > tilt_min_deg (-30), got -40");
  EXPECT_EQ(is[1].key, "max_accel_deg_s2");
  EXPECT_EQ(is[1].message, "expected a value in (0, 20000], got 0");
}
