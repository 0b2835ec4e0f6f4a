#include "phri/arm_control/joint_limit_avoidance.hpp"

namespace phri::arm {

void jointLimitGradient(const JointLimitParams& jl, const JointVector& q, const JointArray& centre,
                        const JointArray& inv_range, JointArray& d_ws, JointVector& grad) {
  const auto n = q.size();
  auto d = d_ws.head(n);
  d = (q.array() - centre.head(n)) * inv_range.head(n);
  grad.array() = d * (jl.mid_range_weight + ((d.abs() - jl.k_j1) * (1.0 / jl.k_j2)).exp());
}

}  // namespace phri::arm
