// What the robot says and when (§6.5): the phrases, their priorities, the phrase file and the speech
// rules' thresholds. Plain aggregates read strictly from YAML; the rules are in speech_rules.hpp.
#pragma once

#include "phri/core/config.hpp"

#include <array>
#include <optional>
#include <string>

namespace phri::supervisor {

enum class Phrase { MoveRight, MoveLeft, Proceed, PullHard, PushHard, TooFast, EmergencyStop, EstopReset };
constexpr int kPhraseCount = 8;
constexpr auto enumNames(Phrase) {
  using N = config::EnumName<Phrase>;
  return std::array{N{"move_right", Phrase::MoveRight}, N{"move_left", Phrase::MoveLeft}, N{"proceed", Phrase::Proceed},
                    N{"pull_hard", Phrase::PullHard},   N{"push_hard", Phrase::PushHard}, N{"too_fast", Phrase::TooFast},
                    N{"emergency_stop", Phrase::EmergencyStop}, N{"estop_reset", Phrase::EstopReset}};
}
// The rule's name on the speech topics: "ves.move_right", "safety.emergency_stop".
std::string ruleName(Phrase p);
std::optional<Phrase> phraseOfRule(const std::string& rule);

// Safety first: an urgent phrase interrupts whatever is being said.
enum class Priority { Info, Warning, Urgent };
Priority priorityOf(Phrase p);

// What the robot says for each phrase (the thesis's English wording by default); a phrase file is
// strict: an unknown key is an error naming file, line and key.
struct PhraseBook {
  std::string move_right = "Move to my right";
  std::string move_left = "Move to my left";
  std::string proceed = "You can proceed as you wish";
  std::string pull_hard = "You pull my hand so hard";
  std::string push_hard = "You push so hard";
  std::string too_fast = "You move too fast";
  std::string emergency_stop = "Emergency stop";
  std::string estop_reset = "Emergency stop released";
  const std::string& text(Phrase p) const;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

// Thresholds. The thesis names them (phi_{1,low}, phi_{1,high}, L_{2,low}, L_{2,high}, F_{2,high})
// without values; the defaults are the VES's "near the limit" values (VesParams: phi1 110/200 deg,
// L2 590/690 mm inside the hard 100/220 deg and 580/700 mm) and F2 thresholds measured on the
// narrow-passage scenarios (docs/supervisor.md).
struct SpeechRuleParams {
  double phi1_low_deg = 110, phi1_high_deg = 200;  // Eq 6.27 / 6.28; Fig 6.15 C
  double l2_low_mm = 590, l2_high_mm = 690;        // Fig 6.15 B / Eq 6.27-6.28 and Fig 6.15 A
  double f2_high = 150;  // "the repulsive force F2 is strong enough" (Eq 6.27-6.28)
  double f2_low = 40;    // "weak enough" to proceed, and below it "no significant repulsive force"
  double phi1_hysteresis_deg = 3, l2_hysteresis_mm = 5;  // a condition ends this far back inside
  double confirm_s = 0.3;       // a condition must hold this long before it is said (one scan is no reason)
  double min_interval_s = 6;    // the same phrase is not said again sooner
  double min_gap_s = 2;         // nor any phrase but an urgent one sooner after the last
  double repeat_s = 8;          // a direction advice is repeated while its condition holds
  // After a direction advice (told to step, or since "proceed"), L2 high and F2 strong this long
  // (the way still blocked, phi1 anywhere): that advice again, at most every repeat_s (the person
  // had not stepped far enough). Not in the thesis.
  double blocked_again_s = 2;
  // The same when the way to the hand is blocked beside or behind the platform (L2 high, the force
  // against the way to the hand strong, F2 along the heading not: it faces away from what blocks
  // it), held this long. Longer than blocked_again_s: a platform that creeps past an obstacle's end
  // looks so too (offline, up to 19 s in mobile_fig6_17_short_side_step, passing by itself; a
  // repeat there sends the person further back than the handle's reach), while one stuck beside it
  // stays so (live, 48 s to the end of the run, the person waiting for it). Not in the thesis.
  double blocked_beside_s = 30;
  template <class A>
  void fields(A& a);  // the one field list: read, write and list (config::Reader, Writer, Lister)
  config::Issues validate() const;
};

}  // namespace phri::supervisor
