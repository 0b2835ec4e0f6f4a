// Admittance for physical interaction: the compensated wrench (arm base frame) becomes a desired
// hand twist for the arm controller (per-axis deadband, gain, saturation, an optional first-order
// lag = virtual mass over damping), and one axis may instead hold a force setpoint (the
// fragile-surface task of Fig 5.3: z at 2 N while x and y follow the ellipse).
#pragma once

#include "phri/force_sensing/admittance_params.hpp"
#include "phri/force_sensing/compensation.hpp"

namespace phri::force {

class Admittance {
 public:
  explicit Admittance(const AdmittanceParams& p);
  // One step: the compensated wrench, whether it is fresh (a stale stream gives zero), dt, and
  // whether the platform is past its limits (AdmittanceParams::limit_gain_scale: stiffer).
  const Twist& step(const Wrench& base, bool fresh, double dt, bool at_limits = false);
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
