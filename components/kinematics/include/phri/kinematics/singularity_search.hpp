// A numerical search for a chain's singular configurations (section 3.3.5): descents of
// sigma_min(W J) from random configurations within the joint limits, then, for each point
// reached, the fewest joints whose values alone keep the Jacobian singular whatever the others
// (a family, as Table 3.5 lists them). Compared with the robot file's list. Not for the loop.
#pragma once

#include "phri/kinematics/kinematics.hpp"

#include <string>
#include <utility>
#include <vector>

namespace phri::kin {

struct SingularitySearchSettings {
  int starts = 1500;                // random configurations descended from
  unsigned seed = 1;
  int max_iterations = 100;         // per descent
  double converged_sigma = 1e-13;   // a descent ends on the singular set below this sigma_min(W J)
  int family_samples = 24;          // random draws of the free joints that must all stay singular
  double family_sigma = 1e-6;       // ... below this sigma_min(W J)
  double same_value_rad = 1e-5;     // two points on one family: the same joints within this
};

struct FoundFamily {
  std::vector<std::pair<int, double>> joints;  // (0-based joint, value in rad), by joint
  // Joints singular only in combination: points of the same joints whose values differ (a
  // relation such as q8 + q9 = 90 deg, which no list of joint values can say). Empty for most.
  std::vector<int> related;
  // For two related joints a, b whose sum (sign +1) or difference (-1) stays the same over the
  // points: q_a + sign q_b = relation_rad (mod pi). 0: no such relation found.
  int relation_sign = 0;
  double relation_rad = 0;
  int points = 0;        // descents that ended on it
  std::string listed_as; // the robot file's condition it is, "" if none
};

struct SingularitySearchResult {
  std::vector<FoundFamily> families;   // fewest joints first, then by joint and value
  std::vector<std::string> not_found;  // the robot file's conditions no descent ended on
  int descents = 0;
  int converged = 0;     // descents that reached converged_sigma within the limits
  int unidentified = 0;  // converged, but no proper subset of the joints keeps it singular
};

// sigma_min of the 6 x n Jacobian with its linear rows scaled by 1 / length_scale_mm.
double scaledSigmaMin(const ChainModel& model, ChainData& data, const JointVector& q);

SingularitySearchResult searchSingularities(const ChainModel& model, const SingularitySearchSettings& settings);

}  // namespace phri::kin
