#include "phri/sim/ft_sensor.hpp"

#include <gtest/gtest.h>

namespace {
using namespace phri::sim;
using Eigen::Vector3d;

HumanSpec straightWalk() {
  HumanSpec h;
  h.path_mm = {{0, 0}, {3000, 0}};
  h.speed_mm_s = 150;
  h.start_s = 1;
  return h;
}
}  // namespace

// Without a reaction (or with nothing heard) the person is the pure path of HumanSpec::handFrom.
TEST(Person, WithoutAdviceIsThePath) {
  HumanSpec h = straightWalk();
  const Vector3d grip(700, -200, 750);
  Person p(h, grip);
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * 0.01;
    p.step(t, p.hand());
    Vector3d v;
    const Vector3d want = h.handFrom(grip, t, &v);
    ASSERT_EQ(p.hand(), want) << t;  // exactly: the golden metrics of every shipped scenario hold
    ASSERT_EQ(p.velocity(), v) << t;
  }
  // Advice is ignored by a person without a reaction.
  Person q(h, grip);
  q.hear(Heard::MoveRight, 0);
  q.step(0, grip);
  q.step(5, q.hand());
  EXPECT_EQ(q.hand(), h.handFrom(grip, 5, nullptr));
}

TEST(Person, StepsRightOfTheWayTheyLeadAfterTheReactionUntilProceed) {
  HumanSpec h = straightWalk();
  h.reacts_to_advice = AdviceReaction{};
  h.reacts_to_advice->reaction_s = 1.0;
  h.reacts_to_advice->side_speed_mm_s = 200;
  h.reacts_to_advice->max_side_mm = 1500;
  const Vector3d grip(0, 0, 900);
  Person p(h, grip);
  double t = 0;
  auto run = [&](double until) {
    for (; t < until - 1e-9; t += 0.01) p.step(t, p.hand());  // the robot's hand right with theirs
  };
  run(5);  // walking +x at 150 mm/s since 1 s
  const Vector3d before = p.hand();
  EXPECT_NEAR(before.x(), 150 * (5 - 0.01 - 1), 1e-6);
  p.hear(Heard::MoveRight, t);
  run(6);  // the reaction: still walking
  EXPECT_GT(p.hand().x(), before.x() + 140);
  EXPECT_FALSE(p.steppedAsideAt());
  const double x_at_step = p.hand().x();
  run(8);  // stepping to the right of +x, i.e. -y, at 200 mm/s; not walking on
  ASSERT_TRUE(p.steppedAsideAt());
  EXPECT_NEAR(*p.steppedAsideAt(), 6.0, 0.011);
  EXPECT_NEAR(p.hand().x(), x_at_step, 1.6);
  EXPECT_NEAR(p.hand().y(), -400, 3);
  EXPECT_NEAR(p.velocity().y(), -200, 1e-9);
  p.hear(Heard::MoveRight, t);  // a repeat of the advice they follow changes nothing
  p.hear(Heard::Proceed, t);
  run(9);  // reacting to "proceed": still stepping for 1 s
  EXPECT_NEAR(p.hand().y(), -600, 3);
  const double path_before = p.pathTime();
  run(11);  // walking on, shifted
  EXPECT_NEAR(p.hand().y(), -600, 3);
  EXPECT_NEAR(p.pathTime() - path_before, 2, 0.011);
  EXPECT_NEAR(p.velocity().x(), 150, 1e-9);
  EXPECT_NEAR(p.sideOffsetMm(), 600, 3);
}

TEST(Person, MoveLeftBackwardsAtMostMaxSideAndWaitsForTheRobot) {
  HumanSpec h = straightWalk();
  h.start_s = 0;
  AdviceReaction r;
  r.reaction_s = 0;
  r.side_speed_mm_s = 500;
  r.max_side_mm = 300;
  r.back_deg = 45;  // left and back at 45 deg
  r.wait_lag_mm = 100;
  h.reacts_to_advice = r;
  Person p(h, Vector3d::Zero());
  p.step(0, Vector3d::Zero());
  p.step(1, p.hand());
  p.hear(Heard::MoveLeft, 1);
  double t = 1;
  for (; t < 3; t += 0.01) p.step(t, p.hand());
  EXPECT_NEAR(p.sideOffsetMm(), 300, 1e-9);  // no farther than max_side_mm
  const Vector3d h2 = p.hand();
  EXPECT_NEAR(h2.y(), 300 / std::sqrt(2.0), 1e-6);        // left of +x ...
  EXPECT_NEAR(h2.x(), 150 + 150 * (3 - 0.01 - 1 - 0.6) - 300 / std::sqrt(2.0), 5);  // ... and back
  // A robot hand left 200 mm behind: they wait (no progress on the path, no motion).
  const double path = p.pathTime();
  const Vector3d robot = p.hand() - Vector3d(200, 0, 0);
  for (int k = 0; k < 100; ++k, t += 0.01) p.step(t, robot);
  EXPECT_NEAR(p.pathTime(), path, 0.011);
  EXPECT_EQ(p.velocity(), Vector3d::Zero());
}

// Told again once they have stepped max_side_mm (the robot still blocked, docs/supervisor.md):
// they step again, as far; a repeat while still stepping changes nothing (above).
TEST(Person, ARepeatAfterTheFullSideStepStartsAnother) {
  HumanSpec h = straightWalk();
  h.start_s = 0;
  AdviceReaction r;
  r.reaction_s = 0;
  r.side_speed_mm_s = 500;
  r.max_side_mm = 300;
  h.reacts_to_advice = r;
  Person p(h, Vector3d::Zero());
  double t = 0;
  p.step(0, Vector3d::Zero());
  p.hear(Heard::MoveLeft, 0);
  for (; t < 2; t += 0.01) p.step(t, p.hand());
  EXPECT_NEAR(p.sideOffsetMm(), 300, 1e-9);
  p.hear(Heard::MoveLeft, t);
  for (; t < 4; t += 0.01) p.step(t, p.hand());
  EXPECT_NEAR(p.sideOffsetMm(), 600, 1e-9);
  EXPECT_NEAR(p.hand().y(), 600, 1e-9);
}

TEST(AdviceReaction, Validate) {
  AdviceReaction r;
  EXPECT_TRUE(r.validate().empty());
  r.back_deg = 85;
  ASSERT_EQ(r.validate().size(), 1u);
  EXPECT_EQ(r.validate()[0].message, "expected in [0, 80], got 85");
}
