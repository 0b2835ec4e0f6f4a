#include "phri/arm_control/singularity_avoidance.hpp"

namespace phri::arm {

void singularityGradient(const kin::ChainModel& model, const kin::ChainData& data, const kin::PinvWorkspace& ws,
                         std::uint8_t mask, const kin::PinvSettings& pinv, kin::JointVector& grad) {
  kin::logManipulabilityGradient(model, data, ws, mask, pinv, grad);  // d log(mu) / dq
}

}  // namespace phri::arm
