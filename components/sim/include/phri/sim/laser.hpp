// The laser range finder (Hokuyo URG-04LX by default): beams ray-cast against the world from its
// mounting on the platform, with range noise. Ranges follow REP 117: +inf for no return within
// range_max, -inf for an object closer than range_min.
#pragma once

#include "phri/sim/world.hpp"

#include <random>

namespace phri::sim {

struct LaserParams {
  int beams = 682;
  double fov_deg = 239.77;
  double range_min_mm = 20, range_max_mm = 4095;
  double noise_sd_mm = 10;   // URG-04LX: +-10 mm up to 1 m (1 % beyond: ignored here)
  double rate_hz = 10;
  std::array<double, 3> mount_xy_yaw{};  // on the platform: x_mm, y_mm, yaw_deg
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
  double angleMin() const { return -0.5 * fov_deg * M_PI / 180.0; }
  double angleIncrement() const { return beams > 1 ? fov_deg * M_PI / 180.0 / (beams - 1) : 0.0; }
};

class LaserSim {
 public:
  explicit LaserSim(const LaserParams& p, unsigned seed = 1);
  // One scan from the platform pose into `ranges_mm` (resized to beams once).
  void scan(const Primitives& world, const Pose2& platform, std::vector<float>& ranges_mm);
  const LaserParams& params() const { return p_; }

 private:
  LaserParams p_;
  std::vector<double> cos_, sin_;  // beam directions in the laser frame
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace phri::sim
