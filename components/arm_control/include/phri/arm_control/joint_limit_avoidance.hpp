// Joint-limit avoidance (Eq 4.2-4.8): the gradient of the normalised distance of each joint from
// the middle of its range, amplified near both limits (|d| in the exponential, errata):
//   d_i = (q_i - centre_i) / range_i,  grad_i = d_i (w + e^((|d_i| - K_j1) / K_j2))
// w = mid_range_weight: 1 is Eq 4.6 as printed; the default 0 leaves mid-range joints alone.
// followed in the task's nullspace with the Eq 4.7 scaling toward K_j3 (nullspace_scaling.cpp).
#pragma once

#include "phri/arm_control/params.hpp"

namespace phri::arm {

using JointArray = Eigen::Array<double, kin::kMaxJoints, 1>;  // per joint, padded past nq

// d (a workspace of nq entries used) and grad for the n = q.size() joints; no allocation.
void jointLimitGradient(const JointLimitParams& params, const JointVector& q, const JointArray& centre,
                        const JointArray& inv_range, JointArray& d, JointVector& grad);

}  // namespace phri::arm
