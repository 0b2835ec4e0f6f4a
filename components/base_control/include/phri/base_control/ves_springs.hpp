// The VES springs (Eq 6.1-6.18, 6.33): each of phi1, L2 (and phi3 on a holonomic platform) is a
// mass-spring-damper whose stiffness grows and whose force gain fades near its limits, driven by
// the repulsive force of the dynamical-systems avoidance; its rate becomes the platform's motion.
// And the VES coordinates of the arm's key points (Eq 6.5-6.6, 6.13, 6.34).
#pragma once

#include "phri/base_control/ves_params.hpp"

namespace phri::base {

// One semi-implicit step of a spring: the new rate of `value` (integrated in `rate`) and its
// steady value under `force` (Eq 6.7, 6.14).
double vesSpringStep(const SpringParams& p, double value, double force, double& rate, double dt, double& steady);

}  // namespace phri::base
