// The decoupling twist (Eq 6.21): the hand velocity, in frame {0}, that the platform's own motion
// causes; the arm controller subtracts it so the hand keeps the person's commanded velocity.
#pragma once

#include "phri/kinematics/model.hpp"

#include <Eigen/Core>

namespace phri::base {

void decouplingTwist(double vx_mm_s, double vy_mm_s, double wz_rad_s, const kin::Vec3& hand,
                     Eigen::Matrix<double, 6, 1>& out);

}  // namespace phri::base
