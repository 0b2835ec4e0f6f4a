// The admittance's parameters (chapter 5): a plain aggregate read from YAML, readable by scenario
// files and processes without linking the force-sensing algorithms.
#pragma once

#include "phri/core/config.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace phri::force {

using Twist = Eigen::Matrix<double, 6, 1>;  // mm/s, rad/s

// The index of a twist axis name (vx vy vz wx wy wz), -1 for none.
int twistAxisIndex(const std::string& axis);

struct AdmittanceParams {
  std::vector<std::string> axes{"vx", "vy", "vz"};  // which twist components follow the wrench
  double deadband_n = 1.0, deadband_nm = 0.1;
  double gain_mm_s_per_n = 8.0, gain_rad_s_per_nm = 0.2;  // = 1 / virtual damping
  double max_speed_mm_s = 80, max_rate_rad_s = 0.3;
  double time_constant_s = 0.1;  // virtual mass / damping; 0: pure damper
  // While the platform cannot follow (the VES's phi1 or L2 past its limit) the linear gain is scaled
  // by this: the hand stiffens, and the person feels the robot hold back before the arm runs out.
  double limit_gain_scale = 0.5;
  // Force control of one axis toward a setpoint (disabled when force_axis is empty).
  std::string force_axis;         // fx | fy | fz
  double force_setpoint_n = 2.0;  // contact force the surface exerts on the tool along +axis
  double force_gain_mm_s_per_n = 4.0, force_max_speed_mm_s = 20;
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
};

}  // namespace phri::force
