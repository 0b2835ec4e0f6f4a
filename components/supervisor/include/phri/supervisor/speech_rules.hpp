// The speech rules of §6.5: what the robot tells the person, from the VES parameters (phi1, L2) and
// the obstacles' repulsive force F2. Eq 6.27 (move to my right), Eq 6.28 (move to my left), "you can
// proceed as you wish" once the repulsion is weak again, and the three Fig 6.15 situations. Pure: the
// supervisor process feeds it phri/base/ves_state, the offline mobile runner feeds it the VES's state.
#pragma once

#include "phri/supervisor/speech_params.hpp"

#include <array>
#include <optional>
#include <string>

namespace phri::supervisor {

struct VesReading {
  double t_s = 0;
  double phi1_rad = 0, l2_mm = 0, f2 = 0;
  bool valid = false;  // false: the VES has no arm state (the rules say nothing and forget)
  double f_way = 0;    // the repulsion against the way to the hand (VesState::f_way; phri's)
};

struct Utterance {
  Phrase phrase = Phrase::Proceed;
  Priority priority = Priority::Info;
  double t_s = 0;
  VesReading cause;   // the VES values that made the rule fire
  double condition_s = 0;  // when its condition began to hold (the advice's reaction time is t_s - condition_s)
};

class SpeechRules {
 public:
  explicit SpeechRules(const SpeechRuleParams& p);
  // One VES sample (time stamps non-decreasing): at most one phrase to say now.
  std::optional<Utterance> step(const VesReading& v);
  // The direction the person was told, until "proceed" (or nothing).
  std::optional<Phrase> advised() const { return advised_; }

 private:
  struct Latch {  // a condition with hysteresis and a confirmation time
    bool on = false;
    double since = 0;
  };
  bool confirmed(const Latch& l, double t) const { return l.on && t - l.since >= p_.confirm_s - 1e-9; }
  static void set(Latch& l, bool enter, bool stay, double t);
  bool maySay(Phrase ph, double t) const;
  std::optional<Utterance> say(Phrase ph, const VesReading& v, double since);

  SpeechRuleParams p_;
  Latch phi1_low_, phi1_high_, l2_low_, l2_high_, f2_strong_, f2_quiet_, way_strong_;
  Latch right_, left_, pull_, push_, fast_, clear_, blocked_, blocked_ahead_;
  std::optional<Phrase> advised_, comfort_, last_direction_;  // last_direction_: the last direction advice on this walk
  std::array<double, kPhraseCount> last_said_{};
  double last_any_ = -1e9;
  bool beside_advice_ = false;  // the advice now given was repeated because the way was blocked beside
};

}  // namespace phri::supervisor
