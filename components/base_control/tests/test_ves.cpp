// The Virtual Elastic System and the dynamical-systems repulsion (chapter 6): the arm parameters,
// the signs and asymmetry of the repulsion, the springs' response, the hard stage and bad input.
#include "phri/base_control/drive_follow.hpp"
#include "phri/base_control/resume_after_gap.hpp"
#include "phri/base_control/ves.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

namespace {
using namespace phri;
using namespace phri::base;

ArmPoints comfortable() {  // the LWA at q = [-20, -50, 0, -70, 0, -30, 0] deg (phi1 = 130 deg)
  return {Vec3(284, -594, -103), Vec3(585, -409, -213), Vec3(708, -184, -258)};
}

// A scan with one reading per beam from `fill`, over the URG-04LX's 682 beams.
struct Scan {
  std::vector<float> r = std::vector<float>(682, std::numeric_limits<float>::infinity());
  double inc = 239.77 / 681 * M_PI / 180, a0 = -0.5 * 239.77 * M_PI / 180;
  Ranges view(bool fresh = true) const { return {r.data(), static_cast<int>(r.size()), a0, inc, {}, fresh}; }
  int beam(double angle_rad) const { return static_cast<int>(std::lround((angle_rad - a0) / inc)); }
};

TEST(VesGeometry, Phi1L2Phi3FromTheArmPoints) {
  const ArmPoints down{Vec3(0, -340, -395), Vec3(0, -340, -765), Vec3(0, -340, -1025)};
  EXPECT_NEAR(phi1Of(down, 340), M_PI / 2, 1e-12);  // upper arm hanging: 90 deg from SB
  EXPECT_NEAR(l2Of(down, 340), 765, 1e-9);
  ArmPoints back = down;
  back.elbow = Vec3(-100, -340 - 300, -200);  // elbow behind (x_E < 0): the 2 pi branch of Eq 6.6
  EXPECT_GT(phi1Of(back, 340), M_PI);
  const ArmPoints c = comfortable();
  EXPECT_NEAR(phi1Of(c, 340) * 180 / M_PI, 130.0, 0.1);
  EXPECT_NEAR(l2Of(c, 340), 626.8, 1.0);  // points rounded to the mm
  // Eq 6.34: arccos(WE . WH / (L_WE L_WH)), side from (WE x WH)_z.
  const ArmPoints ccw{Vec3(-100, 0, 0), Vec3(0, 0, 0), Vec3(0, -50, 0)};  // (WE x WH)_z > 0
  const ArmPoints cw{Vec3(-100, 0, 0), Vec3(0, 0, 0), Vec3(0, 50, 0)};    // < 0
  EXPECT_NEAR(phi3Of(ccw), M_PI / 2, 1e-12);
  EXPECT_NEAR(phi3Of(cw), 3 * M_PI / 2, 1e-12);
  EXPECT_NEAR(phi3Of(c) * 180 / M_PI, 210.0, 0.5);  // the default phi3 rest is this pose's
}

TEST(Repulsion, SignsAndTheShoulderSideAsymmetry) {
  DsParams p;
  const auto at = [&](double angle_deg, float range) {
    Scan s;
    s.r[static_cast<std::size_t>(s.beam(angle_deg * M_PI / 180))] = range;
    return repulsion(p, 340, s.view());
  };
  const Repulsion left = at(40, 800), right = at(-40, 800), ahead = at(0, 800);
  EXPECT_LT(left.m1, 0);   // obstacle on the left: turn right (Eq 6.22-6.23)
  EXPECT_GT(right.m1, 0);
  EXPECT_GT(ahead.f2, 0);  // ahead: pushed back (L2 grows, the platform lags)
  EXPECT_LT(left.fy, 0);   // Eq 6.29: pushed to the right
  EXPECT_GT(std::abs(right.m1), std::abs(left.m1));  // Eq 6.25: the shoulder side reaches further
  EXPECT_GT(at(0, 400).f2, ahead.f2);  // nearer pushes harder
}

// The force against the way to the hand (phri's f_way): F2's pushes projected on the hand's direction.
// The live transport's standstill: the platform at (1683, 656) mm, yaw 1.80 rad, beside the boxes'
// left part (x 2250-2350, y 550-1050, their end behind its side), the hand beyond them at (2792,
// 1035). Along the heading F2 is negative; against the way to the hand the boxes push hard.
TEST(Repulsion, AgainstTheWayToTheHandSeesABlockBesideOrBehind) {
  DsParams p;
  const double px = 1683, py = 656, yaw = 1.80;
  const std::vector<std::array<double, 4>> faces{{2250, 550, 2250, 1050}, {2250, 550, 2350, 550}, {2250, 1050, 2350, 1050}};
  Scan s;
  for (std::size_t b = 0; b < s.r.size(); ++b) {
    const double a = yaw + s.a0 + static_cast<double>(b) * s.inc, dx = std::cos(a), dy = std::sin(a);
    for (const auto& f : faces) {  // ray against segment
      const double ex = f[2] - f[0], ey = f[3] - f[1], den = dx * ey - dy * ex;
      if (std::abs(den) < 1e-12) continue;
      const double r = ((f[0] - px) * ey - (f[1] - py) * ex) / den, u = ((f[0] - px) * dy - (f[1] - py) * dx) / den;
      if (r > 0 && u >= 0 && u <= 1 && r < s.r[b]) s.r[b] = static_cast<float>(r);
    }
  }
  const double hx = 2792 - px, hy = 1035 - py;
  const double way = std::atan2(-std::sin(yaw) * hx + std::cos(yaw) * hy, std::cos(yaw) * hx + std::sin(yaw) * hy);
  const Repulsion r = repulsion(p, 340, s.view(), nullptr, way);
  EXPECT_LT(r.f2, 0);  // the boxes' end behind the platform's side: "pushed forward"
  EXPECT_GT(r.f_way, 150);  // over f2_high: blocked
  // Along the heading it is F2; with no direction it is 0.
  EXPECT_NEAR(repulsion(p, 340, s.view(), nullptr, 0.0).f_way, r.f2, 1e-9 * std::abs(r.f2));
  EXPECT_EQ(repulsion(p, 340, s.view()).f_way, 0.0);
  EXPECT_EQ(repulsion(p, 340, s.view()).f2, r.f2);
  std::printf("beside the boxes: F2 %.1f, against the way to the hand %.1f\n", r.f2, r.f_way);
}

TEST(Repulsion, BadRangesAreHandledAsDocumented) {
  DsParams p;
  Scan s;
  s.r[10] = std::nanf("");
  s.r[20] = 0.0f;
  s.r[30] = -5.0f;
  const Repulsion none = repulsion(p, 340, s.view());
  EXPECT_EQ(none.invalid, 3);  // NaN, zero and negative: ignored and counted
  EXPECT_EQ(none.f2, 0.0);
  s.r[341] = -std::numeric_limits<float>::infinity();  // closer than range_min: as at the laser
  EXPECT_GT(repulsion(p, 340, s.view()).f2, 0.9 * p.kappa);
}

// The platform as the VES sees it: a change of phi1 follows the platform's turn one to one.
TEST(VesSpring, CriticallyDampedReturnWithoutOvershootAndZeroAtTheLimit) {
  VesParams p;
  VesController ves(p);
  Scan empty;
  ArmPoints a = comfortable();
  // Rotate the elbow about the shoulder so that phi1 = rest + 20 deg, then let the platform turn
  // it back: phi1 moves by the platform's yaw (the arm keeps the hand in the world).
  const Vec3 S(0, -340, 0);
  double phi1 = phi1Of(a, 340) + 20 * M_PI / 180;
  double min_phi1 = 1e9, max_rate = 0;
  for (int k = 0; k < 1000; ++k) {
    const double angle = phi1 - phi1Of(a, 340);
    Eigen::AngleAxisd rot(-angle, Vec3::UnitZ());  // about the vertical through S
    ArmPoints b = a;
    b.elbow = S + rot * (a.elbow - S);
    const BaseCommand& c = ves.step(b, empty.view(), 0.02);
    phi1 += c.wz_rad_s * 0.02;
    min_phi1 = std::min(min_phi1, phi1);
    max_rate = std::max(max_rate, std::abs(c.wz_rad_s));
  }
  EXPECT_NEAR(phi1, p.phi1.rest, 1e-3);
  EXPECT_GT(min_phi1, p.phi1.rest - 1e-3);  // no overshoot
  EXPECT_LE(max_rate, p.max_yaw_rate_rad_s + 1e-12);
}

TEST(VesSpring, DecouplingTwistIsThePlatformMotionAtTheHand) {
  VesController ves(VesParams{});
  Scan empty;
  ArmPoints a = comfortable();
  a.wrist = a.wrist + Vec3(60, 0, 0);  // L2 long: the platform moves forward
  BaseCommand c;
  for (int k = 0; k < 20; ++k) c = ves.step(a, empty.view(), 0.02);
  ASSERT_GT(c.vx_mm_s, 0);
  EXPECT_NEAR(c.decoupling[0], c.vx_mm_s - c.wz_rad_s * a.hand.y(), 1e-12);  // Eq 6.21
  EXPECT_NEAR(c.decoupling[1], c.wz_rad_s * a.hand.x(), 1e-12);
  EXPECT_EQ(c.decoupling[5], c.wz_rad_s);
}

// The wrist 60 mm ahead of its rest (L2 stretched): 2 s of VES steps drive the platform forward.
ArmPoints stretchedAhead() {
  ArmPoints a = comfortable();
  a.wrist = a.wrist + Vec3(60, 0, 0);
  return a;
}
double driveForward(VesController& ves, const ArmPoints& a, const Scan& scan) {
  double v = 0;
  for (int k = 0; k < 100; ++k) v = ves.step(a, scan.view(), 0.02).vx_mm_s;
  return v;
}

TEST(VesSafety, AStaleScanStopsThePlatformWithinItsDeceleration) {
  VesParams p;
  VesController ves(p);
  Scan empty;
  const ArmPoints a = stretchedAhead();
  double v = driveForward(ves, a, empty);
  ASSERT_GT(v, 50);
  int steps = 0;
  while (v > 0 && steps < 1000) {
    const BaseCommand& c = ves.step(a, empty.view(false), 0.02);
    EXPECT_TRUE(c.stopped);
    EXPECT_GE(c.vx_mm_s, v - p.max_acceleration_mm_s2 * 0.02 - 1e-9);
    v = c.vx_mm_s;
    ++steps;
  }
  EXPECT_EQ(v, 0.0);
  EXPECT_TRUE(ves.state().scan_stale);
  // A non-finite arm point stops it too.
  ArmPoints bad = a;
  bad.hand.x() = std::nan("");
  EXPECT_TRUE(ves.step(bad, empty.view(), 0.02).stopped);
}

// An arm that does not follow (it yielded to an obstacle) and a hand nobody holds each bring the
// platform to rest within its deceleration, and the VES drives again once the arm follows.
TEST(VesSafety, AnArmThatDoesNotFollowOrAHandNobodyHoldsStopsThePlatform) {
  for (const bool not_following : {true, false}) {
    VesParams p;
    VesController ves(p);
    Scan empty;
    const ArmPoints a = stretchedAhead();
    double v = driveForward(ves, a, empty);
    ASSERT_GT(v, 50);
    ArmPoints b = a;
    (not_following ? b.following : b.led) = false;
    int steps = 0;
    while (v > 0 && steps < 1000) {
      const BaseCommand& c = ves.step(b, empty.view(), 0.02);
      EXPECT_GE(c.vx_mm_s, v - p.max_acceleration_mm_s2 * 0.02 - 1e-9);
      EXPECT_FALSE(c.stopped);  // not a fault stop: the VES holds, nothing is wrong with its inputs
      v = c.vx_mm_s;
      ++steps;
    }
    EXPECT_EQ(v, 0.0);
    EXPECT_EQ(ves.state().held_for_arm, not_following);
    EXPECT_EQ(ves.state().not_led, !not_following);
    for (int k = 0; k < 50; ++k) v = ves.step(a, empty.view(), 0.02).vx_mm_s;
    EXPECT_GT(v, 10);
  }
}

// The person's hand at a place in the world (x, y mm) as the arm holds it: in frame {0} of a
// platform at the pose its own commands reached (the dead reckoning the VES keeps).
struct HeldHand {
  DeadReckoning pose;
  double step(VesController& ves, ArmPoints& a, const Scan& scan, double world_x_mm, double world_y_mm, double dt) {
    const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad), dx = world_x_mm - pose.x_mm, dy = world_y_mm - pose.y_mm;
    a.hand.x() = c * dx + s * dy, a.hand.y() = -s * dx + c * dy;
    const BaseCommand& cmd = ves.step(a, scan.view(), dt);
    pose.move(cmd.vx_mm_s, cmd.vy_mm_s, cmd.wz_rad_s, dt);
    return cmd.vx_mm_s;
  }
};

// A pull of the hand faster than a walk while the hand keeps its place in the world (the person's
// grip as the platform starts under them during the compact-to-ready recovery, live on a loaded
// host, lasted longer than walk_s) is no walk: standing still after it does not stop the platform.
// A walk is faster than walk_speed_mm_s for walk_s, the hand moving walk_mm in the world: a
// shorter one, in time or in distance, is none either.
TEST(VesSafety, APullUnderAStillPersonIsNoWalkToStopAfter) {
  VesParams p;
  Scan empty;
  const double dt = 0.02, speed = 120;
  struct Case {
    double pull_s, hand_speed_mm_s;
    bool walk;
  };
  const double for_distance_s = p.person_stop.walk_mm / speed;
  ASSERT_GT(for_distance_s, p.person_stop.walk_s);
  for (const Case& c : {Case{2.0, 0, false}, Case{p.person_stop.walk_s - 0.1, speed, false}, Case{for_distance_s - 0.1, speed, false},
                        Case{for_distance_s + 0.1, speed, true}}) {
    VesController ves(p);
    HeldHand held;
    ArmPoints a = stretchedAhead();
    const double x0 = a.hand.x(), y0 = a.hand.y();
    a.led_speed_mm_s = 0;
    for (int k = 0; k < 10; ++k) held.step(ves, a, empty, x0, y0, dt);
    ASSERT_GT(held.pose.x_mm, 0);  // the VES restores the posture: the platform moves under the still hand
    a.led_speed_mm_s = speed;
    double x = x0;
    for (int k = 0; k < static_cast<int>(std::lround(c.pull_s / dt)); ++k) held.step(ves, a, empty, x += c.hand_speed_mm_s * dt, y0, dt);
    a.led_speed_mm_s = 2;
    for (int k = 0; k < 50; ++k) held.step(ves, a, empty, x, y0, dt);
    EXPECT_EQ(ves.state().person_stopped, c.walk) << c.pull_s << " s at " << c.hand_speed_mm_s << " mm/s";
  }
}

// A person who walked and then stands still (the hand commanded slower than still_speed_mm_s for
// still_s) brings the platform to rest within its deceleration, though the arm's posture is still
// away from its rest; it stays there until they walk again. Before their first walk the VES
// restores the posture (Fig 6.7), and taking the hand again starts that anew.
TEST(VesSafety, APersonWhoWalkedAndStandsStillStopsThePlatform) {
  VesParams p;
  VesController ves(p);
  Scan empty;
  ArmPoints a = stretchedAhead();
  a.led_speed_mm_s = 300;
  double v = driveForward(ves, a, empty);
  ASSERT_GT(v, 50);
  EXPECT_FALSE(ves.state().person_stopped);
  a.led_speed_mm_s = 5;  // the person stands; the arm is still stretched
  const int detect = static_cast<int>(std::ceil(p.person_stop.still_s / 0.02));
  for (int k = 0; k < detect - 1; ++k) {
    v = ves.step(a, empty.view(), 0.02).vx_mm_s;
    EXPECT_FALSE(ves.state().person_stopped) << k;
  }
  int steps = 0;
  do {
    const BaseCommand& c = ves.step(a, empty.view(), 0.02);
    EXPECT_TRUE(ves.state().person_stopped);
    EXPECT_FALSE(c.stopped);  // not a fault stop
    EXPECT_GE(c.vx_mm_s, v - p.max_acceleration_mm_s2 * 0.02 - 1e-9);
    v = c.vx_mm_s;
  } while (v > 0 && ++steps < 1000);
  EXPECT_EQ(v, 0.0);
  a.led_speed_mm_s = 25;  // a slow drift of the hand, between still and walking: still at rest
  for (int k = 0; k < 100; ++k) EXPECT_EQ(ves.step(a, empty.view(), 0.02).vx_mm_s, 0.0);
  a.led_speed_mm_s = 300;  // walks again
  EXPECT_GT(driveForward(ves, a, empty), 50);
  // Let go and taken again: the person has not walked since, so the VES restores the posture.
  a.led = false;
  for (int k = 0; k < 100; ++k) ves.step(a, empty.view(), 0.02);
  a.led = true, a.led_speed_mm_s = 0;
  EXPECT_GT(driveForward(ves, a, empty), 50);
  EXPECT_FALSE(ves.state().person_stopped);
  // Unknown speed (NaN: no hand twist received) or detection off: no stop detected.
  for (const bool enabled : {true, false}) {
    VesParams q;
    q.person_stop.enabled = enabled;
    VesController w(q);
    ArmPoints b = stretchedAhead();
    b.led_speed_mm_s = enabled ? std::numeric_limits<double>::quiet_NaN() : 300.0;
    driveForward(w, b, empty);
    b.led_speed_mm_s = enabled ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    EXPECT_GT(driveForward(w, b, empty), 50);
    EXPECT_FALSE(w.state().person_stopped);
  }
}

// The arm reports the led hand beyond its reach for after_s: the person is told to slow down and,
// on open floor, the platform goes at its top speed in the springs' direction; the advice holds for
// hold_s after the last report, and not once nobody holds the hand.
TEST(VesOutwalked, TheArmBeyondItsReachMeansSlowDownAndTopSpeed) {
  VesParams p;
  VesController ves(p);
  Scan empty;
  ArmPoints a = stretchedAhead();
  a.led_speed_mm_s = 400;
  const double before = driveForward(ves, a, empty);
  ASSERT_GT(before, 50);
  ASSERT_LT(before, p.max_speed_mm_s - 50);
  EXPECT_EQ(ves.state().advice, Advice::None);
  a.beyond_reach = true;
  const int after = static_cast<int>(std::ceil(p.outwalked.after_s / 0.02));
  for (int k = 0; k < after - 1; ++k) {
    ves.step(a, empty.view(), 0.02);
    EXPECT_FALSE(ves.state().outwalked) << k;
  }
  double v = 0;
  for (int k = 0; k < 100; ++k) {
    v = ves.step(a, empty.view(), 0.02).vx_mm_s;
    EXPECT_TRUE(ves.state().outwalked);
    EXPECT_EQ(ves.state().advice, Advice::SlowDown);
  }
  EXPECT_NEAR(v, p.max_speed_mm_s, 1e-9);
  a.beyond_reach = false;  // the report stops: the advice holds for hold_s
  const int hold = static_cast<int>(std::floor(p.outwalked.hold_s / 0.02));
  for (int k = 0; k < hold - 1; ++k) {
    ves.step(a, empty.view(), 0.02);
    EXPECT_TRUE(ves.state().outwalked) << k;
  }
  for (int k = 0; k < 3; ++k) ves.step(a, empty.view(), 0.02);
  EXPECT_FALSE(ves.state().outwalked);
  EXPECT_EQ(ves.state().advice, Advice::None);
  // Slower than the platform goes: told, but no top speed.
  VesController w(p);
  ArmPoints b = stretchedAhead();
  b.led_speed_mm_s = 400;
  driveForward(w, b, empty);
  b.beyond_reach = true, b.led_speed_mm_s = 50;
  for (int k = 0; k < 100; ++k) v = w.step(b, empty.view(), 0.02).vx_mm_s;
  EXPECT_TRUE(w.state().outwalked);
  EXPECT_NEAR(v, before, 1.0);
  // Let go: no advice for nobody.
  b.led = false;
  w.step(b, empty.view(), 0.02);
  EXPECT_FALSE(w.state().outwalked);
  EXPECT_EQ(w.state().advice, Advice::None);
}

TEST(VesSafety, TheHardStageBoundsTheSpeedByTheBrakingDistanceAhead) {
  VesParams p;
  p.ds.kappa = 0, p.ds.beta1 = 0;  // no repulsion: only the hard stage stands in the way
  VesController ves(p);
  Scan wall;
  for (int b = wall.beam(-0.6); b <= wall.beam(0.6); ++b)
    wall.r[static_cast<std::size_t>(b)] = static_cast<float>(700 / std::cos(wall.a0 + b * wall.inc));  // x = 700 mm
  ArmPoints a = comfortable();
  a.wrist = a.wrist + Vec3(70, 0, 0);  // the VES wants to go forward
  // Drive the "platform" forward by its own commands and let the wall come nearer.
  double x = 0;
  for (int k = 0; k < 500; ++k) {
    Scan s = wall;
    for (auto& r : s.r)
      if (std::isfinite(r)) r -= static_cast<float>(x);
    const BaseCommand& c = ves.step(a, s.view(), 0.02);
    x += c.vx_mm_s * 0.02;
  }
  EXPECT_LT(x, 700 - p.ds.robot_radius_mm);  // the footprint never reaches the wall
  EXPECT_GT(x, 700 - p.ds.robot_radius_mm - p.guard_margin_mm - 10);  // and stops near the margin
  EXPECT_TRUE(ves.state().guard_limited);
}

TEST(VesConfig, ErrorsNameFileLineAndKey) {
  try {
    config::loadNode<VesParams>(config::parseString("l2: {min: 580, max: 700, rest: 800}\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "ves.yaml:1: l2.rest: expected min < rest < max, got 580, 800, 700");
  }
  try {
    config::loadNode<VesParams>(config::parseString("platfrom: holonomic\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(),
                 "ves.yaml:1: platfrom: unknown key (expected one of: ds, f2_high, follow_recovery_1_s, guard_margin_mm, "
                 "l2, max_acceleration_mm_s2, max_reverse_mm_s, max_speed_mm_s, max_yaw_acceleration_rad_s2, "
                 "max_yaw_rate_rad_s, memory, moving, outwalked, person_stop, phi1, phi3, platform, scan_timeout_s, shoulder_base_mm, "
                 "stop_when_not_led)");
  }
  try {
    config::loadNode<VesParams>(config::parseString("moving:\n  baseline_s: 0.01\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "ves.yaml:1: moving.max_speed_mm_s: expected max_speed_mm_s * baseline_s > static_mm (50), got 25");
  }
  try {
    config::loadNode<VesParams>(config::parseString("memory: {cell_mm: 5}\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "ves.yaml:1: memory.cell_mm: expected in [10, range_mm / 2], got 5");
  }
  try {
    config::loadNode<VesParams>(config::parseString("person_stop: {walk_speed_mm_s: 5}\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "ves.yaml:1: person_stop.walk_speed_mm_s: expected > still_speed_mm_s (10), got 5");
  }
  try {
    config::loadNode<VesParams>(config::parseString("person_stop:\n  still_s: -1\n", "ves.yaml"), "ves.yaml");
    FAIL();
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "ves.yaml:2: person_stop.still_s: expected in [0, 5], got -1");
  }
}
}  // namespace

// Drives that follow with up to 3 periods of lag (latency, the odometry period, its finite
// difference) are judged following for every command sequence within the acceleration limits;
// drives braked to rest under a moving command, or turning otherwise, are not.
TEST(DriveFollow, ALaggingDriveFollowsABrakedOneDoesNot) {
  const VesParams p;
  const double dt = 0.02, window = 0.12;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int seq = 0; seq < 200; ++seq) {
    std::vector<BaseCommand> sent(1);
    for (int k = 1; k < 200; ++k) {
      BaseCommand c = sent.back();
      c.vx_mm_s = std::clamp(c.vx_mm_s + u(rng) * p.max_acceleration_mm_s2 * dt, -p.max_speed_mm_s, p.max_speed_mm_s);
      c.wz_rad_s = std::clamp(c.wz_rad_s + u(rng) * p.max_yaw_acceleration_rad_s2 * dt, -p.max_yaw_rate_rad_s,
                              p.max_yaw_rate_rad_s);
      sent.push_back(c);
      const BaseCommand& lagged = sent[static_cast<std::size_t>(std::max(0, k - 3))];
      // The measured velocity: the average over the odometry period ending 3 periods back.
      const BaseCommand& before = sent[static_cast<std::size_t>(std::max(0, k - 4))];
      const PlatformVelocity m{0.5 * (lagged.vx_mm_s + before.vx_mm_s), 0, 0.5 * (lagged.wz_rad_s + before.wz_rad_s)};
      ASSERT_TRUE(drivesFollow(c, m, p, window)) << "sequence " << seq << " step " << k;
    }
  }
  BaseCommand moving;
  moving.vx_mm_s = 300;
  EXPECT_FALSE(drivesFollow(moving, {}, p, window));               // braked to rest
  EXPECT_TRUE(drivesFollow(moving, {260, 0, 0}, p, window));       // 40 mm/s behind: 67 ms of ramp
  EXPECT_FALSE(drivesFollow(moving, {200, 0, 0}, p, window));      // 100 mm/s behind: 167 ms
  EXPECT_FALSE(drivesFollow(moving, {300, 0, 0.2}, p, window));    // turning, commanded straight
  EXPECT_FALSE(drivesFollow(moving, {300, 80, 0}, p, window));     // sliding sideways
  EXPECT_FALSE(drivesFollow(moving, {std::nan(""), 0, 0}, p, window));
}

// After a stall: resume from the measured velocity, wait (send nothing) while no fresh odometry
// has come, from rest only after wait_s (or at once when its last command was zero); no gap
// within 2 periods.
TEST(ResumeAfterGap, FromTheMeasuredVelocityElseWaitThenFromRest) {
  using phri::base::Resume;
  using phri::base::resumeAfterGap;
  const double T = 0.02, wait = 0.5;
  EXPECT_EQ(resumeAfterGap(0.02, 0, T, false, false, wait), Resume::NoGap);
  EXPECT_EQ(resumeAfterGap(0.04, 0, T, false, false, wait), Resume::NoGap);  // 2 periods: still on time
  EXPECT_EQ(resumeAfterGap(0.041, 0, T, true, false, wait), Resume::FromMeasured);
  EXPECT_EQ(resumeAfterGap(0.041, 0, T, false, false, wait), Resume::Wait);
  EXPECT_EQ(resumeAfterGap(0.499, 0.458, T, false, false, wait), Resume::Wait);
  EXPECT_EQ(resumeAfterGap(0.541, 0.5, T, false, false, wait), Resume::FromRest);
  // A gap longer than the wait (a 0.5 s stop) still waits for the odometry the stop held back: it
  // resumed from rest at once before, the drives perhaps still braking.
  EXPECT_EQ(resumeAfterGap(0.517, 0, T, false, false, wait), Resume::Wait);
  EXPECT_EQ(resumeAfterGap(0.52, 0.003, T, true, false, wait), Resume::FromMeasured);
  EXPECT_EQ(resumeAfterGap(3.0, 0, T, true, false, wait), Resume::FromMeasured);  // odometry beats the wait
  EXPECT_EQ(resumeAfterGap(0.041, 0, T, false, true, wait), Resume::FromRest);  // it had stopped: the drives stand
  EXPECT_EQ(resumeAfterGap(0.041, 0, T, true, true, wait), Resume::FromMeasured);
}
