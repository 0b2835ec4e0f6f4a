// The wrist force/torque sensor as a real one misreads: gravity of a plate inside the sensor (whose
// weight the factory zero captured at one orientation) and of an asymmetric end effector, a zero
// offset, a bias drift and noise, clipped at the measuring range. Its parameters belong to the
// simulator alone: force sensing must calibrate the resulting errors away (chapter 5).
#pragma once

#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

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

}  // namespace phri::sim
