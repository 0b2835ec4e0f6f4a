// Base control (chapter 6): the Virtual Elastic System between the arm and the platform, the
// dynamical-systems obstacle avoidance from range readings, and the decoupling twist for the arm.
// Frame {0} is the arm base on the platform: x forward, z up, the shoulder at y = -L_SB (right
// side); the platform turns about z through its origin. Units: mm, rad, s.
#pragma once

#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

#include <array>
#include <vector>

namespace phri::base {

using kin::Vec3;

// One VES spring (Eq 6.1-6.18 for phi1, L2; 6.33 for phi3), Table C.1 names.
struct SpringParams {
  double min = 0, max = 0, rest = 0;  // limits and the equilibrium value (phi_{1,0}, L_{2,0})
  double sigma_f = 0;                 // K_f decay (Eq 6.8, 6.15)
  double lambda_e = 0, kappa_e = 0, sigma_e = 0;  // stiffness (Eq 6.9, 6.16)
  double lambda_m = 1, sigma_m = 0;   // inertia (Eq 6.10, 6.17)
  double low = 0, high = 0;           // "near the limit" thresholds for the speech rules
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct DsParams {  // Eq 6.22-6.26 (mm; Table C.1's cm values times 10)
  int sectors = 31;        // virtual distance sensors over the scan (Eq 6.25's sensors)
  double beta1 = 45, beta2_mm = 300;
  double robot_radius_mm = 300;  // R_robot
  double kappa = 1000, d_mm = 300;  // re-tuned (Table C.1: 200, 20 cm): L2 moves by F2 / K_e2 mm
  double delta_theta_rad = 1e-3;
  double range_cutoff_mm = 2000;  // beyond: no effect (e^-10)
  void read(config::Reader& r);
  config::Issues validate() const;
};

struct VesParams {
  std::string platform = "differential";  // differential | holonomic
  double shoulder_base_mm = 340;  // L_SB
  SpringParams phi1{100 * M_PI / 180, 220 * M_PI / 180, 130 * M_PI / 180, 3 * M_PI / 180,
                    10, 40, 2 * M_PI / 180, 1, 10 * M_PI / 180, 110 * M_PI / 180, 200 * M_PI / 180};
  SpringParams l2{580, 700, 630, 3, 30, 70, 3, 1, 600, 590, 690};
  SpringParams phi3{150 * M_PI / 180, 270 * M_PI / 180, 210 * M_PI / 180, 3 * M_PI / 180,
                    10, 40, 2 * M_PI / 180, 1, 10 * M_PI / 180, 160 * M_PI / 180, 260 * M_PI / 180};
  DsParams ds;
  double f2_high = 150;           // Eq 6.27-6.28: "repulsive force strong enough"
  // Output saturation: within the platform's limits, and slow enough that the arm can cancel the
  // hand motion it causes (Eq 6.21; 0.35 rad/s moves a hand 0.75 m away at 260 mm/s).
  double max_speed_mm_s = 350, max_yaw_rate_rad_s = 0.35;
  double max_acceleration_mm_s2 = 600, max_yaw_acceleration_rad_s2 = 1.0;
  double scan_timeout_s = 0.3;    // older scan: stop the platform
  // The hard stage: whatever the VES asks, the platform's speed along its motion stays within what
  // it can brake from before the footprint (plus the margin) meets a laser point in its corridor.
  double guard_margin_mm = 60;
  double max_reverse_mm_s = 100;  // the laser does not see behind
  void read(config::Reader& r);
  config::Issues validate() const;
  bool holonomic() const { return platform == "holonomic"; }
};

enum class Advice { None, MoveRight, MoveLeft };
const char* toString(Advice a);

// Bits of VesState::near_limits (as in base.idl).
enum : std::uint32_t { kPhi1Low = 0x1, kPhi1High = 0x2, kL2Low = 0x4, kL2High = 0x8, kPhi3Low = 0x10, kPhi3High = 0x20 };

struct ArmPoints {  // in frame {0}
  Vec3 elbow = Vec3::Zero(), wrist = Vec3::Zero(), hand = Vec3::Zero();
};

struct Ranges {  // one scan, REP 117 values allowed (+-inf, NaN)
  const float* ranges_mm = nullptr;
  int count = 0;
  double angle_min_rad = 0, angle_increment_rad = 0;
  std::array<double, 3> mount{};  // laser on the platform: x_mm, y_mm, yaw_rad
  bool fresh = false;
};

struct VesState {
  double phi1 = 0, phi1_rate = 0, phi1_steady = 0;
  double l2 = 0, l2_rate = 0, l2_steady = 0;
  double phi3 = 0, phi3_rate = 0, phi3_steady = 0;
  double m1 = 0, f2 = 0, f_lateral = 0;
  std::uint32_t near_limits = 0;
  Advice advice = Advice::None;
  bool scan_stale = true;
  int invalid_ranges = 0;  // NaN or non-positive readings in the last scan (ignored)
  double free_ahead_mm = 0;  // corridor distance the guard allowed for
  bool guard_limited = false;  // the hard stage cut the VES's speed this step
};

struct BaseCommand {
  double vx_mm_s = 0, vy_mm_s = 0, wz_rad_s = 0;  // platform frame
  Eigen::Matrix<double, 6, 1> decoupling = Eigen::Matrix<double, 6, 1>::Zero();  // Eq 6.21, frame {0}
  bool stopped = false;  // stale scan or bad input: braking to rest
};

// Pure functions of the arm configuration (Eq 6.5-6.6, 6.13, 6.34).
double phi1Of(const ArmPoints& p, double shoulder_base_mm);
double l2Of(const ArmPoints& p, double shoulder_base_mm);
double phi3Of(const ArmPoints& p);

// Beam directions of a scan in the platform frame, computed once per scan geometry (a laser's
// angles never change): the step then costs no trigonometry per beam.
struct BeamTable {
  std::vector<double> cos, sin;
  int count = -1;
  double angle_min = 0, increment = 0, yaw = 0;
  const BeamTable& update(const Ranges& scan);  // allocates only when the geometry changes
};

// Repulsion of one scan: M1, F2 (Eq 6.22-6.26) and the lateral force of Eq 6.29, from the virtual
// sensors (each the nearest valid reading of its sector, seen from the platform centre).
struct Repulsion {
  double m1 = 0, f2 = 0, fy = 0;
  int invalid = 0;
};
Repulsion repulsion(const DsParams& p, double shoulder_base_mm, const Ranges& scan, const BeamTable* beams = nullptr);

// Free travel (mm) of a disc of `radius` along the unit direction (dx, dy) of the platform frame
// before it touches a scan point; +inf when no point lies in that corridor.
double freeTravel(const Ranges& scan, double radius, double dx, double dy, const BeamTable* beams = nullptr);

class VesController {
 public:
  explicit VesController(const VesParams& p);
  // One step: the arm's key points (frame {0}), the scan, dt.
  const BaseCommand& step(const ArmPoints& arm, const Ranges& scan, double dt);
  const VesState& state() const { return state_; }
  void reset();

 private:
  struct Spring {
    double rate = 0;  // the VES state's derivative (integrated)
  };
  double springStep(const SpringParams& p, double value, double force, Spring& s, double dt, double& steady);

  VesParams p_;
  VesState state_;
  BaseCommand cmd_;
  Spring s1_, s2_, s3_;
  BeamTable beams_;
};

}  // namespace phri::base
