#include "phri/supervisor/speech_rules.hpp"

#include <cmath>

namespace phri::supervisor {

SpeechRules::SpeechRules(const SpeechRuleParams& p) : p_(p) { last_said_.fill(-1e9); }

void SpeechRules::set(Latch& l, bool enter, bool stay, double t) {
  if (!l.on && enter) l.on = true, l.since = t;
  else if (l.on && !stay) l.on = false;
}

bool SpeechRules::maySay(Phrase ph, double t) const {
  const double interval = ph == Phrase::MoveRight || ph == Phrase::MoveLeft ? p_.repeat_s : p_.min_interval_s;
  return t - last_said_[static_cast<std::size_t>(ph)] >= interval - 1e-9 && t - last_any_ >= p_.min_gap_s - 1e-9;
}

std::optional<Utterance> SpeechRules::say(Phrase ph, const VesReading& v, double since) {
  last_said_[static_cast<std::size_t>(ph)] = v.t_s;
  last_any_ = v.t_s;
  return Utterance{ph, priorityOf(ph), v.t_s, v, since};
}

std::optional<Utterance> SpeechRules::step(const VesReading& v) {
  const double t = v.t_s;
  if (!v.valid || !std::isfinite(v.phi1_rad) || !std::isfinite(v.l2_mm) || !std::isfinite(v.f2) || !std::isfinite(v.f_way)) {
    // No arm state: nothing is known, nothing is said, every condition starts again.
    phi1_low_ = phi1_high_ = l2_low_ = l2_high_ = f2_strong_ = f2_quiet_ = way_strong_ = {};
    right_ = left_ = pull_ = push_ = fast_ = clear_ = blocked_ = blocked_ahead_ = {};
    last_direction_.reset();
    beside_advice_ = false;
    return std::nullopt;
  }
  const double phi1 = v.phi1_rad * 180 / M_PI;
  set(phi1_low_, phi1 < p_.phi1_low_deg, phi1 < p_.phi1_low_deg + p_.phi1_hysteresis_deg, t);
  set(phi1_high_, phi1 > p_.phi1_high_deg, phi1 > p_.phi1_high_deg - p_.phi1_hysteresis_deg, t);
  set(l2_low_, v.l2_mm < p_.l2_low_mm, v.l2_mm < p_.l2_low_mm + p_.l2_hysteresis_mm, t);
  set(l2_high_, v.l2_mm > p_.l2_high_mm, v.l2_mm > p_.l2_high_mm - p_.l2_hysteresis_mm, t);
  set(f2_strong_, v.f2 > p_.f2_high, v.f2 > p_.f2_low, t);
  set(f2_quiet_, v.f2 < p_.f2_low, v.f2 < p_.f2_low, t);
  // The same thresholds against the way to the hand: a platform that faces away from what blocks it
  // (F2 along its heading is then weak or negative) is still blocked.
  set(way_strong_, v.f_way > p_.f2_high, v.f_way > p_.f2_low, t);
  const bool r = phi1_low_.on && l2_high_.on && f2_strong_.on, l = phi1_high_.on && l2_high_.on && f2_strong_.on;
  set(right_, r, r, t);
  set(left_, l, l, t);
  // Pulling hard: the spring stretched with nothing against the way to the hand (a blocked platform
  // is no pull).
  const bool pull = l2_high_.on && f2_quiet_.on && !way_strong_.on, push = l2_low_.on && f2_quiet_.on;
  const bool fast = (phi1_low_.on || phi1_high_.on) && f2_quiet_.on;
  set(pull_, pull, pull, t);
  set(push_, push, push, t);
  set(fast_, fast, fast, t);
  const bool ahead = l2_high_.on && f2_strong_.on, blocked = l2_high_.on && (f2_strong_.on || way_strong_.on);
  set(blocked_ahead_, ahead, ahead, t);
  set(blocked_, blocked, blocked, t);
  // Clear: F2 weak (the thesis's "proceed"); after an advice repeated because the platform stood
  // blocked beside or behind, also no longer so (F2 is weak there all along). Not after the others:
  // a person who steps on until an obstacle beside a platform that follows is gone steps too far
  // (offline, a 600 mm side step then ends with the handle out of reach).
  const bool clear = f2_quiet_.on && !(beside_advice_ && blocked);
  set(clear_, clear, clear, t);

  // Eq 6.27 / 6.28: the robot cannot avoid the obstacles by itself; the person is told where to go.
  for (const auto& [latch, ph] : {std::pair{&right_, Phrase::MoveRight}, std::pair{&left_, Phrase::MoveLeft}}) {
    if (!confirmed(*latch, t)) continue;
    if (advised_ == ph && !maySay(ph, t)) return std::nullopt;
    if (advised_ != ph && t - last_any_ < p_.min_gap_s - 1e-9) return std::nullopt;
    advised_ = last_direction_ = ph;
    beside_advice_ = false;
    comfort_.reset();
    return say(ph, v, latch->since);
  }
  // The way still blocked after the person was told a direction, or again after "proceed": L2 high
  // and F2 strong for blocked_again_s (offline, a person who stepped 600-750 mm aside left the
  // platform before the boxes to the end with no phrase fitting), or L2 high and the force against
  // the way to the hand strong for blocked_beside_s (live, one who stopped 830 mm aside left it
  // beside the boxes' end facing away, F2 negative): the same advice again, at most every repeat_s.
  const bool ahead_for_long = blocked_ahead_.on && t - blocked_ahead_.since >= p_.blocked_again_s - 1e-9;
  const bool beside_for_long = blocked_.on && t - blocked_.since >= p_.blocked_beside_s - 1e-9;
  if (last_direction_ && (ahead_for_long || beside_for_long) && maySay(*last_direction_, t)) {
    advised_ = last_direction_;
    beside_advice_ = !ahead_for_long;
    comfort_.reset();
    return say(*last_direction_, v, ahead_for_long ? blocked_ahead_.since : blocked_.since);
  }
  // "When the repulsive force becomes weak enough, the robot tells the human to proceed as he wishes":
  // F2 weak (clear_ above).
  if (advised_) {
    if (!confirmed(clear_, t) || t - last_any_ < p_.min_gap_s - 1e-9) return std::nullopt;
    advised_.reset();
    beside_advice_ = false;
    return say(Phrase::Proceed, v, clear_.since);
  }
  // Fig 6.15: the person asks too much of the arm while nothing repels the platform. One such
  // phrase at a time: the others wait until its condition has ended.
  const std::array<std::pair<Latch*, Phrase>, 3> comfort{
      {{&fast_, Phrase::TooFast}, {&pull_, Phrase::PullHard}, {&push_, Phrase::PushHard}}};
  if (comfort_) {
    for (const auto& [latch, ph] : comfort)
      if (ph == *comfort_ && !latch->on) comfort_.reset();
  }
  for (const auto& [latch, ph] : comfort) {
    if (comfort_ && ph != *comfort_) continue;
    if (!confirmed(*latch, t) || !maySay(ph, t)) continue;
    comfort_ = ph;
    return say(ph, v, latch->since);
  }
  return std::nullopt;
}

}  // namespace phri::supervisor
