// The arm process's input gate for joint states: what one control tick does with the newest
// sample, as a plain class (no DDS, times in seconds of a steady clock) so that its state machine
// is unit-tested without processes.
//   - no sample, or one older than 3 periods (past its 2-period deadline and a period of slack):
//     Stale, stop commanding (the drives brake on their own command deadline);
//   - a bad sample (wrong size, non-finite, beyond 4 pi): rejected, counted once however many ticks
//     read it; the last good state holds while it is fresh (Use, with it), after that BadAndStale;
//   - a good sample whose velocities match none of the recent commands (the drives brake on a late
//     command): Braking, with the command that continues their braking (brakingContinuation);
//   - otherwise Use, the position moved forward by the time the sample is late.
// After a stale stream, resume_gap_s says how long the task missed its steps.
#pragma once

#include "phri/arm_control/controller.hpp"

namespace phri::arm {

struct JointSample {
  const double* position = nullptr;
  std::size_t position_count = 0;
  const double* velocity = nullptr;
  std::size_t velocity_count = 0;
  double received_s = 0;  // when it arrived (steady clock)
};

enum class GateVerdict : std::uint8_t { Stale, BadAndStale, Braking, Use };
const char* toString(GateVerdict v);

struct GateDecision {
  GateVerdict verdict = GateVerdict::Stale;
  bool became_stale = false;       // the first stale tick of a gap (log it once)
  double resume_gap_s = -1;        // >= 0: fresh again after a stale stream, the task missed this long
  const char* rejected_field = nullptr;  // a sample rejected on this tick (counted once per sample)
  const char* rejected_why = nullptr;
  JointVector q;                   // Use: the position to control from (kept over a bad sample)
  JointVector command;             // Braking: the command to send
};

class JointStateGate {
 public:
  JointStateGate(const kin::ChainModel& model, double period_s);

  // One tick at now_s. sample: the newest one received (nullptr: none yet). recent: the last commands
  // sent, recent_count of them (0 before the first), the newest last sent at last_command_s.
  const GateDecision& tick(double now_s, const JointSample* sample, const JointVector* recent,
                           std::size_t recent_count, const JointVector& last_sent, double last_command_s);
  bool stale() const { return stale_; }

 private:
  void reject(double received_s, const char* field, const char* why);

  const kin::ChainModel& model_;
  double dt_;
  bool stale_ = false;
  bool has_good_ = false;
  double good_received_s_ = 0;
  double rejected_received_s_ = -1;
  JointVector candidate_, measured_qdot_;
  GateDecision d_;
};

}  // namespace phri::arm
