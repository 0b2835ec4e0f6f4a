#include "phri/base_control/decoupling_twist.hpp"

namespace phri::base {

void decouplingTwist(double vx, double vy, double wz, const kin::Vec3& hand, Eigen::Matrix<double, 6, 1>& out) {
  out.setZero();
  if (!hand.allFinite()) return;
  out[0] = vx - wz * hand.y();
  out[1] = vy + wz * hand.x();
  out[5] = wz;
}

}  // namespace phri::base
