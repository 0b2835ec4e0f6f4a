// The wrist force/torque sensor as a real one misreads: gravity of a plate inside the sensor (whose
// weight the factory zero captured at one orientation) and of an asymmetric end effector, a zero
// offset, a bias drift and noise, clipped at the measuring range. Its parameters belong to the
// simulator alone: force sensing must calibrate the resulting errors away (chapter 5).
#pragma once

#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

#include <optional>
#include <random>

namespace phri::sim {

using Wrench = Eigen::Matrix<double, 6, 1>;  // N, N.m

struct FtSensorParams {
  double plate_mass_kg = 0.5;                   // Fig 5.2: about 0.5 kg
  std::array<double, 3> plate_com_mm{0, 0, 8};  // sensor frame
  std::array<double, 3> zero_rpy_deg{0, 90, 0};  // orientation of the factory zero (point down)
  double tool_mass_kg = 0.65;
  std::array<double, 3> tool_com_mm{18, -11, 65};  // asymmetric: roll matters too
  std::array<double, 6> offset{0.8, -0.5, 1.2, 0.02, -0.015, 0.01};  // N, N.m
  double noise_force_n = 0.02, noise_torque_nm = 0.001;
  double drift_force_n_sqrt_s = 0.0, drift_torque_nm_sqrt_s = 0.0;  // random walk of the bias
  double range_force_n = 200, range_torque_nm = 10;
  double rate_hz = 100;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

class FtSensorSim {
 public:
  explicit FtSensorSim(const FtSensorParams& p, unsigned seed = 1);
  // One reading, in the sensor frame, for the sensor's rotation R (sensor to arm base, z up) and
  // an external wrench at the sensor origin given in the arm base frame. dt advances the drift.
  Wrench read(const kin::Mat3& R, const Wrench& external_base, double dt);
  // The same without noise or drift: what a perfect average would give.
  Wrench mean(const kin::Mat3& R, const Wrench& external_base) const;
  bool saturated(const Wrench& w) const;
  const FtSensorParams& params() const { return p_; }

 private:
  FtSensorParams p_;
  Wrench zero_;  // what the factory zero subtracted
  Wrench drift_ = Wrench::Zero();
  std::mt19937 rng_;
  std::normal_distribution<double> n01_{0.0, 1.0};
  Wrench gravity(const kin::Mat3& R) const;
};

// How the simulated person reacts to the robot's spoken advice (§6.5): reaction_s after hearing
// "move to my right/left" they stop walking their path and step to the right/left of the way they
// lead the robot (their path's direction there: the robot follows behind them) at side_speed, until
// they hear "you can proceed as you wish" (and react to it) or have stepped max_side_mm; then they
// walk the rest of their path shifted by what they stepped. A person who leads also waits for the
// robot: while its hand is more than wait_lag_mm behind theirs they do not walk on (0: never wait).
struct AdviceReaction {
  double reaction_s = 1.0;
  double side_speed_mm_s = 200;
  double max_side_mm = 1500;
  double wait_lag_mm = 0;
  double back_deg = 0;  // the side step turned this much back toward the robot (room for it to turn)
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// The human partner who holds the robot's hand and walks a path (world frame, mm).
struct HumanSpec {
  std::vector<std::array<double, 2>> path_mm;  // waypoints; the hand follows it at speed
  double speed_mm_s = 300;
  double start_s = 0;
  double hand_height_mm = 900;                // above the floor
  double stiffness_n_mm = 0.05, damping_n_s_mm = 0.01;  // the arm's pull: spring-damper
  double max_force_n = 40;
  // A person cannot hold a hand farther than this from their own: past it they let go (the pull is
  // zero from then on). A robot that cannot keep up loses the person's hand, it is not dragged on.
  double release_distance_mm = 400;
  // Once at the path's end the person stands and holds the hand where it is: their pull fades with
  // this time constant (they stop leading). 0: they go on pulling toward where they stand, and the
  // robot comes to them.
  double stand_fade_s = 0;
  std::optional<AdviceReaction> reacts_to_advice;  // none: the person walks their path whatever is said
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
  // Where the human's hand is at t, and how fast it moves.
  Eigen::Vector3d handAt(double t, Eigen::Vector3d* velocity = nullptr) const;
  // Where the person's hand is at t when they took the robot's hand at `grip` at t = 0 (the path
  // moved to start there), and how fast it moves.
  Eigen::Vector3d handFrom(const Eigen::Vector3d& grip, double t, Eigen::Vector3d* velocity) const {
    return grip + handAt(t, velocity) - handAt(0);
  }
  // The pull on the robot's hand (world frame, N): spring-damper toward the person's hand, limited
  // to max_force_n. The offline runner and the simulator both use it.
  Eigen::Vector3d pull(const Eigen::Vector3d& human_hand, const Eigen::Vector3d& human_velocity,
                       const Eigen::Vector3d& robot_hand, const Eigen::Vector3d& robot_velocity) const;
  // The same while the person holds on; `released` latches when the hands are farther apart than
  // release_distance_mm, and the pull is zero from then on.
  Eigen::Vector3d pull(const Eigen::Vector3d& human_hand, const Eigen::Vector3d& human_velocity,
                       const Eigen::Vector3d& robot_hand, const Eigen::Vector3d& robot_velocity, bool& released) const {
    released = released || (human_hand - robot_hand).norm() > release_distance_mm;
    return released ? Eigen::Vector3d::Zero() : pull(human_hand, human_velocity, robot_hand, robot_velocity);
  }
  // When the person reaches the end of the path (start_s + its length / speed).
  double stopsAt() const;
  // What the pull is multiplied by at t (stand_fade_s): 1 while walking.
  double pullFactor(double t) const;
};

// What the person heard the robot say (the rules that concern them).
enum class Heard { MoveRight, MoveLeft, Proceed };

// The person over time: their hand on the path from where they took the robot's hand (`grip`),
// plus what they stepped aside on advice (AdviceReaction). Stepped at the simulation's rate.
// Without a reaction (or with nothing heard) hand(t) is exactly HumanSpec::handFrom(grip, t).
class Person {
 public:
  Person(const HumanSpec& spec, const Eigen::Vector3d& grip) : spec_(spec), grip_(grip) {}
  void hear(Heard h, double t);
  // Advance to t (non-decreasing): the hand and its velocity there. `robot_hand`: where the robot's
  // hand is (AdviceReaction::wait_lag_mm).
  // `frozen`: they stand where they are (the robot stopped on an emergency stop: they wait for it).
  void step(double t, const Eigen::Vector3d& robot_hand, bool frozen = false);
  const Eigen::Vector3d& hand() const { return hand_; }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  // The time along the path (t less what was spent stepping aside).
  double pathTime() const { return path_t_; }
  bool atPathEnd() const { return path_t_ >= spec_.stopsAt(); }
  double pullFactor() const { return spec_.pullFactor(path_t_); }
  std::optional<double> steppedAsideAt() const { return aside_at_; }  // when they first began to step aside
  double sideOffsetMm() const { return offset_.norm(); }

 private:
  const HumanSpec& spec_;
  Eigen::Vector3d grip_;
  Eigen::Vector3d hand_ = Eigen::Vector3d::Zero(), velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero(), dir_ = Eigen::Vector2d::Zero();
  double t_ = 0, path_t_ = 0, paused_ = 0, stepped_ = 0;
  bool started_ = false, stepping_ = false;
  std::optional<double> begin_at_, end_at_, aside_at_;  // when stepping aside begins, ends (after reacting)
  std::optional<Heard> pending_;
  Eigen::Vector2d walking_ = Eigen::Vector2d(1, 0);  // the path's last direction of travel
};

}  // namespace phri::sim
