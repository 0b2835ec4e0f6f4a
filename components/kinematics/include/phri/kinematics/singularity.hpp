// Singularity report: manipulability, smallest singular value, and which of the model's
// singular families (Table 3.5 for the LWA) the configuration is near.
#pragma once

#include "phri/kinematics/kinematics.hpp"

#include <string>
#include <vector>

namespace phri::kin {

struct NearSingularity {
  std::string name;
  double distance_rad = 0;  // largest |q_j - value_j| over the condition's joints (wrapped)
};

struct SingularityReport {
  double mu = 0;
  double sigma_min = 0;
  std::vector<NearSingularity> near;      // within the threshold, nearest first
  std::vector<NearSingularity> distances; // every condition of the model, in model order
};

// Not for the control loop (returns vectors). Runs FK + Jacobian on `data`.
SingularityReport singularityReport(const ChainModel& model, ChainData& data, const JointVector& q,
                                    double threshold_rad);

}  // namespace phri::kin
