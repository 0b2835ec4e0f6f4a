// Resuming after a disruption: whether the drives still follow our recent commands, and the
// braking they do on their own when not, continued so that resuming never asks for more than the
// acceleration limit.
#include "phri/arm_control/controller.hpp"

#include <algorithm>
#include <cmath>

namespace phri::arm {

bool drivesFollowRecentCommands(const kin::ChainModel& model, const JointVector& measured_qdot,
                                const JointVector* recent, std::size_t count, double dt) {
  const int n = model.nq();
  if (measured_qdot.size() != n) return false;
  for (std::size_t c = 0; c < count; ++c) {
    if (recent[c].size() != n) continue;
    bool near = true;
    for (int i = 0; i < n && near; ++i)  // written so that NaN is never near
      near = std::abs(measured_qdot[i] - recent[c][i]) <= model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * dt;
    if (near) return true;
  }
  return false;
}

JointVector brakingContinuation(const kin::ChainModel& model, const JointVector& measured_qdot, double horizon_s) {
  JointVector v = measured_qdot;
  for (int i = 0; i < v.size() && i < model.nq(); ++i) {
    const double dv = model.limits()[static_cast<std::size_t>(i)].max_acceleration_rad_s2 * std::max(0.0, horizon_s);
    v[i] = std::abs(v[i]) <= dv ? 0.0 : v[i] - std::copysign(dv, v[i]);
  }
  return v;
}

}  // namespace phri::arm
