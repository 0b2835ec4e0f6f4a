// Randomized scenario campaigns: scenarios drawn from a stated envelope, run offline in parallel,
// each checked against the safety invariants; the failing seeds come back as scenario files.
//   phri campaign arm --seeds 1000 --out DIR
// The envelope is in docs/scenarios.md ("Campaigns"); changing it here changes what is proven.
#pragma once

#include "phri/scenario/runner.hpp"

#include <string>
#include <vector>

namespace phri::scenario {

// The arm envelope: what a seed may draw.
struct ArmEnvelope {
  std::vector<std::string> robots;    // robot files (absolute), one per seed in turn
  int max_obstacles = 3;              // 1..max at once
  double min_gap_mm = 40, max_gap_mm = 150;  // surface gap to the chosen link part when it appears
  double max_speed_mm_s = 100;        // moving obstacles: 20..max toward the part, within 45 deg of head-on
  double min_move_s = 0.5, max_move_s = 2.0;  // how long a moving one moves before it vanishes
  double min_static_s = 2.0, max_static_s = 5.0;
  double min_radius_mm = 20, max_radius_mm = 50;
  double noise_mm = 20;               // half the seeds see the obstacles with +-noise_mm
  double duration_s = 10;
  arm::ControllerParams controller;   // every seed's controller
};

struct CampaignCase {
  unsigned seed = 0;
  std::string robot, task, parts;  // what was drawn (for the table)
  int obstacles = 0;
  bool moving = false, noisy = false;
  Metrics metrics;
  std::vector<std::string> violations;  // invariants not held
  bool unavoidable = false;             // a contact the controller reported (clearance unmet) before it came
  int unplaced_obstacles = 0;           // drawn but dropped: no placement clear of the other links
};

// The mobile envelope: a person leading the robot along a random path.
struct MobileEnvelope {
  std::string lwa, chain11;          // robot files (absolute): the LWA and the 11-DOF chain
  double min_speed_mm_s = 100, max_speed_mm_s = 1000;
  int min_segments = 1, max_segments = 4;
  double min_segment_mm = 600, max_segment_mm = 2500;
  double max_turn_deg = 180;         // between segments (180: the person turns back)
  double min_gap_mm = 1200, max_gap_mm = 1800;  // a wall across the path with a gap where it passes
  double wall_probability = 0.5, pedestrian_probability = 0.5;
  // A pedestrian appears at least this far from the platform (its path run first without it) and in
  // the laser's field: the laser sees it come. Closer or behind, nothing could avoid it; where no
  // earlier appearance on its line qualifies, it is dropped and counted (unplaced).
  double min_pedestrian_gap_mm = 1000;
  double pedestrian_view_margin_deg = 20;  // inside the laser's field by this much
  // And in the laser's field whenever it is nearer the platform than this (in the run without it):
  // a pedestrian that comes up through the blind zone behind the laser is one no laser of this kind
  // could see; such a crossing is dropped and counted (unplaced).
  double pedestrian_seen_within_mm = 1500;
  double settle_s = 8;               // the run goes on this long after the person stops
  // The person stops at the path's end: they stand and hold the hand, their pull fading with this
  // time constant (HumanSpec::stand_fade_s).
  double stand_fade_s = 0.2;
  bool person_stop = true;  // VesParams::person_stop.enabled (false: what the campaign finds without it)
  // After the person stops: at most what the platform covers accelerating from its speed then (up to
  // its speed limit) for as long as it cannot know (checkMobileCase: the pull fading from
  // max_force_n, the admittance's lag, VesParams::person_stop.still_s), then braking, plus
  // travel_tolerance_mm; at the end at rest (below max_final_speed_mm_s).
  double travel_tolerance_mm = 100;
  double max_final_speed_mm_s = 5;
};

// One seed's scenario, deterministic. The obstacles are placed against the arm's path without them.
// `unplaced` (if given) counts the drawn obstacles that found no placement clear of the other links.
Scenario armCampaignScenario(const ArmEnvelope& envelope, unsigned seed, int* unplaced = nullptr);
// The invariants of an arm run: every limit held, no input rejected, no contact unless the
// clearance stage reported it could not keep clearance (then `unavoidable`).
CampaignCase checkArmCase(const Scenario& scenario, const ScenarioResult& result, unsigned seed);
// Seeds first..first+count-1 on `jobs` threads; the cases in seed order.
std::vector<CampaignCase> runArmCampaign(const ArmEnvelope& envelope, unsigned first, int count, int jobs);

// One seed's scenario, deterministic, its pedestrian placed (placePedestrian; `unplaced` is 1 where
// it was dropped).
Scenario mobileCampaignScenario(const MobileEnvelope& envelope, unsigned seed, int* unplaced = nullptr);
// Moves the pedestrian's appearance (if any) back along its line until it appears at least
// min_pedestrian_gap_mm from the platform's path without it and in the laser's field; where not
// even t = 0 does, or where it would come nearer than pedestrian_seen_within_mm outside the
// laser's field, drops it and returns false.
bool placePedestrian(const MobileEnvelope& envelope, Scenario& scenario);
// No collision the platform drove into, no platform fault, every joint limit held, no input
// rejected, no step with phi1 or L2 past the VES's limits without advice to the person, after the
// person stops no more travel than braking and closing the gap to the rest pose (MobileEnvelope),
// and the platform at rest at the end.
CampaignCase checkMobileCase(const MobileEnvelope& envelope, const Scenario& scenario, const ScenarioResult& result,
                             unsigned seed);
std::vector<CampaignCase> runMobileCampaign(const MobileEnvelope& envelope, unsigned first, int count, int jobs);

}  // namespace phri::scenario
