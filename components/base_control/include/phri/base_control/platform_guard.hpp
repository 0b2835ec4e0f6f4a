// The platform guard, the base's hard stage: whatever the VES asks, the speed along the motion stays
// within what the platform can brake from (at its deceleration, after one period held) before its
// footprint plus a margin meets a laser point in its corridor; backwards at most max_reverse_mm_s
// on a differential platform (the laser does not see behind).
#pragma once

#include "phri/base_control/ves.hpp"

namespace phri::base {

// Scales (vx, vy) down to the guard's bound; returns whether it did. free_ahead_mm: the corridor's
// free travel (unchanged when the platform is not moving).
bool platformGuard(const VesParams& p, const Ranges& scan, const BeamTable* beams, double dt, double& vx, double& vy,
                   double& free_ahead_mm);

}  // namespace phri::base
