#include "phri/base_control/ves_springs.hpp"
#include "phri/base_control/ves.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace phri::base {

double phi1Of(const ArmPoints& p, double L_SB) {
  // Eq 6.5-6.6: the angle at S between SB = (0, L_SB, 0) and SE.
  const Vec3 se = p.elbow - Vec3(0, -L_SB, 0);
  const double n = se.norm();
  if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double a = std::acos(std::clamp(se.y() / n, -1.0, 1.0));
  return p.elbow.x() >= 0 ? a : 2 * M_PI - a;
}

double l2Of(const ArmPoints& p, double L_SB) { return (p.wrist - Vec3(0, -L_SB, 0)).norm(); }  // Eq 6.13

double phi3Of(const ArmPoints& p) {
  // Eq 6.34 with the errata: arccos of the normalised dot product, side from (WE x WH)_z.
  const Vec3 we = p.elbow - p.wrist, wh = p.hand - p.wrist;
  const double n = we.norm() * wh.norm();
  if (!(n > 0)) return std::numeric_limits<double>::quiet_NaN();
  const double a = std::acos(std::clamp(we.dot(wh) / n, -1.0, 1.0));
  return we.cross(wh).z() >= 0 ? a : 2 * M_PI - a;
}

double vesSpringStep(const SpringParams& p, double v, double force, double& rate, double dt, double& steady) {
  const auto sig = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  const double kf = sig((v - p.min) / p.sigma_f) + sig((p.max - v) / p.sigma_f) - 1.0;  // Eq 6.8, 6.15
  const double ke = p.lambda_e + p.kappa_e * (sig((v - p.min) / p.sigma_e) + sig((p.max - v) / p.sigma_e) - 1.0);  // 6.9
  steady = kf * force / ke + p.rest;                             // Eq 6.7, 6.14
  const double km = p.lambda_m + std::abs(v - steady) / p.sigma_m;  // Eq 6.10, 6.17 (errata: lambda_m2)
  const double kv = 2.0 * std::sqrt(ke * km);                    // Eq 6.11, 6.18: critically damped
  // Eq 6.3 / 6.12, semi-implicit in the damping so any dt stays stable.
  rate = (rate + dt * (kf * force - ke * (v - p.rest)) / km) / (1.0 + dt * kv / km);
  return rate;
}

}  // namespace phri::base
