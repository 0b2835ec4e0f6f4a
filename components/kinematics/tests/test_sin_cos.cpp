// kin::sinCos (forward kinematics' joint angles) against libm's sin and cos.
#include "phri/kinematics/sin_cos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

namespace {

// Distance in units in the last place (doubles of the same sign; one of opposite signs counts as
// the sum of both to zero).
std::int64_t ulps(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a), std::memcpy(&ib, &b, sizeof b);
  if ((ia < 0) != (ib < 0)) return (ia & 0x7fffffffffffffff) + (ib & 0x7fffffffffffffff);
  return ia > ib ? ia - ib : ib - ia;
}

TEST(SinCos, WithinTwoUlpOfLibmOverTheReducedRange) {
  std::mt19937_64 rng(7);
  for (const double range : {1e-6, 1.0, 4.0 * M_PI, 1e3, 1e6}) {
    std::uniform_real_distribution<double> u(-range, range);
    std::int64_t worst_s = 0, worst_c = 0;
    for (int trial = 0; trial < 100000; ++trial) {
      double x[7], s[7], c[7];
      for (double& v : x) v = u(rng);
      phri::kin::sinCos(x, s, c, 7);
      for (int i = 0; i < 7; ++i) {
        worst_s = std::max(worst_s, ulps(s[i], std::sin(x[i])));
        worst_c = std::max(worst_c, ulps(c[i], std::cos(x[i])));
      }
    }
    EXPECT_LE(worst_s, 2) << "range " << range;
    EXPECT_LE(worst_c, 2) << "range " << range;
  }
}

TEST(SinCos, ExactAtZeroAndTheQuadrantsSigns) {
  const double x[6] = {0.0, -0.0, M_PI / 2, M_PI, -M_PI / 2, 3 * M_PI / 2};
  double s[6], c[6];
  phri::kin::sinCos(x, s, c, 6);
  EXPECT_EQ(s[0], 0.0);
  EXPECT_EQ(c[0], 1.0);
  EXPECT_EQ(c[1], 1.0);
  EXPECT_NEAR(s[2], 1.0, 1e-16);
  EXPECT_NEAR(c[2], 0.0, 1e-16);
  EXPECT_NEAR(s[3], 0.0, 1e-15);
  EXPECT_NEAR(c[3], -1.0, 1e-16);
  EXPECT_NEAR(s[4], -1.0, 1e-16);
  EXPECT_NEAR(c[4], 0.0, 1e-16);
  EXPECT_NEAR(s[5], -1.0, 1e-16);
  EXPECT_NEAR(c[5], 0.0, 1e-15);
}

TEST(SinCos, BeyondTheRangeOrNotFiniteItIsLibm) {
  const double x[4] = {1e7, -3e12, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  double s[4], c[4];
  phri::kin::sinCos(x, s, c, 4);
  EXPECT_EQ(s[0], std::sin(1e7));
  EXPECT_EQ(c[1], std::cos(-3e12));
  EXPECT_TRUE(std::isnan(s[2]) && std::isnan(c[2]));
  EXPECT_TRUE(std::isnan(s[3]) && std::isnan(c[3]));
}

}  // namespace
