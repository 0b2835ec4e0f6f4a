// What the laser saw around the platform, kept for a while in a rolling grid in the dead-reckoned
// frame, for the directions it cannot see now (until a beam passes the cell again, or keep_s):
// a 240-degree scanner is blind behind, and a platform
// backing up (the VES restoring the arm's posture, Fig 6.7) must brake for the wall it passed, not
// only for what is in view. Inside the field of view the current scan is what counts. What walked
// into the blind zone unseen is not known: the guard also caps reversing (max_reverse_mm_s).
#pragma once

#include "phri/base_control/scan.hpp"
#include "phri/base_control/scan_motion.hpp"
#include "phri/base_control/ves_params.hpp"

#include <vector>

namespace phri::base {

class ScanMemory {
 public:
  explicit ScanMemory(const ScanMemoryParams& p);
  // A new scan taken at stamp_s with the platform at `pose`: its points mark their cells.
  void add(const Ranges& scan, const BeamTable* beams, double stamp_s, const DeadReckoning& pose);
  // Refreshes unseen(): the centres of the cells marked within keep_s, within range_mm, outside
  // `scan`'s field of view (velocities zero). Once per scan: the grid search is the costly part.
  void unseen(const Ranges& scan, double now_s, const DeadReckoning& pose);
  // The same points in the platform frame at `pose` (every step: the platform moved since).
  const std::vector<MovingPoint>& unseenAt(const DeadReckoning& pose);
  const std::vector<MovingPoint>& unseen() const { return unseen_; }
  void reset();

 private:
  void recentre(double x_mm, double y_mm);
  // The scan's beam toward (x, y) (platform frame) returns beyond it: the cell is free now.
  bool seenThrough(const Ranges& scan, double x_mm, double y_mm) const;
  float& cell(int ix, int iy) { return seen_[static_cast<std::size_t>(iy * side_ + ix)]; }

  ScanMemoryParams p_;
  int side_;                  // cells per side
  double origin_x_ = 0, origin_y_ = 0;  // the grid's corner, odometry frame
  std::vector<float> seen_;   // per cell: when last marked (s), -inf never
  std::vector<float> scratch_;
  std::vector<MovingPoint> unseen_;
  std::vector<MovingPoint> unseen_odo_;  // unseen_ in the odometry frame
};

}  // namespace phri::base
