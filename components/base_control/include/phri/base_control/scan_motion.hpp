// Moving obstacles from the laser alone: each new scan against one about `baseline_s` older, both
// in a frame dead-reckoned from the platform's own commands. A point whose nearest older point lies
// farther than the laser's noise explains, and nearer than any obstacle could move, is moving, at
// that displacement over the interval (the nearest neighbour sees the component along the
// obstacle's surface normal, the one that closes a gap). The platform guard brakes for where
// such points will be by the time the platform could stop: a pedestrian crossing its path.
#pragma once

#include "phri/base_control/scan.hpp"
#include "phri/base_control/ves_params.hpp"

#include <array>
#include <vector>

namespace phri::base {

struct MovingPoint {  // platform frame, now
  double x_mm = 0, y_mm = 0, vx_mm_s = 0, vy_mm_s = 0;
};

class ScanMotion {
 public:
  ScanMotion();
  // A new scan (call once per scan, at its arrival) with the platform's pose then: refreshes moving().
  void update(const Ranges& scan, const BeamTable* beams, const ScanMotionParams& p, double stamp_s,
              const DeadReckoning& pose);
  const std::vector<MovingPoint>& moving() const { return moving_; }
  void reset();

 private:
  struct Scan {
    std::vector<double> x, y;  // odometry frame; NaN: no reading
    double laser_x = 0, laser_y = 0, laser_yaw = 0, angle_min = 0, increment = 0, stamp_s = 0;
    bool valid = false;
  };
  static constexpr int kSlots = 4;
  std::array<Scan, kSlots> ring_;
  int newest_ = -1;
  std::vector<MovingPoint> moving_;
};

}  // namespace phri::base
