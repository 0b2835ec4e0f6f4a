#include "phri/kinematics/singularity.hpp"

#include <algorithm>
#include <cmath>

namespace phri::kin {

SingularityReport singularityReport(const ChainModel& model, ChainData& data, const JointVector& q,
                                    double threshold_rad) {
  forwardKinematics(model, data, q);
  computeJacobian(model, data);
  SingularityReport r;
  r.mu = manipulability(data, kAll6);
  Eigen::JacobiSVD<Jacobian> svd(data.J);
  r.sigma_min = svd.singularValues()[std::min<Eigen::Index>(5, svd.singularValues().size() - 1)];
  for (const auto& c : model.singularities()) {
    double dist = 0;
    for (const auto& [joint, value] : c.joints) dist = std::max(dist, std::abs(wrapAngle(q[joint] - value)));
    r.distances.push_back({c.name, dist});
    if (dist <= threshold_rad) r.near.push_back({c.name, dist});
  }
  std::sort(r.near.begin(), r.near.end(),
            [](const NearSingularity& a, const NearSingularity& b) { return a.distance_rad < b.distance_rad; });
  return r;
}

}  // namespace phri::kin
