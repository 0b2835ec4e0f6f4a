#include "phri/supervisor/speech_rules.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace phri::supervisor;
namespace config = phri::config;

namespace {
constexpr double kDeg = M_PI / 180;
constexpr double kDt = 0.02;  // phri/base/ves_state at 50 Hz

struct Said {
  Phrase phrase;
  double t;
  double since;
};

// Feeds `rules` a constant reading from t0 for `seconds`; returns what it said.
// f_way: the repulsion against the way to the hand (0 unless a test sets it).
std::vector<Said> hold(SpeechRules& rules, double& t, double seconds, double phi1_deg, double l2_mm, double f2, double f_way = 0) {
  std::vector<Said> out;
  for (const double end = t + seconds; t < end - 1e-9; t += kDt)
    if (auto u = rules.step({t, phi1_deg * kDeg, l2_mm, f2, true, f_way})) out.push_back({u->phrase, u->t_s, u->condition_s});
  return out;
}
}  // namespace

TEST(SpeechRules, Eq6_27MoveRightAfterConfirmationThenProceedWhenTheRepulsionIsWeak) {
  SpeechRuleParams p;
  SpeechRules r(p);
  double t = 0;
  EXPECT_TRUE(hold(r, t, 2, 130, 630, 0).empty());  // at rest: nothing to say
  // phi1 < 110, L2 > 690, F2 > 150: the robot cannot avoid the obstacles by itself.
  const double began = t;
  auto s = hold(r, t, 1, 105, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveRight);
  EXPECT_NEAR(s[0].t - began, p.confirm_s, kDt + 1e-9);
  EXPECT_NEAR(s[0].since, began, 1e-9);
  EXPECT_EQ(r.advised(), Phrase::MoveRight);
  // F2 between f2_low and f2_high: still strong (hysteresis), no "proceed".
  EXPECT_TRUE(hold(r, t, 1, 125, 650, 80).empty());
  // Weak enough: proceed, once.
  s = hold(r, t, 3, 125, 650, 10);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::Proceed);
  EXPECT_FALSE(r.advised());
}

TEST(SpeechRules, Eq6_28MoveLeftAndItsRepeatWhileItHolds) {
  SpeechRuleParams p;
  SpeechRules r(p);
  double t = 0;
  const auto s = hold(r, t, 20, 205, 695, 300);
  ASSERT_EQ(s.size(), 3u);  // at 0.3 s, then every repeat_s (8 s)
  for (const auto& x : s) EXPECT_EQ(x.phrase, Phrase::MoveLeft);
  EXPECT_NEAR(s[1].t - s[0].t, p.repeat_s, kDt + 1e-9);
}

// After "proceed" the way blocked again (L2 high, F2 strong, phi1 anywhere) for blocked_again_s:
// the last direction advice again; never without one before on this walk.
TEST(SpeechRules, BlockedAgainAfterProceedRepeatsTheLastDirection) {
  SpeechRuleParams p;
  SpeechRules r(p);
  double t = 0;
  auto s = hold(r, t, 1, 205, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveLeft);
  s = hold(r, t, 3, 150, 650, 10);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::Proceed);
  // Blocked straight ahead (phi1 150: neither Eq 6.27 nor 6.28) but for less than blocked_again_s: nothing.
  EXPECT_TRUE(hold(r, t, p.blocked_again_s - 0.1, 150, 695, 300).empty());
  EXPECT_TRUE(hold(r, t, 1, 150, 650, 10).empty());
  t += 10;  // past repeat_s since "Move to my left"
  const double began = t;
  s = hold(r, t, p.blocked_again_s + 0.5, 150, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveLeft);
  EXPECT_NEAR(s[0].t - began, p.blocked_again_s, kDt + 1e-9);
  EXPECT_EQ(r.advised(), Phrase::MoveLeft);
  // A fresh walk (no reading in between: every condition starts again) has no last direction.
  EXPECT_TRUE(r.step({t, NAN, NAN, NAN, false}) == std::nullopt);
  EXPECT_TRUE(hold(r, t, 5, 150, 695, 300).empty());
}

// Told a direction, the person stepped and the way is still blocked with phi1 mid-range (Eq 6.28
// no longer holds, no "proceed": F2 strong): the advice again once repeat_s has passed.
TEST(SpeechRules, StillBlockedAfterTheAdviceRepeatsIt) {
  SpeechRuleParams p;
  SpeechRules r(p);
  double t = 0;
  auto s = hold(r, t, 1, 205, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  const double said = s[0].t;
  s = hold(r, t, 12, 150, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveLeft);
  EXPECT_NEAR(s[0].t - said, p.repeat_s, kDt + 1e-9);
}

// The live transport's standstill: told "Move to my left", the person stepped 830 mm aside and was
// told "proceed" (F2 weak); the platform stood beside the boxes' end facing away from them, L2 at
// its stretch, F2 along its heading negative (the boxes behind its side) and the force against the
// way to the hand strong, for 48 s to the end of the run, saying "You pull my hand so hard" every
// 6 s. Now no pull (the person pulls nothing: the way is blocked), the advice again once that has
// held blocked_beside_s, and after that repeat "proceed" only once the way is no longer blocked.
TEST(SpeechRules, BlockedBesideTheWayToTheHandIsNoPullButTheAdviceAgain) {
  SpeechRuleParams p;
  SpeechRules r(p);
  double t = 0;
  auto s = hold(r, t, 1, 205, 695, 300, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveLeft);
  // The person steps, the platform follows (L2 back inside), the boxes still ahead: nothing.
  EXPECT_TRUE(hold(r, t, 1, 172, 650, 300, 300).empty());
  // F2 weak: "proceed", as the thesis says, though the way to the hand is blocked.
  s = hold(r, t, 1, 172, 696, -200, 400);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::Proceed);
  const double blocked = s[0].since;
  // Blocked beside: no pull, no advice before blocked_beside_s (longer than repeat_s), then the
  // last direction again.
  ASSERT_GT(p.blocked_beside_s, p.repeat_s);
  s = hold(r, t, p.blocked_beside_s - (t - blocked) - 0.1, 172, 696, -200, 400);
  EXPECT_TRUE(s.empty()) << s.size();
  s = hold(r, t, 0.2, 172, 696, -200, 400);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::MoveLeft);
  EXPECT_NEAR(s[0].t - blocked, p.blocked_beside_s, kDt + 1e-9);
  EXPECT_NEAR(s[0].since, blocked, 1e-9);
  // F2 weak all along, the way still blocked (between f2_low and f2_high: hysteresis): no proceed.
  EXPECT_TRUE(hold(r, t, 3, 172, 696, -200, 400).empty());
  EXPECT_TRUE(hold(r, t, 2, 172, 696, -50, 80).empty());
  // L2 no longer stretched (the platform follows; the boxes still beside it): proceed, after the
  // confirmation time.
  const double clear = t;
  s = hold(r, t, 2, 172, 650, 10, 400);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::Proceed);
  EXPECT_NEAR(s[0].since, clear, 1e-9);
  // Stretched with the way blocked beside it and no direction on this walk: nothing; with the way
  // clear, that is a pull.
  SpeechRules fresh(p);
  double u = 0;
  EXPECT_TRUE(hold(fresh, u, 5, 172, 696, -200, 400).empty());
  s = hold(fresh, u, 5, 172, 696, -200, 10);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::PullHard);
}

TEST(SpeechRules, AOneScanConditionSaysNothing) {
  SpeechRules r({});
  double t = 0;
  for (int k = 0; k < 100; ++k) {  // 0.1 s on, 0.3 s off: never confirmed
    EXPECT_TRUE(hold(r, t, 0.1, 105, 695, 300).empty());
    EXPECT_TRUE(hold(r, t, 0.3, 130, 630, 300).empty());
  }
}

// Fig 6.15: each situation raises its own phrase, once per min_interval_s while it lasts.
TEST(SpeechRules, Fig6_15EachSituationItsOwnPhrase) {
  struct Case {
    double phi1, l2;
    Phrase phrase;
  };
  for (const Case c : {Case{130, 696, Phrase::PullHard}, Case{130, 585, Phrase::PushHard}, Case{106, 640, Phrase::TooFast},
                       Case{204, 640, Phrase::TooFast}}) {
    SpeechRuleParams p;
    SpeechRules r(p);
    double t = 0;
    const auto s = hold(r, t, 10, c.phi1, c.l2, 5);
    ASSERT_EQ(s.size(), 2u) << config::enumName(c.phrase);
    EXPECT_EQ(s[0].phrase, c.phrase);
    EXPECT_EQ(s[1].phrase, c.phrase);
    EXPECT_NEAR(s[1].t - s[0].t, p.min_interval_s, kDt + 1e-9);
    // With a significant repulsion the same arm state is no comfort matter (and no Eq 6.27 either).
    SpeechRules r2(p);
    t = 0;
    EXPECT_TRUE(hold(r2, t, 10, c.phi1, c.l2, 100).empty()) << config::enumName(c.phrase);
  }
}

TEST(SpeechRules, OneComfortPhraseAtATime) {
  SpeechRules r({});
  double t = 0;
  // phi1 low and L2 high with no repulsion: "too fast" (the more specific), never also "pull".
  auto s = hold(r, t, 5, 106, 696, 0);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::TooFast);
  // phi1 back inside (past its hysteresis), L2 still high: now "pull" may be said.
  s = hold(r, t, 3, 130, 696, 0);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].phrase, Phrase::PullHard);
}

TEST(SpeechRules, NoArmStateSaysNothingAndForgets) {
  SpeechRules r({});
  double t = 0;
  hold(r, t, 0.2, 105, 695, 300);
  for (int k = 0; k < 5; ++k, t += kDt) EXPECT_FALSE(r.step({t, 0, 0, 0, false}));
  EXPECT_FALSE(r.step({t, NAN, 695, 300, true}));
  t += kDt;
  EXPECT_FALSE(r.step({t, 105 * kDeg, 695, 300, true, NAN}));  // nor without the force against the way
  t += kDt;
  // The condition starts again: confirmation counts from here.
  const double began = t;
  const auto s = hold(r, t, 1, 105, 695, 300);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_GE(s[0].t - began, SpeechRuleParams{}.confirm_s - 1e-9);
}

// Property over seeded random VES walks: no phrase sooner than min_gap_s after another, none again
// sooner than its interval, "proceed" only after a direction advice, every direction advice
// confirmed (its condition held confirm_s), and a sustained Eq 6.27 condition always advised.
TEST(SpeechRules, PropertyRandomWalks) {
  SpeechRuleParams p;
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1, 1);
  int advised = 0;
  for (int walk = 0; walk < 200; ++walk) {
    SpeechRules r(p);
    double phi1 = 130, l2 = 640, f2 = 0, t = 0;
    std::vector<Said> said;
    bool direction_given = false;
    double right_since = -1;
    for (int k = 0; k < 3000; ++k, t += kDt) {
      phi1 = std::clamp(phi1 + 3 * u(rng), 95.0, 215.0);
      l2 = std::clamp(l2 + 2 * u(rng), 575.0, 705.0);
      f2 = std::clamp(f2 + 15 * u(rng), 0.0, 400.0);
      const bool right = phi1 < p.phi1_low_deg && l2 > p.l2_high_mm && f2 > p.f2_high;
      right_since = right ? (right_since < 0 ? t : right_since) : -1;
      const auto out = r.step({t, phi1 * kDeg, l2, f2, true});
      if (!out) {
        // Eq 6.27 held strictly (no hysteresis needed) for 2 s: it must have been said by now.
        ASSERT_FALSE(right_since >= 0 && t - right_since > 2 && r.advised() != Phrase::MoveRight) << "walk " << walk;
        continue;
      }
      for (const auto& s : said) {
        ASSERT_GE(out->t_s - s.t, p.min_gap_s - 1e-9) << "walk " << walk;
        const bool direction = s.phrase == Phrase::MoveRight || s.phrase == Phrase::MoveLeft;
        // A direction advice may come again after "proceed" (a new blocking), else after repeat_s.
        if (s.phrase == out->phrase && !direction) {
          ASSERT_GE(out->t_s - s.t, p.min_interval_s - 1e-9) << "walk " << walk;
        }
      }
      if (out->phrase == Phrase::Proceed) {
        ASSERT_TRUE(direction_given) << "walk " << walk;
      }
      if (out->phrase == Phrase::MoveRight || out->phrase == Phrase::MoveLeft) {
        direction_given = true, ++advised;
        ASSERT_GE(out->t_s - out->condition_s, p.confirm_s - 1e-9);
      }
      said.push_back({out->phrase, out->t_s, out->condition_s});
    }
  }
  EXPECT_GT(advised, 20);  // the walks do reach the blocking conditions
}

TEST(PhraseBook, StrictFileAndTheThesisWording) {
  const PhraseBook b;
  EXPECT_EQ(b.text(Phrase::MoveRight), "Move to my right");
  EXPECT_EQ(b.text(Phrase::MoveLeft), "Move to my left");
  EXPECT_EQ(b.text(Phrase::Proceed), "You can proceed as you wish");
  EXPECT_EQ(b.text(Phrase::PullHard), "You pull my hand so hard");
  EXPECT_EQ(b.text(Phrase::PushHard), "You push so hard");
  EXPECT_EQ(b.text(Phrase::TooFast), "You move too fast");
  const auto custom = config::loadString<PhraseBook>("move_right: Bitte nach rechts\n", "phrases.yaml");
  EXPECT_EQ(custom.text(Phrase::MoveRight), "Bitte nach rechts");
  EXPECT_EQ(custom.text(Phrase::MoveLeft), "Move to my left");
  try {
    config::loadString<PhraseBook>("move_right: a\nmove_upward: b\n", "phrases.yaml");
    FAIL() << "an unknown key must be an error";
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(),
                 "phrases.yaml:2: move_upward: unknown key (expected one of: emergency_stop, estop_reset, move_left, "
                 "move_right, proceed, pull_hard, push_hard, too_fast)");
  }
  PhraseBook empty;
  empty.proceed.clear();
  ASSERT_EQ(empty.validate().size(), 1u);
  EXPECT_EQ(empty.validate()[0].key, "proceed");
}

TEST(SpeechRuleParams, Validate) {
  EXPECT_TRUE(SpeechRuleParams{}.validate().empty());
  SpeechRuleParams p;
  p.f2_low = 200;  // above f2_high
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].message, "expected 0 < f2_low < f2_high, got 200 and 150");
  p = {};
  p.l2_high_mm = 500;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].key, "l2_low_mm");
  p = {};
  p.blocked_again_s = 0.1;  // under confirm_s
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].key, "blocked_again_s");
  EXPECT_EQ(p.validate()[0].message, "expected in [confirm_s, 60], got 0.1");
  p = {};
  p.blocked_beside_s = 121;
  ASSERT_EQ(p.validate().size(), 1u);
  EXPECT_EQ(p.validate()[0].key, "blocked_beside_s");
  EXPECT_EQ(p.validate()[0].message, "expected in [confirm_s, 120], got 121");
}

TEST(SpeechRules, RuleNamesRoundTrip) {
  EXPECT_EQ(ruleName(Phrase::MoveRight), "ves.move_right");
  EXPECT_EQ(ruleName(Phrase::EmergencyStop), "safety.emergency_stop");
  for (const auto& n : enumNames(Phrase{})) EXPECT_EQ(phraseOfRule(ruleName(n.value)), n.value);
  EXPECT_FALSE(phraseOfRule("ves.dance"));
  EXPECT_EQ(priorityOf(Phrase::EmergencyStop), Priority::Urgent);
}
