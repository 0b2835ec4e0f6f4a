// The BarrettHand BH8 as the simulator's gripper: three fingers (F1, F2 on the spread axis, F3
// fixed), each flexing 0..finger_max at its own speed until it meets the object (its contact
// angle) and then pressing on it, a strain that grows past the contact until the finger stalls
// (the hand's TorqueSwitch behaviour); the spread of F1/F2 0..180 deg. A grasp is all three
// fingers stalled on the object while closing. Pure: phri-sim puts it on the gripper topics.
#pragma once

#include "phri/core/config.hpp"

#include <array>
#include <optional>

namespace phri::sim {

struct Bh8Params {
  double finger_max_rad = 2.44;        // 140 deg at the inner link
  double close_speed_rad_s = 2.4;      // the full range in about 1 s
  double open_speed_rad_s = 2.4;
  double spread_max_rad = 3.14159;     // 180 deg
  double spread_speed_rad_s = 3.1;
  double contact_stiffness_per_rad = 8;  // strain per rad past the contact angle
  double stall_strain = 0.5;           // a finger pressing this hard stops (strain 1 = the gauge's range)
  double open_diameter_mm = 180;       // a handle this thick touches the fingers fully open
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

enum class GripperAction { Stop, Open, Close, Spread };

struct GripperState {
  std::array<double, 3> finger_rad{};
  double spread_rad = 0;
  std::array<double, 3> strain{};      // 0..1
  std::array<bool, 3> stalled{};
  bool grasped = false;
  bool moving = false;
};

class Bh8Sim {
 public:
  explicit Bh8Sim(const Bh8Params& p) : p_(p) {}
  // Open, Close, Stop, or Spread to spread_rad (clamped to the range).
  void command(GripperAction a, double spread_rad = 0);
  // The contact angle of a cylindrical handle of this diameter between the fingers.
  double contactAngle(double diameter_mm) const;
  // Advance by dt. `handle_diameter_mm`: the handle between the fingers, if any.
  void step(double dt, std::optional<double> handle_diameter_mm);
  // The emergency stop: every motion stops where it is (the strain it holds stays).
  void halt() { action_ = GripperAction::Stop, spread_target_.reset(); }
  const GripperState& state() const { return s_; }

 private:
  Bh8Params p_;
  GripperAction action_ = GripperAction::Stop;
  std::optional<double> spread_target_;
  GripperState s_;
};

}  // namespace phri::sim
