// The VES and platform-guard parameters (chapter 6, Table C.1): plain aggregates read from YAML,
// so scenario files and processes can read them without linking the controller.
#pragma once

#include "phri/core/config.hpp"

#include <array>
#include <cmath>
#include <string>

namespace phri::base {

// One VES spring (Eq 6.1-6.18 for phi1, L2; 6.33 for phi3), Table C.1 names.
struct SpringParams {
  double min = 0, max = 0, rest = 0;  // limits and the equilibrium value (phi_{1,0}, L_{2,0})
  double sigma_f = 0;                 // K_f decay (Eq 6.8, 6.15)
  double lambda_e = 0, kappa_e = 0, sigma_e = 0;  // stiffness (Eq 6.9, 6.16)
  double lambda_m = 1, sigma_m = 0;   // inertia (Eq 6.10, 6.17)
  double low = 0, high = 0;           // "near the limit" thresholds for the speech rules
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
};

struct DsParams {  // Eq 6.22-6.26 (mm; Table C.1's cm values times 10)
  int sectors = 31;        // virtual distance sensors over the scan (Eq 6.25's sensors)
  double beta1 = 45, beta2_mm = 300;
  double robot_radius_mm = 300;  // R_robot
  double kappa = 1000, d_mm = 300;  // re-tuned (Table C.1: 200, 20 cm): L2 moves by F2 / K_e2 mm
  double delta_theta_rad = 1e-3;
  double range_cutoff_mm = 2000;  // beyond: no effect (e^-10)
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
};

// Moving obstacles from scan to scan (ScanMotion) for the platform guard.
struct ScanMotionParams {
  bool enabled = true;
  double baseline_s = 0.2;        // compare with a scan at least this old (10 Hz: two back)
  double static_mm = 50;          // nearest older point within this: static (noise 10 mm, both scans)
  double max_speed_mm_s = 2500;   // farther than this allows: a new or uncovered surface, not motion
  int search_beams = 12;          // +- beams searched around where the older scan saw the point
  double segment_mm = 200;        // older neighbours closer than this outline a surface between them
  double range_mm = 2500;         // points beyond: ignored (a surface there is sampled too sparsely to tell)
  double no_reverse_s = 5;        // after moving points were seen: no backing into the blind zone
  double assumed_speed_mm_s = 800;  // a moving point may go this fast in any direction (a brisk walk)
  template <class A>
  void fields(A& a);
  config::Issues validate() const;
};

// Points the laser saw, remembered for where it cannot see now (ScanMemory) for the platform guard.
struct ScanMemoryParams {
  bool enabled = true;
  double range_mm = 1500;   // cells nearer than this to the platform count
  double keep_s = 300;      // for at most this long after they were last seen (a beam through a cell clears it at once)
  double cell_mm = 50;      // the grid's resolution
  template <class A>
  void fields(A& a);
  config::Issues validate() const;
};

// The person stops, the platform stops. Once the person has walked (commanded the hand faster
// than walk_speed_mm_s), a hand commanded slower than still_speed_mm_s for still_s means they
// stand: the VES brakes to rest and holds there until they walk again (faster than
// walk_speed_mm_s; a slower drift of the hand does not restart it); it does not drive on to
// restore the arm's posture around a person who stands still. Restoring with the person standing
// (Fig 6.7's transformation from a compact pose) happens when they take the hand, before their
// first walk.
struct PersonStopParams {
  bool enabled = true;
  double still_speed_mm_s = 10;
  double still_s = 0.3;
  double walk_speed_mm_s = 40;
  // A walk counts once it lasted this long and the hand moved walk_mm in the world over it (the
  // platform's dead reckoning applied to the hand in frame {0}): the hand's pull as the platform
  // starts under a still person (the compact-to-ready recovery, live, on a loaded host) is
  // commanded fast for as long, but the hand keeps its place in the world, held by the person.
  double walk_s = 0.5;
  double walk_mm = 100;
  template <class A>
  void fields(A& a);
  config::Issues validate() const;
};

// The person out-walks the robot: the arm reports the hand led beyond its reach
// (ArmPoints::beyond_reach) for after_s. The person is told to slow down (Advice::SlowDown), and
// with top_speed the VES drives at the platform's top speed in the direction its springs ask (their
// equilibrium at the arm's reach is below it: a person at 300 mm/s out-walked a platform held at
// 270 mm/s of its 350).
struct OutwalkedParams {
  bool enabled = true;
  double after_s = 0.1;  // a person at 1000 mm/s pulls the hand out of reach within 0.6 s
  double hold_s = 1.0;  // the advice stays this long after the arm last reported it (no flicker)
  bool top_speed = true;
  template <class A>
  void fields(A& a);
  config::Issues validate() const;
};

enum class PlatformKind { Differential, Holonomic };
constexpr auto enumNames(PlatformKind) {
  return std::array{config::EnumName<PlatformKind>{"differential", PlatformKind::Differential},
                    config::EnumName<PlatformKind>{"holonomic", PlatformKind::Holonomic}};
}

struct VesParams {
  PlatformKind platform = PlatformKind::Differential;  // differential | holonomic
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
  // it can brake from before the footprint (plus the margin) meets a laser point in its corridor
  // ahead of its centre; one it passes beside at half the margin or more does not count.
  double guard_margin_mm = 60;
  ScanMotionParams moving;        // the guard brakes for where moving points will be
  ScanMemoryParams memory;        // and for what it saw where the laser cannot see now (behind)
  double max_reverse_mm_s = 100;  // the laser does not see behind
  // Stop when nobody holds the hand (ArmPoints::led): the platform does not drive on after the
  // person lets go. false: the VES also restores the arm's posture with nobody holding it.
  bool stop_when_not_led = true;
  PersonStopParams person_stop;
  OutwalkedParams outwalked;
  // How fast the VES's speeds come back after the arm's task scale dropped (ArmPoints::task_scale):
  // 1/s of the full speed per second.
  double follow_recovery_1_s = 2;
  template <class A>
  void fields(A& a);  // the one field list: read and write (config::Reader, config::Writer)
  config::Issues validate() const;
  bool holonomic() const { return platform == PlatformKind::Holonomic; }
};

}  // namespace phri::base
