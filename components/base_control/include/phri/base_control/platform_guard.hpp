// The platform guard, the base's hard stage: whatever the VES asks, the speed along the motion stays
// within what the platform can brake from (at its deceleration, after one period held) before its
// footprint plus a margin meets a laser point in its corridor; backwards at most max_reverse_mm_s
// on a differential platform (the laser does not see behind).
#pragma once

#include "phri/base_control/scan_memory.hpp"
#include "phri/base_control/scan_motion.hpp"
#include "phri/base_control/ves.hpp"

namespace phri::base {

// Scales (vx, vy) down to the guard's bound; returns whether it did. free_ahead_mm: the corridor's
// free travel (unchanged when the platform is not moving).
// Moving points count as far as they could reach (ScanMotionParams::assumed_speed_mm_s at least)
// by the time the platform, braking now, would stop; remembered
// points (ScanMemory, outside the laser's field) as seen.
bool platformGuard(const VesParams& p, const Ranges& scan, const BeamTable* beams, double dt, double& vx, double& vy,
                   double& free_ahead_mm, const std::vector<MovingPoint>* moving = nullptr,
                   const std::vector<MovingPoint>* remembered = nullptr);

}  // namespace phri::base
