#include "phri/supervisor/speech_params.hpp"

#include <cmath>

namespace phri::supervisor {

using config::formatNumber;
using config::requireThat;

std::string ruleName(Phrase p) {
  const bool safety = p == Phrase::EmergencyStop || p == Phrase::EstopReset;
  return std::string(safety ? "safety." : "ves.") + config::enumName(p);
}

std::optional<Phrase> phraseOfRule(const std::string& rule) {
  for (const auto& n : enumNames(Phrase{}))
    if (ruleName(n.value) == rule) return n.value;
  return std::nullopt;
}

Priority priorityOf(Phrase p) {
  switch (p) {
    case Phrase::EmergencyStop: return Priority::Urgent;
    case Phrase::MoveRight:
    case Phrase::MoveLeft:
    case Phrase::PullHard:
    case Phrase::PushHard:
    case Phrase::TooFast: return Priority::Warning;
    case Phrase::Proceed:
    case Phrase::EstopReset: return Priority::Info;
  }
  return Priority::Info;
}

const std::string& PhraseBook::text(Phrase p) const {
  switch (p) {
    case Phrase::MoveRight: return move_right;
    case Phrase::MoveLeft: return move_left;
    case Phrase::Proceed: return proceed;
    case Phrase::PullHard: return pull_hard;
    case Phrase::PushHard: return push_hard;
    case Phrase::TooFast: return too_fast;
    case Phrase::EmergencyStop: return emergency_stop;
    case Phrase::EstopReset: return estop_reset;
  }
  return proceed;
}

template <class A>
void PhraseBook::fields(A& r) {
  r.optional("move_right", move_right);
  r.optional("move_left", move_left);
  r.optional("proceed", proceed);
  r.optional("pull_hard", pull_hard);
  r.optional("push_hard", push_hard);
  r.optional("too_fast", too_fast);
  r.optional("emergency_stop", emergency_stop);
  r.optional("estop_reset", estop_reset);
}

config::Issues PhraseBook::validate() const {
  config::Issues is;
  for (const auto& n : enumNames(Phrase{})) {
    const std::string& s = text(n.value);
    requireThat(is, !s.empty() && s.size() <= 200, n.name, "expected 1..200 characters, got " + std::to_string(s.size()));
  }
  return is;
}

template <class A>
void SpeechRuleParams::fields(A& r) {
  r.optional("phi1_low_deg", phi1_low_deg);
  r.optional("phi1_high_deg", phi1_high_deg);
  r.optional("l2_low_mm", l2_low_mm);
  r.optional("l2_high_mm", l2_high_mm);
  r.optional("f2_high", f2_high);
  r.optional("f2_low", f2_low);
  r.optional("phi1_hysteresis_deg", phi1_hysteresis_deg);
  r.optional("l2_hysteresis_mm", l2_hysteresis_mm);
  r.optional("confirm_s", confirm_s);
  r.optional("min_interval_s", min_interval_s);
  r.optional("min_gap_s", min_gap_s);
  r.optional("repeat_s", repeat_s);
}

config::Issues SpeechRuleParams::validate() const {
  config::Issues is;
  requireThat(is, phi1_low_deg < phi1_high_deg, "phi1_low_deg",
              "expected phi1_low_deg < phi1_high_deg, got " + formatNumber(phi1_low_deg) + " and " + formatNumber(phi1_high_deg));
  requireThat(is, l2_low_mm < l2_high_mm, "l2_low_mm",
              "expected l2_low_mm < l2_high_mm, got " + formatNumber(l2_low_mm) + " and " + formatNumber(l2_high_mm));
  requireThat(is, 0 < f2_low && f2_low < f2_high, "f2_low",
              "expected 0 < f2_low < f2_high, got " + formatNumber(f2_low) + " and " + formatNumber(f2_high));
  requireThat(is, phi1_hysteresis_deg >= 0 && l2_hysteresis_mm >= 0, "phi1_hysteresis_deg", "expected hysteresis >= 0");
  requireThat(is, confirm_s >= 0 && confirm_s <= 5, "confirm_s", "expected in [0, 5], got " + formatNumber(confirm_s));
  requireThat(is, min_gap_s >= 0 && min_interval_s >= min_gap_s, "min_interval_s",
              "expected min_interval_s >= min_gap_s >= 0, got " + formatNumber(min_interval_s) + " and " + formatNumber(min_gap_s));
  requireThat(is, repeat_s >= min_gap_s, "repeat_s", "expected >= min_gap_s, got " + formatNumber(repeat_s));
  return is;
}

PHRI_CONFIG_FIELDS(PhraseBook)
PHRI_CONFIG_FIELDS(SpeechRuleParams)

}  // namespace phri::supervisor
