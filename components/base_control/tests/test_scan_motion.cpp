// Moving obstacles from scan to scan (ScanMotion), the memory of what is behind the laser
// (ScanMemory) and the platform guard that brakes for both. Scans are ray-cast here against discs
// and a wall, with seeded range noise, from a platform moving by its own commands.
#include "phri/base_control/platform_guard.hpp"
#include "phri/base_control/scan_memory.hpp"
#include "phri/base_control/scan_motion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {
using namespace phri::base;

struct Disc {
  double x, y, r;
};

// The URG-04LX's 682 beams over 239.77 deg from the platform centre, against discs and the wall
// y = wall_y (world), from a platform at pose (px, py, yaw).
struct World {
  std::vector<Disc> discs;
  double wall_y = std::numeric_limits<double>::infinity();
  std::mt19937 rng{7};
  std::vector<float> r = std::vector<float>(682);
  double inc = 239.77 / 681 * M_PI / 180, a0 = -0.5 * 239.77 * M_PI / 180;

  Ranges scan(const DeadReckoning& pose, std::uint64_t sequence) {
    std::uniform_real_distribution<double> noise(-10, 10);
    for (int b = 0; b < 682; ++b) {
      const double a = pose.yaw_rad + a0 + b * inc, dx = std::cos(a), dy = std::sin(a);
      double best = std::numeric_limits<double>::infinity();
      for (const Disc& d : discs) {
        const double ox = pose.x_mm - d.x, oy = pose.y_mm - d.y, bq = ox * dx + oy * dy;
        const double disc = bq * bq - (ox * ox + oy * oy - d.r * d.r);
        if (disc >= 0 && -bq - std::sqrt(disc) > 0) best = std::min(best, -bq - std::sqrt(disc));
      }
      if (std::isfinite(wall_y) && std::abs(dy) > 1e-9) {
        const double t = (wall_y - pose.y_mm) / dy;
        if (t > 0) best = std::min(best, t);
      }
      r[static_cast<std::size_t>(b)] = best < 4000 ? static_cast<float>(best + noise(rng)) : std::numeric_limits<float>::infinity();
    }
    Ranges s{r.data(), 682, a0, inc, {}, true};
    s.sequence = sequence;
    return s;
  }
};

TEST(ScanMotion, AStaticWorldSeenFromADrivingTurningPlatformHasNoMovingPointsNearIt) {
  World w;
  w.discs = {{1500, 400, 200}, {800, -900, 150}};
  w.wall_y = 1200;
  ScanMotion m;
  ScanMotionParams p;
  DeadReckoning pose;
  BeamTable beams;
  int flagged = 0, near = 0;
  for (int k = 0; k < 30; ++k) {  // 3 s at 10 Hz, 300 mm/s and 0.3 rad/s
    for (int i = 0; i < 5; ++i) pose.move(300, 0, 0.3, 0.02);
    const Ranges s = w.scan(pose, static_cast<std::uint64_t>(k + 1));
    beams.update(s);
    m.update(s, &beams, p, 0.1 * k, pose);
    flagged += static_cast<int>(m.moving().size());
    for (const auto& q : m.moving()) near += std::hypot(q.x_mm, q.y_mm) < 2000;
  }
  // The silhouette of a round object slides round it as the platform moves: far away it reads as
  // slow motion, near the platform never.
  EXPECT_EQ(near, 0);
  EXPECT_LT(flagged, 30) << "fewer than one point a scan";
}

TEST(ScanMotion, ACrossingPedestrianIsMovingAtAboutItsSpeed) {
  for (const double v : {300.0, 800.0}) {
    World w;
    ScanMotion m;
    ScanMotionParams p;
    DeadReckoning pose;
    BeamTable beams;
    double mean_vy = 0;
    int n = 0;
    for (int k = 0; k < 12; ++k) {  // it crosses 1.2 m ahead, from the right
      w.discs = {{1200, -1500 + v * 0.1 * k, 250}};
      const Ranges s = w.scan(pose, static_cast<std::uint64_t>(k + 1));
      beams.update(s);
      m.update(s, &beams, p, 0.1 * k, pose);
      if (k < 2) {
        EXPECT_TRUE(m.moving().empty()) << "no older scan yet";
      }
      for (const MovingPoint& q : m.moving()) {
        EXPECT_NEAR(std::hypot(q.x_mm - 1200, q.y_mm - w.discs[0].y), 250, 40) << "on its surface";
        mean_vy += q.vy_mm_s, ++n;
      }
    }
    ASSERT_GT(n, 20) << v;
    // The nearest neighbour sees the motion along the surface normal: at most the speed, most of it on average.
    EXPECT_GT(mean_vy / n, 0.4 * v) << v;
    EXPECT_LT(mean_vy / n, 1.1 * v) << v;
  }
}

TEST(ScanMotion, TheGuardBrakesBeforeACrossingPedestrianEntersTheCorridor) {
  // The platform at 350 mm/s (0.6 s to stop); a pedestrian 0.45 m ahead, its edge 0.6 m to the
  // side, walking into the path at 800 mm/s. Without its motion the corridor is free; with it (as
  // far as it could walk before the platform could stop) the guard cuts the speed now.
  World w;
  ScanMotion m;
  ScanMotionParams p;
  VesParams vp;
  DeadReckoning pose;
  BeamTable beams;
  Ranges s;
  for (int k = 0; k < 3; ++k) {
    w.discs = {{450, -1010 + 80.0 * k, 250}};
    s = w.scan(pose, static_cast<std::uint64_t>(k + 1));
    beams.update(s);
    m.update(s, &beams, p, 0.1 * k, pose);
  }
  ASSERT_FALSE(m.moving().empty());
  double vx = 350, vy = 0, free = 0;
  EXPECT_FALSE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  EXPECT_TRUE(std::isinf(free));
  EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free, &m.moving()));
  EXPECT_LT(vx, 350);
  EXPECT_LT(free, 450);
}

// Backing up (the laser does not see behind) is at most max_reverse_mm_s, for a holonomic platform
// too: its velocity scaled as a whole, so it keeps its direction; forward and sideways are not cut.
TEST(PlatformGuard, BackingUpIsLimitedForBothPlatformKinds) {
  BeamTable beams;
  const std::vector<float> r(682, std::numeric_limits<float>::infinity());
  const Ranges s{r.data(), 682, -0.5 * 239.77 * M_PI / 180, 239.77 / 681 * M_PI / 180, {}, true};
  beams.update(s);
  for (const PlatformKind kind : {PlatformKind::Differential, PlatformKind::Holonomic}) {
    VesParams vp;
    vp.platform = kind;
    double vx = -300, vy = kind == PlatformKind::Holonomic ? 200 : 0, free = 0;
    EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
    EXPECT_NEAR(vx, -vp.max_reverse_mm_s, 1e-9);
    EXPECT_NEAR(vy, kind == PlatformKind::Holonomic ? 200.0 * vp.max_reverse_mm_s / 300 : 0.0, 1e-9);
    vx = 300, vy = kind == PlatformKind::Holonomic ? -200 : 0;
    EXPECT_FALSE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
    EXPECT_EQ(vx, 300);
    vx = -0.5 * vp.max_reverse_mm_s, vy = 0;
    EXPECT_FALSE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  }
}

TEST(ScanMemory, AWallThePlatformTurnedAwayFromStillStopsItBackingUp) {
  // A wall 800 mm ahead; the platform turns half round on the spot: the wall is then behind it,
  // outside the laser's field, and backing toward it is cut short only with the memory.
  World w;
  w.wall_y = 800;
  ScanMemoryParams p;
  ScanMemory mem(p);
  VesParams vp;
  DeadReckoning pose;
  pose.yaw_rad = M_PI / 2;  // facing the wall (+y)
  BeamTable beams;
  Ranges s;
  for (int k = 0; k < 40; ++k) {
    for (int i = 0; i < 5; ++i) pose.move(0, 0, M_PI / 4, 0.02);  // 180 deg in 4 s
    s = w.scan(pose, static_cast<std::uint64_t>(k + 1));
    beams.update(s);
    mem.add(s, &beams, 0.1 * k, pose);
  }
  EXPECT_NEAR(std::remainder(pose.yaw_rad + M_PI / 2, 2 * M_PI), 0, 1e-6);  // the wall is behind
  mem.unseen(s, 4.0, pose);
  ASSERT_FALSE(mem.unseen().empty());
  for (const MovingPoint& q : mem.unseen()) EXPECT_LT(q.x_mm, 0) << "only what is behind";
  double vx = -100, vy = 0, free = 0;
  platformGuard(vp, s, &beams, 0.02, vx, vy, free);
  EXPECT_TRUE(std::isinf(free)) << "the scan alone sees nothing behind";
  platformGuard(vp, s, &beams, 0.02, vx, vy, free, nullptr, &mem.unseen());
  EXPECT_NEAR(free, 800 - vp.ds.robot_radius_mm - vp.guard_margin_mm, 60);
  // Close to it, backing up is cut.
  DeadReckoning near = pose;
  near.y_mm = 420;
  mem.unseen(s, 4.0, near);
  vx = -100;
  EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free, nullptr, &mem.unseen()));
  EXPECT_GT(vx, -100);
  // Forgotten after keep_s.
  mem.unseen(s, 4.0 + p.keep_s + 1, pose);
  EXPECT_TRUE(mem.unseen().empty());
}

// Standing 40 s with the wall behind (past the 30 s the memory kept before) keeps it: offline a
// platform stood 40 s beside a box's end facing away and then backed 142 mm into it
// (mobile_fig6_17_reverse_into_unseen_box). Only beams that pass its place clear it.
TEST(ScanMemory, AWallBehindIsKeptUntilABeamPassesItsPlace) {
  World w;
  w.wall_y = 800;
  ScanMemoryParams p;
  ScanMemory mem(p);
  DeadReckoning pose;
  pose.yaw_rad = M_PI / 2;
  BeamTable beams;
  Ranges s;
  double t = 0;
  const auto turnHalfRound = [&] {
    for (int k = 0; k < 40; ++k, t += 0.1) {
      for (int i = 0; i < 5; ++i) pose.move(0, 0, M_PI / 4, 0.02);
      s = w.scan(pose, static_cast<std::uint64_t>(1000 * t + 1));
      beams.update(s);
      mem.add(s, &beams, t, pose);
      mem.unseen(s, t, pose);
    }
  };
  turnHalfRound();  // the wall behind
  const std::size_t behind = mem.unseen().size();
  ASSERT_GT(behind, 10u);
  mem.unseen(s, t + 40, pose);
  EXPECT_EQ(mem.unseen().size(), behind) << "40 s of standing forget nothing";
  // Turned round again with the wall still there: seen, kept; turned away: behind again.
  t += 40;
  turnHalfRound();
  turnHalfRound();
  EXPECT_GT(mem.unseen().size(), 10u);
  // The wall gone: a half turn sweeps the beams over its place, which is then free.
  w.wall_y = std::numeric_limits<double>::infinity();
  turnHalfRound();
  turnHalfRound();
  EXPECT_TRUE(mem.unseen().empty()) << mem.unseen().size() << " cells still remembered";
}

}  // namespace

// A wall beside the platform within its margin (340 mm from the centre: radius 300, margin 60;
// passed beside at half the margin or more):
// driving along it, or away, only opens the gap and is not cut; turning 20 deg into it is. Before,
// every point inside the margin that was not behind the centre blocked all travel, and the
// platform of Fig 6.13, parallel to the boxes 77 mm off, could not drive on past their end.
TEST(PlatformGuard, AWallBesideWithinTheMarginDoesNotBlockDrivingAlongIt) {
  World w;
  w.wall_y = 340;
  VesParams vp;
  ASSERT_LT(w.wall_y, vp.ds.robot_radius_mm + vp.guard_margin_mm);
  DeadReckoning pose;  // at the origin, facing +x
  BeamTable beams;
  const Ranges s = w.scan(pose, 1);
  beams.update(s);
  double vx = 300, vy = 0, free = 0;
  EXPECT_FALSE(platformGuard(vp, s, &beams, 0.02, vx, vy, free)) << "free " << free;
  EXPECT_EQ(vx, 300);
  EXPECT_TRUE(std::isinf(free));
  // A holonomic platform moving away from it (right) or along it is not cut either; toward it, it stops.
  vp.platform = PlatformKind::Holonomic;
  vx = 0, vy = -200;
  EXPECT_FALSE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  vx = 0, vy = 200;
  EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  EXPECT_EQ(vy, 0);
  EXPECT_EQ(free, 0);
  // Heading 20 deg into the wall (as the robot of Fig 6.13 turned in): the gap closes, cut to 0.
  vp.platform = PlatformKind::Differential;
  vx = 300 * std::cos(20 * M_PI / 180), vy = 300 * std::sin(20 * M_PI / 180);
  EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  EXPECT_EQ(free, 0);
  EXPECT_EQ(vx, 0);
}

// Closer than half the margin (a wall 320 mm from the centre: 20 mm from the footprint), driving
// along it is cut: the straight motion would not touch it, but an arc could.
TEST(PlatformGuard, AWallBesideCloserThanHalfTheMarginStopsTheDrive) {
  World w;
  w.wall_y = 320;
  VesParams vp;
  ASSERT_LT(w.wall_y, vp.ds.robot_radius_mm + 0.5 * vp.guard_margin_mm);
  DeadReckoning pose;
  BeamTable beams;
  const Ranges s = w.scan(pose, 1);
  beams.update(s);
  double vx = 300, vy = 0, free = 0;
  EXPECT_TRUE(platformGuard(vp, s, &beams, 0.02, vx, vy, free));
  EXPECT_EQ(free, 0);
}
