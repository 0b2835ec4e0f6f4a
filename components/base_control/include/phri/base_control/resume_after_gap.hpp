#pragma once
// How phri-base-control resumes after it stalled past its command deadline (no command for more
// than 2 periods): the drives braked meanwhile, so the VES continues from their measured velocity.
// Without fresh odometry (a host stall delays it too) it sends nothing until some arrives: the
// drives keep braking on their own, while resuming "from rest" during their braking asked them for
// a jump (wheel accelerations of 18-58 rad/s^2 against 12 after 40-90 ms stalls). After waiting
// wait_s for it (counted from the first tick after the gap: a gap longer than wait_s still waits
// for the odometry that the stall held back), the drives have braked to rest.
namespace phri::base {

enum class Resume {
  NoGap,         // commands flowed: the VES continues from its last command
  FromMeasured,  // from the measured velocity
  Wait,          // send nothing this tick (no fresh odometry yet)
  FromRest,      // waited wait_s without odometry: from rest
};

// gap_s: since the last command sent; waited_s: since the first tick that found the gap (0 on it);
// measured: a fresh odometry velocity exists (BaseInputGate::measuredVelocity), the one to resume
// from with FromMeasured; last_at_rest: the last command sent was zero (the drives stand: from rest
// at once, no odometry needed).
Resume resumeAfterGap(double gap_s, double waited_s, double period_s, bool measured, bool last_at_rest, double wait_s);

}  // namespace phri::base
