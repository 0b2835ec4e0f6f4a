// The live scenario clock (phri-sim's scenario_clock.hpp): t = 0 waits for the whole chain.
#include "scenario_clock.hpp"

#include <gtest/gtest.h>

namespace {
using phri::sim_process::ScenarioClock;

TEST(ScenarioClock, StartsOnlyWhenTheControllerCommandsInItsModeWithEveryInputReady) {
  ScenarioClock clock(2, true);
  const auto t0 = ScenarioClock::Clock::now();
  EXPECT_FALSE(clock.tryStart(true, t0));  // nothing reported yet
  clock.onControllerStatus(1, true);       // another mode
  EXPECT_FALSE(clock.tryStart(true, t0));
  clock.onControllerStatus(2, false);      // its mode, holding for an input
  EXPECT_FALSE(clock.tryStart(true, t0));
  EXPECT_TRUE(clock.controllerInMode());
  EXPECT_FALSE(clock.controllerInputsReady());
  clock.onControllerStatus(2, true);
  EXPECT_FALSE(clock.tryStart(false, t0));  // no command pending (or the stage waits)
  EXPECT_FALSE(clock.started());
  EXPECT_TRUE(clock.tryStart(true, t0));
  EXPECT_TRUE(clock.started());
  EXPECT_FALSE(clock.tryStart(true, t0 + std::chrono::seconds(1)));  // once
  EXPECT_NEAR(clock.since(t0 + std::chrono::milliseconds(250)), 0.25, 1e-9);
  clock.onControllerStatus(2, false);  // an input lost later does not stop the clock
  EXPECT_TRUE(clock.started());
}

TEST(ScenarioClock, APartialSystemStartsOnTheModeAlone) {
  ScenarioClock clock(2, false);  // sim.start_waits_for_inputs: false
  const auto t0 = ScenarioClock::Clock::now();
  clock.onControllerStatus(2, false);
  EXPECT_TRUE(clock.controllerInputsReady());
  EXPECT_TRUE(clock.tryStart(true, t0));
}
}  // namespace
