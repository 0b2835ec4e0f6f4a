#pragma once

#include "phri/kinematics/kinematics.hpp"

#include <random>
#include <string>

namespace phri::kin::testing {
inline ChainModel loadRobot(const std::string& name) {
  return ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/" + name + ".yaml");
}
// Uniform within the joint limits.
inline JointVector randomQ(const ChainModel& m, std::mt19937& rng) {
  JointVector q(m.nq());
  for (int i = 0; i < m.nq(); ++i) {
    const auto& l = m.limits()[static_cast<std::size_t>(i)];
    q[i] = std::uniform_real_distribution<double>(l.min_rad, l.max_rad)(rng);
  }
  return q;
}
}  // namespace phri::kin::testing
