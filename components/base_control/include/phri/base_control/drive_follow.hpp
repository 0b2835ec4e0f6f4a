#pragma once
// Whether the platform's drives follow the commands this controller sends, judged from odometry.
// A command stream cut on its way to the drives (a link down in one direction, a driver restart)
// leaves the drives braked while the VES, seeing its own commands, ramps on: when the stream
// comes back, its first commands would ask the drives for a jump. Seen as a gap between the last
// command and the measured velocity that the acceleration limits cannot explain.
#include "phri/base_control/input_gate.hpp"
#include "phri/base_control/ves.hpp"

namespace phri::base {

// window_s: the lag a following drive may show (command latency, odometry period and its
// finite difference); the gap allowed is what the VES's acceleration limits reach in it.
bool drivesFollow(const BaseCommand& last, const PlatformVelocity& measured, const VesParams& p, double window_s);

}  // namespace phri::base
