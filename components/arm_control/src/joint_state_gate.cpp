#include "phri/arm_control/joint_state_gate.hpp"

#include <algorithm>
#include <cmath>

namespace phri::arm {

const char* toString(GateVerdict v) {
  switch (v) {
    case GateVerdict::Stale: return "stale";
    case GateVerdict::BadAndStale: return "bad_and_stale";
    case GateVerdict::Braking: return "braking";
    case GateVerdict::Use: return "use";
  }
  return "unknown";
}

JointStateGate::JointStateGate(const kin::ChainModel& model, double period_s) : model_(model), dt_(period_s) {
  const int n = model.nq();
  candidate_.setZero(n);
  measured_qdot_.setZero(n);
  d_.q.setZero(n);
  d_.command.setZero(n);
}

void JointStateGate::reject(double received_s, const char* field, const char* why) {
  if (received_s == rejected_received_s_) return;  // this sample was counted already
  rejected_received_s_ = received_s;
  d_.rejected_field = field;
  d_.rejected_why = why;
}

const GateDecision& JointStateGate::tick(double now_s, const JointSample* s, const JointVector* recent,
                                         std::size_t recent_count, const JointVector& last_sent, double last_command_s) {
  const int n = model_.nq();
  d_.became_stale = false;
  d_.resume_gap_s = -1;
  d_.rejected_field = d_.rejected_why = nullptr;
  const bool fresh = s != nullptr && now_s - s->received_s < 3.0 * dt_;
  if (!fresh) {
    d_.became_stale = !stale_;
    stale_ = true;
    d_.verdict = GateVerdict::Stale;
    return d_;
  }
  if (stale_) {
    // Nothing was ever commanded: the first sample starts the task, it resumes nothing.
    if (recent_count > 0) d_.resume_gap_s = now_s - last_command_s - dt_;
    stale_ = false;
  }
  const char* why = nullptr;
  if (s->position_count != static_cast<std::size_t>(n) || s->position == nullptr) {
    why = "wrong number of positions";
  } else {
    for (int i = 0; i < n; ++i) candidate_[i] = s->position[i];
    if (!candidate_.allFinite()) why = "non-finite value";
    else if (candidate_.cwiseAbs().maxCoeff() > 4 * M_PI) why = "absurd value (beyond 4 pi rad)";
  }
  if (why) {
    reject(s->received_s, "joint_states.position", why);
    if (!has_good_ || now_s - good_received_s_ > 3.0 * dt_) {
      d_.verdict = GateVerdict::BadAndStale;
      return d_;
    }
    d_.verdict = GateVerdict::Use;  // d_.q: the last good state holds while it is fresh
    return d_;
  }
  good_received_s_ = s->received_s;
  has_good_ = true;
  const double age = now_s - s->received_s;
  bool braking = false;
  if (s->velocity_count == static_cast<std::size_t>(n) && s->velocity != nullptr && recent_count > 0) {
    for (int i = 0; i < n; ++i) measured_qdot_[i] = s->velocity[i];
    if (!measured_qdot_.allFinite()) reject(s->received_s, "joint_states.velocity", "non-finite value");
    else braking = !drivesFollowRecentCommands(model_, measured_qdot_, recent, recent_count, dt_);
  }
  if (braking) {
    d_.command = brakingContinuation(model_, measured_qdot_, age + dt_);
    d_.verdict = GateVerdict::Braking;
    return d_;
  }
  d_.q = candidate_;
  // The sample moved forward by its age with the last command: where the joints are now. The hard
  // stage's braking bound counts the hold of the command it computes (to its deadline), not the age of
  // the position it starts from. Only a sample more than a period late was moved before (by what it
  // was late): a timer-triggered loop controlled from positions up to a period old, and live the
  // arm reached q2's limit braking toward it (a position fault in Fig 6.13).
  if (age > 0 && recent_count > 0) d_.q += last_sent * std::min(age, 3.0 * dt_);
  d_.verdict = GateVerdict::Use;
  return d_;
}

}  // namespace phri::arm
