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
  r.optional("blocked_again_s", blocked_again_s);
  r.optional("blocked_beside_s", blocked_beside_s);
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
  requireThat(is, blocked_again_s >= confirm_s && blocked_again_s <= 60, "blocked_again_s",
              "expected in [confirm_s, 60], got " + formatNumber(blocked_again_s));
  requireThat(is, blocked_beside_s >= confirm_s && blocked_beside_s <= 120, "blocked_beside_s",
              "expected in [confirm_s, 120], got " + formatNumber(blocked_beside_s));
  return is;
}

PHRI_CONFIG_FIELDS(PhraseBook)
PHRI_CONFIG_FIELDS(SpeechRuleParams)

}  // namespace phri::supervisor

#include "phri/supervisor/process_params.hpp"

namespace phri::supervisor {

template <class A>
void SupervisorParams::fields(A& r) {
  r.optional("rate_hz", rate_hz);
  r.optional("ves_timeout_s", ves_timeout_s);
  r.optional("input_timeout_s", input_timeout_s);
  r.optional("target_timeout_s", target_timeout_s);
  r.optional("zero_bias_samples", zero_bias_samples);
  r.optional("speech", speech);
  r.optional("phrases", phrases);
  r.optional("phrases_file", phrases_file);
}

config::Issues SupervisorParams::validate() const {
  config::Issues is;
  config::requireThat(is, rate_hz > 0 && rate_hz <= 1000, "rate_hz", "expected a value in (0, 1000], got " + config::formatNumber(rate_hz));
  config::requireThat(is, ves_timeout_s > 0 && ves_timeout_s <= 5, "ves_timeout_s",
                      "expected a value in (0, 5], got " + config::formatNumber(ves_timeout_s));
  config::requireThat(is, input_timeout_s > 0 && input_timeout_s <= 5, "input_timeout_s",
                      "expected a value in (0, 5], got " + config::formatNumber(input_timeout_s));
  config::requireThat(is, zero_bias_samples >= 1 && zero_bias_samples <= 10000, "zero_bias_samples",
                      "expected a value in [1, 10000], got " + std::to_string(zero_bias_samples));
  config::requireThat(is, target_timeout_s > 0 && target_timeout_s <= 2, "target_timeout_s",
                      "expected a value in (0, 2], got " + config::formatNumber(target_timeout_s));
  return is;
}

template <class A>
void SpeechProcessParams::fields(A& r) {
  r.optional("voice", voice);
  r.optional("rate_wpm", rate_wpm);
  r.optional("output", output);
  r.optional("wav_dir", wav_dir);
  r.optional("max_queue", max_queue);
}

config::Issues SpeechProcessParams::validate() const {
  config::Issues is;
  config::requireThat(is, rate_wpm >= 80 && rate_wpm <= 450, "rate_wpm", "expected 80..450, got " + std::to_string(rate_wpm));
  config::requireThat(is, !voice.empty(), "voice", "expected a voice name, e.g. en");
  config::requireThat(is, max_queue >= 1 && max_queue <= 256, "max_queue", "expected 1..256, got " + std::to_string(max_queue));
  return is;
}

PHRI_CONFIG_FIELDS(SupervisorParams)
PHRI_CONFIG_FIELDS(SpeechProcessParams)

}  // namespace phri::supervisor
