// Admittance for physical interaction: the compensated wrench (arm base frame) becomes a desired
// hand twist for the arm controller (per-axis deadband, gain, saturation, an optional first-order
// lag = virtual mass over damping), and one axis may instead hold a force setpoint (the
// fragile-surface task of Fig 5.3: z at 2 N while x and y follow the ellipse).
#pragma once

#include "phri/force_sensing/compensation.hpp"

namespace phri::force {

using Twist = Eigen::Matrix<double, 6, 1>;  // mm/s, rad/s

struct AdmittanceParams {
  std::vector<std::string> axes{"vx", "vy", "vz"};  // which twist components follow the wrench
  double deadband_n = 1.0, deadband_nm = 0.1;
  double gain_mm_s_per_n = 8.0, gain_rad_s_per_nm = 0.2;  // = 1 / virtual damping
  double max_speed_mm_s = 80, max_rate_rad_s = 0.3;
  double time_constant_s = 0.1;  // virtual mass / damping; 0: pure damper
  // Force control of one axis toward a setpoint (disabled when force_axis is empty).
  std::string force_axis;         // fx | fy | fz
  double force_setpoint_n = 2.0;  // contact force the surface exerts on the tool along +axis
  double force_gain_mm_s_per_n = 4.0, force_max_speed_mm_s = 20;
  void read(config::Reader& r);
  config::Issues validate() const;
};

class Admittance {
 public:
  explicit Admittance(const AdmittanceParams& p);
  // One step: the compensated wrench, whether it is fresh (a stale stream gives zero), dt.
  const Twist& step(const Wrench& base, bool fresh, double dt);
  void reset() { v_.setZero(); }
  const Twist& twist() const { return v_; }
  std::uint8_t axisMask() const { return mask_; }

 private:
  AdmittanceParams p_;
  std::uint8_t mask_ = 0;
  int force_axis_ = -1;
  Twist v_ = Twist::Zero();
};

}  // namespace phri::force
