// The human partner of the joint transportation (§6.5, Fig 6.17): they lead the robot by its hand
// along a first path (HumanSpec), stand, lower the robot's hand by lower_mm ("here"), hold it low
// and let go; once the robot has lifted the object take_lift_mm off its rest they wait
// take_after_s and take its other handle; they carry it with the robot along a second path (its
// own HumanSpec: speed, stiffness, reaction to advice), stand, lower the load by lower_mm and hold
// it until the robot lets go. The pull on the robot's hand is HumanSpec::pull of the leg they are
// on, while they hold (the robot's hand, or the object in it). World frame, mm, s. Pure.
#pragma once

#include "phri/sim/ft_sensor.hpp"

#include <optional>

namespace phri::sim {

struct TransportPersonSpec {
  double lower_mm = 150;          // how far they lower the hand at the object and the load at its destination
  double lower_speed_mm_s = 80;
  double stand_s = 1.0;           // at a path's end they stand this long before lowering
  double hold_low_s = 1.5;        // at the object: they hold the hand low this long, then let go
  double take_lift_mm = 50;       // the object this far above its rest ...
  double take_after_s = 2.0;      // ... for this long: they take its other handle
  HumanSpec carry;                // the walk with the object (path relative to where they take it)
  std::array<double, 2> destination_mm{};  // where they want the object (world x, y): metrics only
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

enum class TransportPhase { Lead, LetGo, Carry, Delivered };
const char* toString(TransportPhase p);

class TransportPerson {
 public:
  // `grip`: where they take the robot's hand at t = 0.
  TransportPerson(const HumanSpec& lead, const TransportPersonSpec& spec, const Eigen::Vector3d& grip);
  void hear(Heard h, double t);
  // Advance to t (non-decreasing). `object_held`: the robot's hand holds the object, lifted
  // `object_lift_mm` above its rest; `frozen`: an emergency stop (they stand and wait).
  void step(double t, const Eigen::Vector3d& robot_hand, bool object_held, double object_lift_mm, bool frozen = false);
  // The pull on the robot's hand (world, N) while they hold it or the object; zero otherwise (and
  // from when the hands were farther apart than the leg's release_distance_mm: they let go).
  Eigen::Vector3d pull(const Eigen::Vector3d& robot_hand, const Eigen::Vector3d& robot_velocity);
  bool holds() const { return (phase_ == TransportPhase::Lead || phase_ == TransportPhase::Carry) && !released_; }
  const Eigen::Vector3d& hand() const { return hand_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  TransportPhase phase() const { return phase_; }
  const Person& walking() const { return carrier_ ? *carrier_ : leader_; }  // the leg's person
  std::optional<double> loweredAtObjectS() const { return lowered_object_s_; }
  std::optional<double> tookS() const { return carrier_ ? std::optional<double>(took_at_) : std::nullopt; }
  std::optional<double> loweredLoadS() const { return lowered_load_s_; }
  // When they first stepped aside on advice (either leg), in the scenario's time.
  std::optional<double> steppedAsideAt() const {
    if (carrier_ && carrier_->steppedAsideAt()) return *carrier_->steppedAsideAt() + took_at_;
    return leader_.steppedAsideAt();
  }
  bool letGoEarly() const { return released_; }  // the hands drifted apart past release_distance_mm

 private:
  // At a leg's end: stand, then lower at lower_speed to lower_mm (the drop below the path's height).
  double drop(double since_end_s) const;
  // One leg's step (`p` at its own time leg_t): the hand on its path, lowered by the drop at its
  // end; returns the drop.
  double walkLeg(Person& p, double leg_t, double t, double dt, const Eigen::Vector3d& robot_hand, bool frozen);

  const HumanSpec& lead_;
  const TransportPersonSpec& spec_;
  Person leader_;
  std::optional<Person> carrier_;
  TransportPhase phase_ = TransportPhase::Lead;
  Eigen::Vector3d hand_ = Eigen::Vector3d::Zero(), velocity_ = Eigen::Vector3d::Zero();
  double t_ = 0, low_since_ = -1, lifted_since_ = -1, took_at_ = 0, leg_end_ = -1;
  bool released_ = false;
  std::optional<double> lowered_object_s_, lowered_load_s_;
};

}  // namespace phri::sim
