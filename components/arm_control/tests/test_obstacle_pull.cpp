// The packet kernel of the obstacle pulls (single precision, all parts at once) against a plain
// double-precision loop over obstacles written from Eq 4.16, 4.25 and 4.32, on random links and
// obstacle clouds: near, far, touching, inside, on the skeleton, and every obstacle count.
#include "phri/arm_control/controller.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {
using namespace phri;
using namespace phri::arm;

// Per obstacle: closest point on the part, its distance, the pull's size c, then the share of
// each end point; the thesis's formulation one obstacle at a time. tolerance: what single
// precision may change, per obstacle: 1e-5 of its pull, plus the pull's turn when the coordinates
// are rounded to floats (3e-4 mm at 4 m) at distance d; near the skeleton, the whole pull.
PartPull reference(const LinkPart& part, const ObstacleParams& p, const std::array<Obstacle, kMaxObstacles>& obs,
                   int count, double* tolerance = nullptr) {
  PartPull r;
  double tol = 0;
  r.nearest_gap_mm = std::numeric_limits<double>::infinity();
  for (int j = 0; j < count; ++j) {
    const Obstacle& o = obs[static_cast<std::size_t>(j)];
    const Vec3 ab = part.b - part.a;
    double t = ab.squaredNorm() > 1e-12 ? (o.position_mm - part.a).dot(ab) / ab.squaredNorm() : 0.0;
    if (!p.infinite_line) t = std::clamp(t, 0.0, 1.0);  // the part's closest point, or the line's
    const Vec3 e = o.position_mm - (part.a + t * ab);
    const double d = e.norm(), gap = d - o.radius_mm;
    r.nearest_gap_mm = std::min(r.nearest_gap_mm, gap);
    const double x = (gap + (p.printed_eq_4_32 ? p.k_off_mm : -p.k_off_mm)) / p.k_r2_mm;  // Eq 4.32's exponent
    if (x > 40) continue;  // out of range
    const double modifier = p.k_r1 / (1 + std::exp(x));
    const double s = std::max(p.k_off_mm + gap, 1.0);
    const double size = modifier / (s * s);
    if (d < 1e-3) {  // on the skeleton: no direction; the kernel may pull either way or not at all
      tol += size;
      continue;
    }
    // On the infinite line the closest point may lie far past the part's ends (|t| > 1): the ends'
    // shares c (1 - t) and c t then cancel, and their rounding grows with |t|.
    tol += size * (1e-5 + 3e-4 / d) * std::max({1.0, std::abs(t), std::abs(1 - t)});
    const Vec3 pull = size * e / d;  // -grad of the potential along the closest point's motion
    r.on_a += (1 - t) * pull;
    r.on_b += t * pull;
  }
  if (tolerance) *tolerance = tol;
  return r;
}

class ObstaclePull : public ::testing::TestWithParam<ObstacleKernel> {
 protected:
  void SetUp() override {
    if (!obstacleKernelAvailable(GetParam())) GTEST_SKIP() << "this CPU lacks the " << toString(GetParam()) << " kernel";
  }
};

// Both definitions of each: the part's closest point or the infinite line's, Fig 4.7's reading of
// Eq 4.32 or the printed one (the thesis's definitions as options).
TEST_P(ObstaclePull, PacketKernelMatchesThePlainFormulation) {
  for (int variant = 0; variant < 4; ++variant) {
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
  ObstacleParams params;
  params.infinite_line = (variant & 1) != 0;
  params.printed_eq_4_32 = (variant & 2) != 0;
  SCOPED_TRACE(std::string(params.infinite_line ? "infinite line" : "part") + ", Eq 4.32 " + (params.printed_eq_4_32 ? "as printed" : "as Fig 4.7"));
  int compared = 0, pulling = 0;
  for (int trial = 0; trial < 500; ++trial) {
    std::array<LinkPart, kLinkParts> parts;
    const Vec3 base(400 * u(rng), 400 * u(rng), 400 * u(rng));
    for (int k = 0; k < kLinkParts; ++k) {
      const Vec3 a = base + Vec3(300 * u(rng), 300 * u(rng), 300 * u(rng));
      parts[static_cast<std::size_t>(k)] = {a, k >= 3 ? a : Vec3(a + Vec3(300 * u(rng), 300 * u(rng), 300 * u(rng)))};
    }
    ArmInput in;
    in.obstacle_count = trial % (kMaxObstacles + 1);
    for (int j = 0; j < in.obstacle_count; ++j) {
      const LinkPart& near = parts[static_cast<std::size_t>(j % kLinkParts)];
      const double kind = u01(rng);
      Vec3 o = near.a + u01(rng) * (near.b - near.a);
      if (kind < 0.1) {
        // on the skeleton: no direction, no pull
      } else if (kind < 0.8) {
        o += Vec3(u(rng), u(rng), u(rng)).normalized() * 500 * u01(rng);  // in range
      } else {
        o += Vec3(u(rng), u(rng), u(rng)).normalized() * (600 + 3000 * u01(rng));  // far
      }
      in.obstacles[static_cast<std::size_t>(j)] = {o, 60 * u01(rng)};
    }
    ObstacleColumns columns;
    columns.assign(in.obstacles, in.obstacle_count);
    std::array<PartPull, kLinkParts> got;
    obstaclePulls(parts, params, columns, got, GetParam());
    for (int k = 0; k < kLinkParts; ++k) {
      double tol = 0;
      const PartPull want = reference(parts[static_cast<std::size_t>(k)], params, in.obstacles, in.obstacle_count, &tol);
      const PartPull& g = got[static_cast<std::size_t>(k)];
      EXPECT_LE((g.on_a - want.on_a).norm(), tol) << "trial " << trial << " part " << k;
      EXPECT_LE((g.on_b - want.on_b).norm(), tol) << "trial " << trial << " part " << k;
      if (in.obstacle_count == 0) {
        EXPECT_EQ(g.nearest_gap_mm, std::numeric_limits<double>::infinity());
      } else {
        EXPECT_NEAR(g.nearest_gap_mm, want.nearest_gap_mm, 1e-3) << "trial " << trial << " part " << k;
      }
      ++compared;
      pulling += want.on_a.norm() + want.on_b.norm() > 0 ? 1 : 0;
    }
  }
  EXPECT_EQ(compared, 2500);
  // Most cases exercise a real pull; as printed, Eq 4.32 pulls only within 40 K_r2 - K_off of a
  // part (the obstacle inside it): fewer, but some.
  EXPECT_GT(pulling, params.printed_eq_4_32 ? 50 : 2000);
  }
}

// The far padding never pulls and never counts as nearest, whatever the count's remainder.
TEST_P(ObstaclePull, PaddingPullsNothing) {
  const ObstacleParams params;
  std::array<LinkPart, kLinkParts> parts;
  for (auto& p : parts) p = {Vec3(0, 0, 0), Vec3(0, 0, 300)};
  for (int n = 1; n <= 17; ++n) {
    std::array<Obstacle, kMaxObstacles> obs{};
    for (int j = 0; j < n; ++j) obs[static_cast<std::size_t>(j)] = {Vec3(250, 0, 10.0 * j), 0};
    ObstacleColumns columns;
    columns.assign(obs, n);
    EXPECT_GE(columns.padded, n);
    std::array<PartPull, kLinkParts> got;
    obstaclePulls(parts, params, columns, got, GetParam());
    const PartPull want = reference(parts[0], params, obs, n);
    EXPECT_NEAR(got[0].nearest_gap_mm, 250.0, 1e-4);
    EXPECT_LE((got[0].on_a + got[0].on_b - want.on_a - want.on_b).norm(), 1e-5 * (want.on_a + want.on_b).norm());
  }
}

// Whole control steps with either kernel: the commands agree to single-precision rounding over a
// run among moving obstacles (the kernel choice never changes what the arm does).
TEST(ObstaclePullKernels, ControllersAgreeWhicheverKernel) {
  if (!obstacleKernelAvailable(ObstacleKernel::Avx2)) GTEST_SKIP() << "this CPU has only the portable kernel";
  const auto model = kin::ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  ArmController a(model, ControllerParams{}), b(model, ControllerParams{});
  a.setObstacleKernel(ObstacleKernel::Portable);
  b.setObstacleKernel(ObstacleKernel::Avx2);
  ArmInput in;
  in.q = (kin::JointVector(7) << 0, -0.7, 0.2, -1.2, 0.3, 0.8, 0).finished();
  in.mode = Mode::HandVelocity;
  in.axis_mask = kin::kLinear;
  in.hand_twist << 20, -10, 5, 0, 0, 0;
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  in.obstacle_count = 37;
  for (int j = 0; j < in.obstacle_count; ++j)
    in.obstacles[static_cast<std::size_t>(j)] = {Vec3(350 + 200 * u(rng), -400 + 200 * u(rng), -150 + 200 * u(rng)), 30};
  double max_diff = 0, max_qdot = 0;
  for (int step = 0; step < 300; ++step) {
    for (int j = 0; j < in.obstacle_count; ++j) in.obstacles[static_cast<std::size_t>(j)].position_mm.y() += 0.5;
    const kin::JointVector qa = a.step(in, 0.01).qdot;
    const kin::JointVector qb = b.step(in, 0.01).qdot;
    max_diff = std::max(max_diff, (qa - qb).cwiseAbs().maxCoeff());
    max_qdot = std::max(max_qdot, qa.cwiseAbs().maxCoeff());
    in.q += qa * 0.01;
  }
  EXPECT_GT(max_qdot, 0.01);     // the arm moves, the obstacles pull
  EXPECT_LT(max_diff, 1e-5);     // rad/s
}

INSTANTIATE_TEST_SUITE_P(Kernels, ObstaclePull, ::testing::Values(ObstacleKernel::Portable, ObstacleKernel::Avx2),
                         [](const auto& param_info) { return std::string(toString(param_info.param)); });
}  // namespace
