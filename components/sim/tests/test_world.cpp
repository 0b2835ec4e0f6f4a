// The ground world, the laser, the platform, the F/T sensor and the human partner of phri-sim.
#include "phri/kinematics/kinematics.hpp"
#include "phri/sim/base_sim.hpp"
#include "phri/sim/ft_sensor.hpp"
#include "phri/sim/laser.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {
using namespace phri;
using namespace phri::sim;

GroundObstacleSpec circle(double x, double y, double r) {
  GroundObstacleSpec o;
  o.shape = sim::GroundShape::Circle;
  o.center_mm = {x, y};
  o.radius_mm = r;
  return o;
}

TEST(Laser, SeesACircleAheadAtItsSurfaceAndNothingElsewhere) {
  World w({circle(1000, 0, 100)});
  Primitives p;
  w.primitivesAt(0, p);
  LaserParams lp;
  lp.noise_sd_mm = 0;
  LaserSim laser(lp);
  std::vector<float> r;
  laser.scan(p, {0, 0, 0}, r);
  ASSERT_EQ(r.size(), 682u);
  EXPECT_NEAR(lp.angleMin(), -119.885 * M_PI / 180, 1e-12);
  // Beam 341 points at +0.176 deg: it meets the circle at 1000 cos a - sqrt(100^2 - (1000 sin a)^2).
  const double a = lp.angleMin() + 341 * lp.angleIncrement();
  EXPECT_NEAR(r[341], 1000 * std::cos(a) - std::sqrt(1e4 - std::pow(1000 * std::sin(a), 2)), 1e-3);  // float
  EXPECT_TRUE(std::isinf(r[0]) && r[0] > 0) << r[0];  // no return: +inf (REP 117)
}

TEST(Laser, TooCloseIsMinusInfinity) {
  World w({circle(110, 0, 100)});
  Primitives p;
  w.primitivesAt(0, p);
  LaserParams lp;
  lp.noise_sd_mm = 0;
  LaserSim laser(lp);
  std::vector<float> r;
  laser.scan(p, {0, 0, 0}, r);
  EXPECT_TRUE(std::isinf(r[341]) && r[341] < 0);
}

// Ray-casting against marching along the ray by the signed distance (sphere tracing): two
// independent formulations, over random worlds of circles, boxes and walls.
TEST(Laser, RayCastAgreesWithSphereTracingOnRandomWorlds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0;
  for (int world = 0; world < 200; ++world) {
    std::vector<GroundObstacleSpec> obs;
    for (int i = 0; i < 6; ++i) {
      GroundObstacleSpec o;
      o.center_mm = {2000 * u(rng), 2000 * u(rng)};
      const int k = i % 3;
      if (k == 0) o = circle(o.center_mm[0], o.center_mm[1], 50 + 200 * std::abs(u(rng)));
      if (k == 1) o.shape = sim::GroundShape::Box, o.size_mm = {100 + 400 * std::abs(u(rng)), 100 + 400 * std::abs(u(rng))}, o.yaw_deg = 180 * u(rng);
      if (k == 2) o.shape = sim::GroundShape::Wall, o.from_mm = o.center_mm, o.to_mm = {o.center_mm[0] + 800 * u(rng), o.center_mm[1] + 800 * u(rng)}, o.thickness_mm = 20 + 80 * std::abs(u(rng));
      obs.push_back(o);
    }
    World w(obs);
    Primitives p;
    w.primitivesAt(0, p);
    const Vec2 origin(2500 * u(rng), 2500 * u(rng));
    if (signedDistance(p, origin) <= 1) continue;
    for (int ray = 0; ray < 20; ++ray) {
      const double a = M_PI * u(rng);
      const Vec2 dir(std::cos(a), std::sin(a));
      const double cast = castRay(p, origin, dir, 8000);
      double s = 0, march = std::numeric_limits<double>::infinity();
      for (int it = 0; it < 10000 && s < 8000; ++it) {
        const double d = signedDistance(p, origin + s * dir);
        if (d < 1e-7) { march = s; break; }
        s += d;
      }
      if (std::isinf(cast)) {
        EXPECT_TRUE(std::isinf(march)) << "world " << world << " ray " << ray << ": march hit at " << march;
      } else {
        ++hits;
        EXPECT_NEAR(cast, march, 1e-4) << "world " << world << " ray " << ray;
      }
    }
  }
  EXPECT_GT(hits, 500);
}

TEST(World, ObstaclesAppearMoveAndVanishOnSchedule) {
  auto o = circle(0, 0, 100);
  o.velocity_mm_s = {100, 0};
  o.appear_s = 1;
  o.vanish_s = 3;
  World w({o});
  Primitives p;
  w.primitivesAt(0.5, p);
  EXPECT_EQ(p.size(), 0u);
  w.primitivesAt(2, p);
  ASSERT_EQ(p.capsules.size(), 1u);
  EXPECT_DOUBLE_EQ(p.capsules[0].a.x(), 100);
  w.primitivesAt(3, p);
  EXPECT_EQ(p.size(), 0u);
}

TEST(World, ScenarioErrorsNameFileLineAndKey) {
  const auto load = [](const std::string& text) {
    return config::loadNode<GroundObstacleSpec>(config::parseString(text, "world.yaml"), "world.yaml");
  };
  try {
    load("shape: circle\ncenter_mm: [0, 0]\n");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "world.yaml:1: radius_mm: missing required key");
  }
  try {
    load("shape: circle\ncenter_mm: [0, 0]\nradius_mm: 10\nappear_s: 5\nvanish_s: 2\n");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "world.yaml:5: vanish_s: expected after appear_s (5), got 2");
  }
  try {
    load("shape: blob\n");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "world.yaml:1: shape: expected circle, box or wall, got 'blob'");
  }
}

TEST(BaseSim, DifferentialDriveFollowsTheArcExactly) {
  BaseParams bp;
  BaseSim base(bp, {0, 0, 0});
  Primitives none;
  // Ramp to v = 200 mm/s, w = 0.2 rad/s (within the acceleration limits), then hold.
  double t = 0;
  for (int k = 1; k <= 100; ++k) {
    t = k * 0.02;
    base.command({200.0 * std::min(1.0, k / 50.0), 0, 0.2 * std::min(1.0, k / 50.0)}, t);
    for (int s = 0; s < 20; ++s) base.step(0.001, t + (s + 1) * 0.001 - 0.02 + 0.02, none);
  }
  EXPECT_EQ(base.faultCount(), 0u);
  EXPECT_NEAR(base.twist().vx_mm_s, 200, 1e-9);
  EXPECT_NEAR(base.twist().wz_rad_s, 0.2, 1e-12);
  // On a circle of radius v / w = 1000 mm about (0, 1000) once at speed.
  const Pose2& q = base.pose();
  EXPECT_NEAR(std::hypot(q.x_mm, q.y_mm - 1000), 1000, 2.0);
  EXPECT_NEAR(base.odometry().x_mm, q.x_mm, 1e-9);  // no slip configured
}

TEST(BaseSim, RecordsExcessAndRefusesLateralMotion) {
  BaseSim base(BaseParams{}, {0, 0, 0});
  EXPECT_FALSE(base.command({0, 50, 0}, 0));  // lateral on a differential drive
  base.command({2000, 0, 0}, 0.02);             // 20 rad/s per wheel > 8, and a step too large
  const auto f = base.takeFaults();
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].kind, FaultKind::BadCommand);
  EXPECT_EQ(f[1].kind, FaultKind::WheelVelocity);
  EXPECT_EQ(f[2].kind, FaultKind::WheelAcceleration);
}

TEST(BaseSim, CollisionIsAFaultOncePerContact) {
  World w({circle(600, 0, 100)});
  Primitives p;
  w.primitivesAt(0, p);
  BaseSim base(BaseParams{}, {0, 0, 0});
  double t = 0;
  for (int k = 0; k < 300; ++k) {
    t += 0.02;
    base.command({std::min(400.0, 20.0 * k), 0, 0}, t);
    for (int s = 0; s < 20; ++s) base.step(0.001, t, p);
  }
  const auto f = base.takeFaults();
  int collisions = 0;
  for (const auto& x : f) collisions += x.kind == FaultKind::PlatformCollision;
  EXPECT_EQ(collisions, 1);  // it drove on through: one contact, one fault
  EXPECT_GT(base.clearance(), 0);
}

TEST(BaseSim, BrakesToRestWhenCommandsStop) {
  BaseSim base(BaseParams{}, {0, 0, 0});
  Primitives none;
  double t = 0;
  for (int k = 1; k <= 60; ++k) {
    t = k * 0.02;
    base.command({std::min(400.0, 20.0 * k), 0, 0}, t);
    for (int s = 0; s < 20; ++s) base.step(0.001, t, none);
  }
  const double v0 = base.twist().vx_mm_s;
  for (int s = 1; s <= 1000; ++s) base.step(0.001, t + s * 0.001, none);
  EXPECT_TRUE(base.braking());
  EXPECT_EQ(base.twist().vx_mm_s, 0.0);
  // at 12 rad/s^2 per wheel: 1200 mm/s^2, so v0 / a + the deadline.
  EXPECT_GT(v0, 399);
}

TEST(BaseSim, HolonomicMovesSideways) {
  BaseParams bp;
  bp.kind = sim::DriveKind::Holonomic;
  BaseSim base(bp, {0, 0, M_PI / 2});
  Primitives none;
  for (int k = 1; k <= 50; ++k) {
    base.command({0, std::min(200.0, 10.0 * k), 0}, k * 0.02);
    for (int s = 0; s < 20; ++s) base.step(0.001, k * 0.02, none);
  }
  EXPECT_EQ(base.faultCount(), 0u);
  EXPECT_LT(base.pose().x_mm, -100);  // platform y points to world -x at yaw 90 deg
  EXPECT_NEAR(base.pose().y_mm, 0, 1e-9);
}

TEST(FtSensor, PitchChangesTheBaseFrameZForceByAboutTenNewtons) {
  FtSensorParams p;
  p.noise_force_n = 0;
  p.offset = {};  // the plate alone
  FtSensorSim s(p);
  const auto zForceInBase = [&](double roll, double pitch) {
    const kin::Mat3 R = kin::rotationFromRpy(roll, pitch, 0.3);
    const Wrench w = s.mean(R, Wrench::Zero());
    return (R * w.head<3>()).z();
  };
  const double down = zForceInBase(0, M_PI / 2), up = zForceInBase(0, -M_PI / 2);
  EXPECT_NEAR(std::abs(down - up), 2 * 0.5 * 9.81, 1e-9);  // Fig 5.2: the plate, about 10 N
}

TEST(FtSensor, RollMattersThroughTheSensorsAsymmetry) {
  FtSensorParams p;
  p.noise_force_n = 0;
  FtSensorSim s(p);
  const auto inBase = [&](double roll, double pitch) {
    const kin::Mat3 R = kin::rotationFromRpy(roll, pitch, 0.3);
    const Wrench w = s.mean(R, Wrench::Zero());
    Wrench b;
    b << R * w.head<3>(), R * w.tail<3>();
    return b;
  };
  const Wrench d = inBase(1.0, 0.2) - inBase(-1.2, 0.2);
  EXPECT_GT(std::abs(d[2]), 0.5);   // Fig 5.2: 1-2 N along roll
  EXPECT_GT(std::abs(d[3]), 0.01);  // and the torques
}

TEST(FtSensor, ClipsAndFlagsSaturation) {
  FtSensorSim s(FtSensorParams{});
  Wrench ext = Wrench::Zero();
  ext[2] = 500;
  const Wrench w = s.read(kin::Mat3::Identity(), ext, 0.01);
  EXPECT_TRUE(s.saturated(w));
  EXPECT_DOUBLE_EQ(w[2], 200);
}

TEST(Human, WalksThePathAndPullsWithABoundedForce) {
  HumanSpec h;
  h.path_mm = {{0, 0}, {1000, 0}, {1000, 1000}};
  h.speed_mm_s = 500;
  EXPECT_NEAR(h.handAt(1.0).x(), 500, 1e-12);
  EXPECT_NEAR(h.handAt(3.0).y(), 500, 1e-12);
  EXPECT_NEAR(h.handAt(100).y(), 1000, 1e-12);
  Eigen::Vector3d vh;
  const Eigen::Vector3d ph = h.handAt(1.0, &vh);
  const Eigen::Vector3d f = h.pull(ph, vh, Eigen::Vector3d(-5000, 0, 900), Eigen::Vector3d::Zero());
  EXPECT_NEAR(f.norm(), h.max_force_n, 1e-9);
  EXPECT_GT(f.x(), 0);
  // Below the limit: the spring-damper itself.
  const Eigen::Vector3d g = h.pull(ph, vh, ph - Eigen::Vector3d(10, 0, 0), vh);
  EXPECT_NEAR(g.x(), h.stiffness_n_mm * 10, 1e-12);
  EXPECT_NEAR(g.y(), 0, 1e-12);
  // Taken by the hand at the grip: the person's hand starts there and moves as the path does.
  const Eigen::Vector3d grip(100, 200, 900);
  EXPECT_NEAR((h.handFrom(grip, 0, &vh) - grip).norm(), 0, 1e-12);
  EXPECT_NEAR((h.handFrom(grip, 1.0, &vh) - grip).x(), 500, 1e-12);
}

// At the path's end the person stands; with stand_fade_s their pull fades (they hold the hand), by
// default it does not (they go on pulling toward where they stand).
TEST(Human, StandingThePullFadesWithStandFade) {
  HumanSpec h;
  h.path_mm = {{0, 0}, {1000, 0}};
  h.speed_mm_s = 500, h.start_s = 1;
  ASSERT_DOUBLE_EQ(h.stopsAt(), 3.0);
  EXPECT_EQ(h.pullFactor(10), 1.0);
  h.stand_fade_s = 0.2;
  EXPECT_EQ(h.pullFactor(2.9), 1.0);
  EXPECT_EQ(h.pullFactor(3.0), 1.0);
  EXPECT_NEAR(h.pullFactor(3.2), std::exp(-1.0), 1e-12);
  EXPECT_NEAR(h.pullFactor(4.0), std::exp(-5.0), 1e-12);
  h.stand_fade_s = -1;
  const auto is = h.validate();
  ASSERT_EQ(is.size(), 1u);
  EXPECT_EQ(is[0].key, "stand_fade_s");
  EXPECT_EQ(is[0].message, "expected >= 0, got -1");
}

TEST(Pose2, FramesRoundTripAndTurnWithTheYaw) {
  Pose2 p{1000, -500, 0.7};
  const Eigen::Vector3d x0(300, -200, 150);
  EXPECT_NEAR((p.pointToBase(p.pointToWorld(x0, 1000), 1000) - x0).norm(), 0, 1e-9);
  EXPECT_NEAR((p.vectorToBase(p.vectorToWorld(x0)) - x0).norm(), 0, 1e-12);
  const Pose2 quarter{0, 0, M_PI / 2};
  EXPECT_NEAR((quarter.vectorToWorld(Eigen::Vector3d(1, 0, 0)) - Eigen::Vector3d(0, 1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((quarter.pointToWorld(Eigen::Vector3d(1, 0, 0), 1000) - Eigen::Vector3d(0, 1, 1000)).norm(), 0, 1e-12);
}
}  // namespace

// A host stall holds the simulator up and its next step spans the drives' watchdog: they kept the
// setpoint until the watchdog fired and braked only after it, as in small steps (found in a soak
// beside a build: braking over the whole late step made the drives slower than any odometry said,
// and the controller's resumption from the measured speed then asked more than 12 rad/s^2).
TEST(BaseSim, ALateStepBrakesOnlyFromTheWatchdogsInstant) {
  for (const bool dds_event : {false, true}) {
    BaseSim fine(BaseParams{}, {0, 0, 0}), late(BaseParams{}, {0, 0, 0});
    Primitives none;
    double t = 0;
    for (int k = 1; k <= 30; ++k) {  // up to 300 mm/s within the limits
      t = k * 0.02;
      for (BaseSim* b : {&fine, &late}) {
        b->command({10.0 * k, 0, 0}, t);
        for (int s = 1; s <= 20; ++s) b->step(0.001, t + s * 0.001, none);
      }
    }
    // Silent from t: 31 ms in small steps for both, then 29 ms in one step for one of them.
    for (int s = 1; s <= 31; ++s) fine.step(0.001, t + s * 0.001, none), late.step(0.001, t + s * 0.001, none);
    if (dds_event) late.commandDeadlineMissed(t + 0.031, 0.035);  // the event fired while it was held
    for (int s = 32; s <= 60; ++s) {
      if (dds_event && s == 36) fine.commandDeadlineMissed(t + 0.035, 0.035);
      fine.step(0.001, t + s * 0.001, none);
    }
    late.step(0.029, t + 0.060, none);
    ASSERT_TRUE(late.braking());
    const double braked_for = dds_event ? 0.025 : 0.020;
    EXPECT_NEAR(late.twist().vx_mm_s, 300 - 1200 * braked_for, 1e-9) << (dds_event ? "DDS event" : "own watchdog");
    EXPECT_NEAR(late.twist().vx_mm_s, fine.twist().vx_mm_s, 1e-9);
    // The pose: one step integrates at its end speed (semi-implicit): a h^2 / 2 short (0.24-0.38 mm).
    EXPECT_NEAR(late.pose().x_mm, fine.pose().x_mm, 0.55 * 1200 * braked_for * braked_for);
  }
}

// A late simulator applies its commands later than they were sent, and may skip some: the step
// between two it applies is judged over the time between their writing when that is longer (seen
// in a soak: the simulator starved 100 ms while base control braked smoothly at its limits; the
// commands it then applied 17 ms apart were 60 ms apart when written).
TEST(BaseSim, JudgesACommandsStepOverTheTimeBetweenItsWritingWhenLonger) {
  for (const bool excess : {false, true}) {
    BaseSim base(BaseParams{}, {0, 0, 0});
    Primitives none;
    const double a = 1200;  // mm/s^2: 12 rad/s^2 on 100 mm wheels
    double t = 0;
    for (int k = 1; k <= 25; ++k) {  // up to 200 mm/s, on time
      t = k * 0.02;
      base.command({std::min(200.0, 10.0 * k), 0, 0}, t, 100 + t);
      for (int s = 1; s <= 20; ++s) base.step(0.001, t + s * 0.001, none);
    }
    ASSERT_EQ(base.faultCount(), 0u);
    // Applied 20 ms after the last, three 20 ms steps of 0.9 a lower: written 60 ms after it (the
    // two between were skipped), or 20 ms after it (an excess).
    base.command({200 - 3 * 0.9 * a * 0.02, 0, 0}, t + 0.02, 100 + t + (excess ? 0.02 : 0.06));
    EXPECT_EQ(base.faultCount(), excess ? 2u : 0u) << (excess ? "three steps in 20 ms" : "three steps in 60 ms");
  }
}
