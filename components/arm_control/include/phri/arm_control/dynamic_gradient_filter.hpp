// The dynamic gradient filter (Eq 4.34-4.37): a first-order filter on each link part's obstacle
// gradient whose gain falls as the gradient changes faster, so a noisy obstacle cloud (the
// thesis's +-20 mm) does not shake the arm while a steady pull passes unfiltered.
//   beta = dt / (dt + K_f1 (1 - e^(-mf / K_f2))),  filtered = beta raw + (1 - beta) filtered
// mf: the largest change of the part's raw gradient against its filtered one.
#pragma once

#include "phri/arm_control/params.hpp"

#include <Eigen/Core>

#include <array>

namespace phri::arm {

template <int N, std::size_t P>
__attribute__((always_inline)) inline void filterGradients(const ObstacleFilterParams& fp, const std::array<JointVector, P>& raw,
                     const Eigen::Array<double, static_cast<int>(P), 1>& change, double dt, int n,
                     std::array<JointVector, P>& filtered) {
  using Col = Eigen::Map<Eigen::Matrix<double, N, 1>>;
  using ConstCol = Eigen::Map<const Eigen::Matrix<double, N, 1>>;
  if (!fp.enabled) {
    for (std::size_t k = 0; k < P; ++k) Col(filtered[k].data(), n) = ConstCol(raw[k].data(), n);
    return;
  }
  const Eigen::Array<double, static_cast<int>(P), 1> beta = dt / (dt + fp.k_f1_s * (1.0 - (-change / fp.k_f2).exp()));
  for (std::size_t k = 0; k < P; ++k) {
    const double bk = beta[static_cast<Eigen::Index>(k)];
    Col f(filtered[k].data(), n);
    f = bk * ConstCol(raw[k].data(), n) + (1.0 - bk) * f;  // Eq 4.34
  }
}

}  // namespace phri::arm
