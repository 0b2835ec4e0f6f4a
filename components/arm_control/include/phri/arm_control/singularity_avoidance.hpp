// Singularity avoidance (Eq 4.3, 4.9-4.12): the arm climbs the gradient of log(mu), the
// manipulability of the task rows, in the task's nullspace with the Eq 4.11 scaling toward K_s1.
// The gradient is exact (closed-form dJ/dq, errata), from the pseudo-inverse's factorisation.
#pragma once

#include "phri/kinematics/kinematics.hpp"

namespace phri::arm {

void singularityGradient(const kin::ChainModel& model, const kin::ChainData& data, const kin::PinvWorkspace& ws,
                         std::uint8_t mask, const kin::PinvSettings& pinv, kin::JointVector& grad);

}  // namespace phri::arm
