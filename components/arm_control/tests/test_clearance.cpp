// The clearance stage: its solver against the optimality conditions, and the arm keeping its
// clearance from obstacles driven head-on at it, on random postures.
#include "phri/arm_control/controller.hpp"
#include "phri/arm_control/nearest_feasible_point.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace {
using namespace phri;
using namespace phri::arm;

TEST(NearestFeasiblePoint, MeetsTheOptimalityConditionsOnRandomPolyhedra) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  int active_cases = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = 1 + trial % 7, m = 1 + static_cast<int>(u(rng) * 30);
    NearestPointProblem p;
    p.G.setZero(m, n);
    p.h.setZero(m);
    p.rows = m;
    kin::JointVector inside(n), x0(n), x(n);
    for (int i = 0; i < n; ++i) inside[i] = g(rng), x0[i] = 3 * g(rng);
    for (int r = 0; r < m; ++r) {
      for (int i = 0; i < n; ++i) p.G(r, i) = g(rng);
      p.h[r] = p.G.row(r).dot(inside.transpose()) + 0.5 * u(rng);  // inside is feasible
    }
    NearestPointWorkspace ws(n);
    ASSERT_EQ(nearestFeasiblePoint(p, x0, x, ws), NearestPointResult::Solved) << "trial " << trial;
    for (int r = 0; r < m; ++r) EXPECT_LE(p.G.row(r).dot(x.transpose()), p.h[r] + 1e-7) << "trial " << trial;
    // KKT: x0 - x = sum over the active rows of u_a g_a with u_a >= 0, each active row tight.
    kin::JointVector residual = x0 - x;
    for (int a = 0; a < ws.active_count; ++a) {
      const int r = ws.active[static_cast<std::size_t>(a)];
      EXPECT_GE(ws.u[a], -1e-9);
      EXPECT_NEAR(p.G.row(r).dot(x.transpose()), p.h[r], 1e-7);
      residual -= ws.u[a] * p.G.row(r).transpose();
    }
    EXPECT_LT(residual.norm(), 1e-7 * (1 + x0.norm())) << "trial " << trial;
    // And no feasible point on the segment toward the known interior point is nearer.
    for (double s = 0.1; s < 1; s += 0.2) EXPECT_GE((x + s * (inside - x) - x0).norm(), (x - x0).norm() - 1e-9);
    active_cases += ws.active_count > 0;
  }
  EXPECT_GT(active_cases, 1000);
}

TEST(NearestFeasiblePoint, ReportsAnEmptyPolyhedron) {
  NearestPointProblem p;
  p.G.setZero(2, 1);
  p.h.setZero(2);
  p.rows = 2;
  p.G(0, 0) = 1, p.h[0] = -1;  // x <= -1
  p.G(1, 0) = -1, p.h[1] = -1;  // x >= 1
  kin::JointVector x0 = kin::JointVector::Zero(1), x(1);
  NearestPointWorkspace ws(1);
  EXPECT_EQ(nearestFeasiblePoint(p, x0, x, ws), NearestPointResult::Infeasible);
}

// dot7 stands in for Eigen's dynamic-size dot product in the solver and the stage: it must be the
// same number to the bit (the controller's commands would differ otherwise), with random signs
// and magnitudes that make the order of the sums matter.
TEST(NearestFeasiblePoint, Dot7IsEigensDynamicDotToTheBit) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, 1);
  std::uniform_int_distribution<int> e(-30, 30);
  for (int trial = 0; trial < 100000; ++trial) {
    kin::JointVector a(7), b(7);
    for (int i = 0; i < 7; ++i) a[i] = std::ldexp(g(rng), e(rng)), b[i] = std::ldexp(g(rng), e(rng));
    const double want = a.dot(b);
    ASSERT_EQ(dot7(a.data(), b.data()), want) << "trial " << trial;
    ASSERT_EQ(dot7(a.data(), a.data()), a.squaredNorm()) << "trial " << trial;
  }
}

TEST(NearestFeasiblePoint, SmallCholeskySolveIsEigensLltToTheBit) {
  std::mt19937 rng(23);
  std::normal_distribution<double> g(0, 1);
  int indefinite = 0, zeros = 0;
  for (int trial = 0; trial < 30000; ++trial) {
    const int k = 1 + trial % 7;
    Eigen::Matrix<double, 7, 7> A;
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 7; ++j) A(i, j) = std::ldexp(g(rng), static_cast<int>(g(rng) * 4));
    kin::JointMatrix M(k, k);
    // Gram matrices (as the solver's), nearly singular ones, and symmetric indefinite ones.
    const Eigen::Matrix<double, 7, 7> S = trial % 5 == 0 ? Eigen::Matrix<double, 7, 7>(A + A.transpose())
                                          : trial % 5 == 1 ? Eigen::Matrix<double, 7, 7>(A.leftCols(2) * A.leftCols(2).transpose())
                                                           : Eigen::Matrix<double, 7, 7>(A * A.transpose());
    M = S.topLeftCorner(k, k);
    kin::JointVector b(k);
    for (int i = 0; i < k; ++i) b[i] = trial % 3 == 0 && i % 2 == 0 ? 0.0 : g(rng);  // the solves skip zeros
    Eigen::LLT<kin::JointMatrix> llt(M);
    indefinite += llt.info() != Eigen::Success;
    const kin::JointVector want = llt.solve(b);
    double x[7];
    smallCholeskySolve(M, k, b.data(), x);
    for (int i = 0; i < k; ++i) {
      zeros += want[i] == 0;
      ASSERT_EQ(std::memcmp(&x[i], &want[i], sizeof(double)), 0) << "trial " << trial << " k " << k << " entry " << i << ": " << x[i] << " against " << want[i];
    }
  }
  EXPECT_GT(indefinite, 3000);  // where Eigen's factorisation stops early, its solve goes on
}

// Box rows declared as pairs (g, -g) are scanned with one product per pair: the same iterates,
// to the bit, as the rows scanned one by one.
TEST(NearestFeasiblePoint, PairedRowsGiveTheSameAnswerToTheBit) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  int differing_paths = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = trial % 2 ? 7 : 1 + trial % 7, m = 1 + static_cast<int>(u(rng) * 12);
    NearestPointProblem plain;
    plain.G.setZero(m + 2 * n, n);
    plain.h.setZero(m + 2 * n);
    plain.rows = m + 2 * n;
    kin::JointVector x0(n), x_plain(n), x_pairs(n);
    for (int i = 0; i < n; ++i) x0[i] = 3 * g(rng);
    for (int r = 0; r < m; ++r) {
      for (int i = 0; i < n; ++i) plain.G(r, i) = g(rng);
      plain.h[r] = g(rng);
    }
    for (int i = 0; i < n; ++i) {  // a box, or rows of any matrix with their negatives
      for (int j = 0; j < n; ++j) plain.G(m + 2 * i, j) = trial % 3 ? (i == j ? 1.0 : 0.0) : g(rng);
      plain.G.row(m + 2 * i + 1) = -plain.G.row(m + 2 * i);
      plain.h[m + 2 * i] = 1 + u(rng), plain.h[m + 2 * i + 1] = 1 + u(rng);
    }
    NearestPointProblem pairs = plain;
    pairs.pairs_from = m;
    NearestPointWorkspace ws_plain(n), ws_pairs(n);
    const NearestPointResult r_plain = nearestFeasiblePoint(plain, x0, x_plain, ws_plain);
    ASSERT_EQ(nearestFeasiblePoint(pairs, x0, x_pairs, ws_pairs), r_plain) << "trial " << trial;
    for (int i = 0; i < n; ++i) ASSERT_EQ(x_pairs[i], x_plain[i]) << "trial " << trial << " joint " << i;
    differing_paths += ws_plain.active_count > 1;
  }
  EXPECT_GT(differing_paths, 300);  // many problems with several active rows
}

// The clearance stage's segment gaps: the AVX2 kernel's floats and bits are the portable kernel's
// (the same operations, no FMA), and the bits are the gaps below the influence distance.
TEST(SegmentGaps, BothKernelsGiveTheSameGapsAndBits) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1, 1);
  int within = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::array<Obstacle, kMaxObstacles> obstacles{};
    const int count = trial % kMaxObstacles;
    for (int j = 0; j < count; ++j) obstacles[static_cast<std::size_t>(j)] = {Vec3(400 * u(rng), 400 * u(rng), 400 * u(rng)), 20 + 20 * u(rng)};
    ObstacleColumns cols;
    cols.assign(obstacles, count);
    SegmentInputs in{};
    for (int k = 0; k < 3; ++k) {
      const Vec3 a(200 * u(rng), 200 * u(rng), 200 * u(rng)), ab = k == 1 && trial % 4 == 0 ? Vec3::Zero() : Vec3(300 * u(rng), 300 * u(rng), 300 * u(rng));
      in.ax[k] = static_cast<float>(a.x()), in.ay[k] = static_cast<float>(a.y()), in.az[k] = static_cast<float>(a.z());
      in.bx[k] = static_cast<float>(ab.x()), in.by[k] = static_cast<float>(ab.y()), in.bz[k] = static_cast<float>(ab.z());
      in.inv_l2[k] = ab.squaredNorm() > 1e-12 ? static_cast<float>(1.0 / ab.squaredNorm()) : 0.0f;
      in.on[k] = (trial + k) % 5 != 0;
    }
    in.link_mm = 50, in.influence_mm = 150;
    SegmentGaps portable, avx2;
    segmentGaps(in, cols, portable, ObstacleKernel::Portable);
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < count && in.on[k]; ++j) {
        const bool bit = portable.within[static_cast<std::size_t>(k)][static_cast<std::size_t>(j / 64)] >> (j % 64) & 1u;
        ASSERT_EQ(bit, portable.gap_mm[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] < in.influence_mm) << "trial " << trial;
        within += bit;
      }
      for (int j = count; j < kMaxObstacles; ++j)
        ASSERT_FALSE(portable.within[static_cast<std::size_t>(k)][static_cast<std::size_t>(j / 64)] >> (j % 64) & 1u) << "trial " << trial;
    }
    if (!obstacleKernelAvailable(ObstacleKernel::Avx2)) continue;
    segmentGaps(in, cols, avx2, ObstacleKernel::Avx2);
    for (int k = 0; k < 3; ++k) {
      if (!in.on[k]) continue;
      ASSERT_EQ(avx2.within[static_cast<std::size_t>(k)], portable.within[static_cast<std::size_t>(k)]) << "trial " << trial << " segment " << k;
      for (int j = 0; j < count; ++j)
        ASSERT_EQ(std::memcmp(&avx2.gap_mm[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)],
                              &portable.gap_mm[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)], sizeof(float)), 0)
            << "trial " << trial << " segment " << k << " point " << j;
    }
  }
  EXPECT_GT(within, 1000);
}

kin::ChainModel lwa() {
  return kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
}

double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double surfaceGap(const kin::ChainModel& model, kin::ChainData& d, const kin::JointVector& q, const Vec3& o, double r_o,
                  double r_link) {
  kin::forwardKinematics(model, d, q);
  const Vec3 S = kin::shoulder(model, d), E = kin::elbow(model, d), W = kin::wrist(model, d), H = kin::hand(model, d);
  return std::min({segmentDistance(S, E, o), segmentDistance(E, W, o), segmentDistance(W, H, o)}) - r_o - r_link;
}

// An obstacle appears 40-150 mm from the forearm or upper arm and moves straight at it at up to
// 100 mm/s while the hand holds still (every task component controlled) for 3 s: the stage keeps
// the surface gap (exact positions) above zero, and says when it had to make the task yield.
TEST(ArmController, ClearanceHoldsAgainstObstaclesDrivenHeadOn) {
  const auto model = lwa();
  kin::ChainData d(model);
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  int cases = 0, yielded = 0;
  double worst = 1e9;
  for (int trial = 0; trial < 60; ++trial) {
    ControllerParams p;
    ArmController ctl(model, p);
    ArmInput in;
    kin::JointVector q(7);
    q << -0.3, -0.7, 0.1, -1.6, -1.2 + 0.8 * u(rng), -1.0, 0.4;
    q[3] += 0.6 * (u(rng) - 0.5);
    in.mode = Mode::HandVelocity;
    in.axis_mask = trial % 2 ? kin::kAll6 : kin::kLinear;
    kin::forwardKinematics(model, d, q);
    const bool forearm = trial % 3 != 0;
    const Vec3 a = forearm ? kin::elbow(model, d) : kin::shoulder(model, d);
    const Vec3 b = forearm ? kin::wrist(model, d) : kin::elbow(model, d);
    const Vec3 axis = (b - a).normalized();
    Vec3 side = axis.cross(Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5)).normalized();
    const double r_o = 30, gap0 = 40 + 110 * u(rng), speed = 100 * u(rng);
    const Vec3 c = a + (0.3 + 0.4 * u(rng)) * (b - a);
    Vec3 o = c + (gap0 + r_o + p.clearance.link_radius_mm) * side;
    in.obstacle_count = 1;
    double min_gap = 1e9;
    int yield_steps = 0;
    for (int step = 0; step < 300; ++step) {
      in.q = q;
      in.obstacles[0] = {o, r_o};
      const ArmCommand& cmd = ctl.step(in, 0.01);
      yield_steps += cmd.clearance == ClearanceOutcome::TaskYield || cmd.clearance == ClearanceOutcome::Unmet;
      q += cmd.qdot * 0.01;
      o -= speed * 0.01 * side;
      min_gap = std::min(min_gap, surfaceGap(model, d, q, o, r_o, p.clearance.link_radius_mm));
    }
    ++cases;
    yielded += yield_steps > 0;
    worst = std::min(worst, min_gap);
    EXPECT_GT(min_gap, 0.0) << "trial " << trial << " gap0 " << gap0 << " speed " << speed;
  }
  EXPECT_EQ(cases, 60);
  EXPECT_GT(yielded, 0);  // some obstacles can only be dodged by giving up the hand's pose
  std::printf("worst surface gap %.1f mm, %d of %d cases yielded the task\n", worst, yielded, cases);
}

// The arm at the mobile scenarios' start (q, FK in d), its hand pulled straight out from the
// shoulder at 100 mm/s along `mask`'s axes.
kin::JointVector reachStart(const kin::ChainModel& model, kin::ChainData& d, std::uint8_t mask, ArmInput& in) {
  kin::JointVector q(7);
  q << -0.35, -0.87, 0, -1.22, 0, -0.52, 0;
  kin::forwardKinematics(model, d, q);
  in.mode = Mode::HandVelocity;
  in.axis_mask = mask;
  in.hand_twist.head<3>() = 100 * (kin::hand(model, d) - kin::shoulder(model, d)).normalized();
  return q;
}

// The reach row: the hand pulled straight out from the shoulder at 100 mm/s for 5 s never stretches
// the arm beyond its limit; the task yields instead, and the step says so.
TEST(ArmController, ReachRowKeepsTheArmShortOfItsStretch) {
  const auto model = lwa();
  kin::ChainData d(model);
  ControllerParams p;
  p.reach.enabled = true;
  ArmController ctl(model, p);
  ArmInput in;
  kin::JointVector q = reachStart(model, d, kin::kLinear, in);
  const double stretch = (kin::elbow(model, d) - kin::shoulder(model, d)).norm() + (kin::wrist(model, d) - kin::elbow(model, d)).norm();
  const double l2_max = p.reach.max_fraction * stretch;
  double max_l2 = 0;
  int limited = 0;
  for (int step = 0; step < 500; ++step) {
    in.q = q;
    const ArmCommand& cmd = ctl.step(in, 0.01);
    limited += cmd.reach_limited && cmd.clearance == ClearanceOutcome::TaskYield;
    q += cmd.qdot * 0.01;
    kin::forwardKinematics(model, d, q);
    max_l2 = std::max(max_l2, (kin::wrist(model, d) - kin::shoulder(model, d)).norm());
  }
  EXPECT_LE(max_l2, l2_max + 0.5);
  EXPECT_GT(max_l2, l2_max - 5.0);  // it does go to the limit
  EXPECT_GT(limited, 100);
}

// The same pull with the full 6D task: the task's nullspace is the elbow's self-motion about S-W,
// which keeps L2, so the reach row is never met in it: every limited step yields the task (the
// nullspace correction once "met" it by a step along N's rounding residue).
TEST(ArmController, TheReachRowIsNeverMetInTheSelfMotion) {
  const auto model = lwa();
  kin::ChainData d(model);
  ControllerParams p;
  p.reach.enabled = true;
  ArmController ctl(model, p);
  ArmInput in;
  kin::JointVector q = reachStart(model, d, kin::kAll6, in);
  int limited = 0, in_nullspace = 0;
  for (int step = 0; step < 500; ++step) {
    in.q = q;
    const ArmCommand& cmd = ctl.step(in, 0.01);
    if (cmd.reach_limited && cmd.clearance != ClearanceOutcome::Met) {
      ++limited;
      in_nullspace += cmd.clearance == ClearanceOutcome::Nullspace;
    }
    q += cmd.qdot * 0.01;
  }
  EXPECT_GT(limited, 100);
  EXPECT_EQ(in_nullspace, 0);
}

// Led beyond the reach (ArmCommand::beyond_reach, the person out-walks the arm): a hand pulled over
// the floor past the limit faster than reach.beyond_speed_mm_s; not a slower pull, not one mostly
// vertical, not before the limit.
TEST(ArmController, BeyondReachIsAHandLedOverTheFloorPastTheLimit) {
  const auto model = lwa();
  kin::ChainData d(model);
  ControllerParams p;
  p.reach.enabled = true;
  kin::JointVector q0(7);
  q0 << -0.35, -0.87, 0, -1.22, 0, -0.52, 0;
  kin::forwardKinematics(model, d, q0);
  const Vec3 out = kin::hand(model, d) - kin::shoulder(model, d);
  const Vec3 floor = Vec3(out.x(), out.y(), 0).normalized();
  const auto run = [&](const Vec3& v, int& first_beyond) {
    ArmController ctl(model, p);
    kin::JointVector q = q0;
    ArmInput in;
    in.mode = Mode::HandVelocity;
    in.axis_mask = kin::kLinear;
    in.hand_twist.head<3>() = v;
    int beyond = 0;
    first_beyond = -1;
    for (int step = 0; step < 800; ++step) {
      in.q = q;
      const ArmCommand& cmd = ctl.step(in, 0.01);
      if (cmd.beyond_reach) {
        EXPECT_TRUE(cmd.reach_limited);
        EXPECT_LT(cmd.scale, 1.0);
        if (first_beyond < 0) first_beyond = step;
        ++beyond;
      }
      q += cmd.qdot * 0.01;
    }
    return beyond;
  };
  int first = 0;
  EXPECT_GT(run(150 * floor, first), 100);
  EXPECT_GT(first, 10);  // not before the arm reaches its limit
  EXPECT_EQ(run(0.5 * p.reach.beyond_speed_mm_s * floor, first), 0);
  EXPECT_EQ(run(Vec3(0, 0, 150) + 20 * floor, first), 0);  // mostly vertical
}

}  // namespace
