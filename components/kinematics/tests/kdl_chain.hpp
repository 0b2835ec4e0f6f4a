// The same chain as a KDL::Chain (the independent oracle, test and bench only).
#pragma once

#include "phri/kinematics/model.hpp"

#include <kdl/chain.hpp>

namespace phri::kin::testing {
// Modified DH: T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i). KDL puts each joint
// before its segment's tip frame, so the pre-joint part of joint i+1 goes into segment i's tip.
KDL::Chain toKdl(const ChainModel& model);
}  // namespace phri::kin::testing
