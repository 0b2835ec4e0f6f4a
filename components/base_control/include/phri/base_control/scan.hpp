// One laser scan as base control reads it, and its beam directions (shared by the VES's repulsion,
// the platform guard and ScanMotion). Frame: the platform's, mm, rad.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace phri::base {

struct Ranges {  // one scan, REP 117 values allowed (+-inf, NaN)
  const float* ranges_mm = nullptr;
  int count = 0;
  double angle_min_rad = 0, angle_increment_rad = 0;
  std::array<double, 3> mount{};  // laser on the platform: x_mm, y_mm, yaw_rad
  bool fresh = false;
  std::uint64_t sequence = 0;  // changes with each new scan (moving obstacles are found scan to scan)
  double age_s = 0;            // since it was taken
};

// Beam directions of a scan in the platform frame, computed once per scan geometry (a laser's
// angles never change): the step then costs no trigonometry per beam.
struct BeamTable {
  std::vector<double> cos, sin;
  int count = -1;
  double angle_min = 0, increment = 0, yaw = 0;
  const BeamTable& update(const Ranges& scan);  // allocates only when the geometry changes
};

// The platform's pose integrated from its own commands (platform frame twists): the frame in which
// ScanMotion and ScanMemory keep earlier scans. It drifts, but only differences over seconds count.
struct DeadReckoning {
  double x_mm = 0, y_mm = 0, yaw_rad = 0;
  void move(double vx_mm_s, double vy_mm_s, double wz_rad_s, double dt);
};

}  // namespace phri::base
