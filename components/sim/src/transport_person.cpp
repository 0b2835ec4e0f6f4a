#include "phri/sim/transport_person.hpp"

#include <algorithm>

namespace phri::sim {

const char* toString(TransportPhase p) {
  switch (p) {
    case TransportPhase::Lead: return "lead";
    case TransportPhase::LetGo: return "let_go";
    case TransportPhase::Carry: return "carry";
    case TransportPhase::Delivered: return "delivered";
  }
  return "?";
}

template <class A>
void TransportPersonSpec::fields(A& r) {
  r.optional("lower_mm", lower_mm);
  r.optional("lower_speed_mm_s", lower_speed_mm_s);
  r.optional("stand_s", stand_s);
  r.optional("hold_low_s", hold_low_s);
  r.optional("take_lift_mm", take_lift_mm);
  r.optional("take_after_s", take_after_s);
  r.required("carry", carry);
  r.required("destination_mm", destination_mm);
}

config::Issues TransportPersonSpec::validate() const {
  using config::formatNumber;
  using config::requireThat;
  config::Issues is;
  requireThat(is, lower_mm > 0 && lower_mm <= 600, "lower_mm", "expected in (0, 600], got " + formatNumber(lower_mm));
  requireThat(is, lower_speed_mm_s > 0, "lower_speed_mm_s", "expected > 0, got " + formatNumber(lower_speed_mm_s));
  requireThat(is, stand_s >= 0, "stand_s", "expected >= 0, got " + formatNumber(stand_s));
  requireThat(is, hold_low_s >= 0, "hold_low_s", "expected >= 0, got " + formatNumber(hold_low_s));
  requireThat(is, take_lift_mm >= 0, "take_lift_mm", "expected >= 0, got " + formatNumber(take_lift_mm));
  requireThat(is, take_after_s >= 0, "take_after_s", "expected >= 0, got " + formatNumber(take_after_s));
  return is;
}

TransportPerson::TransportPerson(const HumanSpec& lead, const TransportPersonSpec& spec, const Eigen::Vector3d& grip)
    : lead_(lead), spec_(spec), leader_(lead, grip), hand_(grip) {}

void TransportPerson::hear(Heard h, double t) {
  if (carrier_) carrier_->hear(h, t - took_at_);
  else if (phase_ == TransportPhase::Lead) leader_.hear(h, t);
}

double TransportPerson::drop(double since_end_s) const {
  return std::clamp((since_end_s - spec_.stand_s) * spec_.lower_speed_mm_s, 0.0, spec_.lower_mm);
}

double TransportPerson::walkLeg(Person& p, double leg_t, double t, double dt, const Eigen::Vector3d& robot_hand, bool frozen) {
  p.step(leg_t, robot_hand, frozen);
  double dz = 0;
  if (p.atPathEnd()) {
    if (leg_end_ < 0) leg_end_ = t;
    dz = drop(t - leg_end_);
  }
  const Eigen::Vector3d before = hand_;
  hand_ = p.hand() - Eigen::Vector3d(0, 0, dz);
  velocity_ = p.atPathEnd() && dt > 0 ? Eigen::Vector3d((hand_ - before) / dt) : p.velocity();
  return dz;
}

void TransportPerson::step(double t, const Eigen::Vector3d& robot_hand, bool object_held, double object_lift_mm, bool frozen) {
  const double dt = std::max(0.0, t - t_);
  t_ = t;
  if (frozen) {  // an emergency stop: what they were doing at a path's end waits with them
    if (leg_end_ >= 0) leg_end_ += dt;
    if (low_since_ >= 0) low_since_ += dt;
  }
  switch (phase_) {
    case TransportPhase::Lead:
      if (walkLeg(leader_, t, t, dt, robot_hand, frozen) >= spec_.lower_mm) {
        if (low_since_ < 0) low_since_ = t, lowered_object_s_ = t;
        if (t - low_since_ >= spec_.hold_low_s && !frozen) phase_ = TransportPhase::LetGo;
      }
      break;
    case TransportPhase::LetGo:
      velocity_.setZero();
      if (object_held && object_lift_mm >= spec_.take_lift_mm) {
        if (lifted_since_ < 0) lifted_since_ = t;
        if (t - lifted_since_ >= spec_.take_after_s && !frozen) {
          phase_ = TransportPhase::Carry;
          took_at_ = t;
          carrier_.emplace(spec_.carry, robot_hand);  // they hold the object where the robot holds it
          released_ = false, leg_end_ = -1, low_since_ = -1;
          carrier_->step(0, robot_hand);
          hand_ = carrier_->hand();
        }
      } else {
        lifted_since_ = -1;
      }
      break;
    case TransportPhase::Carry:
      if (walkLeg(*carrier_, t - took_at_, t, dt, robot_hand, frozen) >= spec_.lower_mm && !lowered_load_s_) lowered_load_s_ = t;
      if (!object_held) phase_ = TransportPhase::Delivered;  // the robot let go: they have the load
      break;
    case TransportPhase::Delivered: velocity_.setZero(); break;
  }
}

Eigen::Vector3d TransportPerson::pull(const Eigen::Vector3d& robot_hand, const Eigen::Vector3d& robot_velocity) {
  if (!holds()) return Eigen::Vector3d::Zero();
  const HumanSpec& leg = carrier_ ? spec_.carry : lead_;
  const Person& p = walking();
  return leg.pull(hand_, velocity_, robot_hand, robot_velocity, released_) * p.pullFactor();
}

PHRI_CONFIG_FIELDS(TransportPersonSpec)

}  // namespace phri::sim
