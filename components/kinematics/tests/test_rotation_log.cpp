// rotationLog against the axis-angle it came from, and against Eigen's quaternion route, over
// random rotations of every size: tiny, small, near 90 degrees (where the method switches), near pi.
#include "phri/kinematics/kinematics.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {
using namespace phri::kin;

TEST(RotationLog, RecoversTheRotationVectorAtEveryAngle) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  const double angles[] = {0.0, 1e-9, 1e-6, 1e-3, 0.1, 1.0, M_PI / 2 - 1e-7, M_PI / 2, M_PI / 2 + 1e-7, 2.5, M_PI - 1e-3};
  int cases = 0;
  for (const double angle : angles) {
    for (int k = 0; k < 200; ++k) {
      const Vec3 axis = Vec3(u(rng), u(rng), u(rng)).normalized();
      const Mat3 R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const Vec3 want = angle * axis;
      const Vec3 got = rotationLog(R);
      EXPECT_LT((got - want).norm(), 1e-9 * std::max(1.0, angle)) << "angle " << angle;
      const Eigen::AngleAxisd aa(R);
      EXPECT_LT((got - aa.angle() * aa.axis()).norm(), 1e-9) << "angle " << angle;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 2200);
}
}  // namespace
