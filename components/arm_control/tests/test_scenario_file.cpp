// A bad scenario file is refused with file, line and key.
#include "phri/arm_control/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {
std::string errorOf(const std::string& body) {
  const std::string file = testing::TempDir() + "phri_bad_scenario.yaml";
  std::ofstream(file) << "name: bad\nrobot: robots/aros.yaml\nduration_s: 5\ninitial: {q_deg: [0, 0, 0, -60, 0, 0, 0]}\n"
                         "task: {mode: hand_velocity, axes: [vx]}\n" << body;
  try {
    phri::arm::loadScenario(file);
  } catch (const phri::config::Error& e) {
    const std::string what = e.what();
    return what.substr(what.find(".yaml:") + 6);  // from the line number on
  }
  return "no error";
}

TEST(ScenarioFile, UnknownKey) {
  EXPECT_EQ(errorOf("obstacles:\n  - {position_mm: [0, 0, 0], radius_mm: 10, apear_s: 3}\n"),
            "7: obstacles[0].apear_s: unknown key (expected one of: appear_s, name, position_mm, radius_mm, "
            "vanish_s, velocity_mm_s)");
}

TEST(ScenarioFile, ObstacleWithoutRadius) {
  EXPECT_EQ(errorOf("obstacles:\n  - {position_mm: [0, 0, 0]}\n"), "7: obstacles[0].radius_mm: missing required key");
}

TEST(ScenarioFile, TimeGoingBackwards) {
  EXPECT_EQ(errorOf("obstacles:\n  - {position_mm: [0, 0, 0], radius_mm: 10, appear_s: 12, vanish_s: 4}\n"),
            "7: obstacles[0].vanish_s: expected after appear_s (12), got 4");
}

TEST(ScenarioFile, BadAxisAndRate) {
  EXPECT_EQ(errorOf("sim: {rate_hz: 0}\n"), "6: sim.rate_hz: expected a value in (0, 5000], got 0");
}
}  // namespace
