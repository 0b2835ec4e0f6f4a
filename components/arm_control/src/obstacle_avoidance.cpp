// Obstacle avoidance (Eq 4.13-4.32): the pulls of every seen obstacle on the link parts (the
// kernels in obstacle_avoidance_kernels.cpp), projected through the parts' Jacobians into one
// joint-space gradient per part, then smoothed by the dynamic gradient filter.
#include "phri/arm_control/dynamic_gradient_filter.hpp"
#include "phri/arm_control/controller.hpp"
#include "phri/kinematics/multiversion.hpp"

#include <algorithm>
#include <limits>

namespace phri::arm {

PHRI_MULTIVERSION void ArmController::obstacleGradients(const ArmInput& in, double dt) {
  const auto& op = params_.obstacles;
  const Vec3& S = kin::shoulder(model_, data_);
  const Vec3& E = kin::elbow(model_, data_);
  const Vec3& W = kin::wrist(model_, data_);
  const Vec3& H = kin::hand(model_, data_);
  J_hand_lin_ = data_.J.topRows<3>();
  const LinkJacobians parts[kLinkParts] = {{&shoulderJacobian(), &data_.J_elbow, op.segment_se},
                                            {&data_.J_elbow, &data_.J_wrist, op.segment_ew},
                                            {&data_.J_wrist, &J_hand_lin_, op.segment_wh},
                                            {&data_.J_elbow, &data_.J_elbow, op.point_e},
                                            {&data_.J_wrist, &data_.J_wrist, op.point_w}};
  // Per part, the pull on each end point summed over the obstacles first (3-vectors), projected
  // through the Jacobians once: grad_k = J_a^T on_a + J_b^T on_b. Without obstacles, no pull.
  columns_.assign(in.obstacles, in.obstacle_count);
  std::array<PartPull, kLinkParts> pulls{};
  double nearest = std::numeric_limits<double>::infinity();
  if (columns_.count > 0) {
    const std::array<LinkPart, kLinkParts> link{LinkPart{S, E}, LinkPart{E, W}, LinkPart{W, H}, LinkPart{E, E},
                                               LinkPart{W, W}};
    obstaclePulls(link, op, columns_, pulls, kernel_);
    for (std::size_t k = 0; k < kLinkParts; ++k)
      if (parts[k].on) nearest = std::min(nearest, pulls[k].nearest_gap_mm);
    for (std::size_t k = 0; k < 3; ++k) segment_gap_[k] = pulls[k].nearest_gap_mm;  // S-E, E-W, W-H
    segment_gap_valid_ = true;
  }
  cmd_.nearest_obstacle_mm = nearest;
  if (n_ == 7) projectObstaclePulls<7>(parts, pulls, dt);
  else projectObstaclePulls<Eigen::Dynamic>(parts, pulls, dt);
}

const kin::PointJacobian& ArmController::shoulderJacobian() {
  // Fixed for the LWA (frame 1 on the base's axis), not in general.
  if (!shoulder_jacobian_)
    kin::pointJacobian(model_, data_, model_.keyFrames().shoulder, kin::shoulder(model_, data_), J_shoulder_);
  shoulder_jacobian_ = true;
  return J_shoulder_;
}

template <int N>
void ArmController::projectObstaclePulls(const LinkJacobians (&parts)[kLinkParts],
                                         const std::array<PartPull, kLinkParts>& pulls, double dt) {
  using Col = Eigen::Map<Eigen::Matrix<double, N, 1>>;
  using Jac = Eigen::Map<const Eigen::Matrix<double, 3, N>>;
  const int n = n_;
  const auto& fp = params_.obstacle_filter;
  Eigen::Array<double, 5, 1> change;
  for (std::size_t k = 0; k < 5; ++k) {
    Col g(obstacle_grad_[k].data(), n);
    // grad xi = -c grad d = c ((1-t) J_a^T u + t J_b^T u)
    if (parts[k].on)
      g.noalias() = Jac(parts[k].ja->data(), 3, n).transpose() * pulls[k].on_a +
                    Jac(parts[k].jb->data(), 3, n).transpose() * pulls[k].on_b;
    else g.setZero();
    change[static_cast<Eigen::Index>(k)] = (g - Col(obstacle_grad_filtered_[k].data(), n)).cwiseAbs().maxCoeff();
  }
  filterGradients<N>(fp, obstacle_grad_, change, dt, n, obstacle_grad_filtered_);
}

}  // namespace phri::arm
