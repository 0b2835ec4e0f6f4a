// A bad scenario file is refused with file, line and key.
#include "phri/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace {
std::string errorOfFile(const std::string& text) {
  // One file per test: ctest runs the cases of this binary in parallel processes.
  const std::string file =
      testing::TempDir() + "phri_bad_scenario_" + testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
  std::ofstream(file) << text;
  try {
    phri::scenario::loadScenario(file);
  } catch (const phri::config::Error& e) {
    const std::string what = e.what();
    return what.substr(what.find(".yaml:") + 6);  // from the line number on
  }
  return "no error";
}
const char* kHead = "name: bad\nrobot: robots/aros.yaml\nduration_s: 5\ninitial: {q_deg: [0, 0, 0, -60, 0, 0, 0]}\n";
std::string errorOf(const std::string& body) {
  return errorOfFile(std::string(kHead) + "task: {mode: hand_velocity, axes: [vx]}\n" + body);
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

TEST(ScenarioFile, BadRate) {
  EXPECT_EQ(errorOf("sim: {rate_hz: 0}\n"), "6: sim.rate_hz: expected a value in (0, 5000], got 0");
}

TEST(ScenarioFile, BadAxis) {
  EXPECT_EQ(errorOfFile(std::string(kHead) + "task: {mode: hand_velocity, axes: [vx, vq]}\n"),
            "5: task.axes[1]: expected vx, vy, vz, wx, wy or wz, got 'vq'");
}

// One schema: a platform section makes it a mobile scenario, whose arm takes no task of its own,
// and an arm scenario has no world-frame arm obstacles.
TEST(ScenarioFile, MobileScenarioRefusesATask) {
  const std::string e = errorOfFile(std::string(kHead) + "platform: {}\ntask: {mode: hold}\n");
  EXPECT_EQ(e.substr(0, e.find(" (")), "6: task: unknown key");
}

TEST(ScenarioFile, ArmScenarioRefusesWorldObstacles) {
  const std::string e = errorOf("arm_obstacles: []\n");
  EXPECT_EQ(e.substr(0, e.find(" (")), "6: arm_obstacles: unknown key");
}

TEST(ScenarioFile, BothKindsTakeTheLiveRates) {
  EXPECT_EQ(errorOfFile(std::string(kHead) + "platform: {}\nsim: {task_rate_hz: 0}\n"),
            "6: sim.task_rate_hz: expected a value in (0, 5000], got 0");
  EXPECT_EQ(errorOf("sim: {odom_rate_hz: 6000}\n"), "6: sim.odom_rate_hz: expected a value in (0, 5000], got 6000");
}

TEST(ScenarioFile, MobileDtRange) {
  EXPECT_EQ(errorOfFile(std::string(kHead) + "dt_s: 0.08\nplatform: {}\n"), "5: dt_s: expected a value in (0, 0.05], got 0.08");
}
}  // namespace

// Issue 14's config cases, each with its exact message.
namespace {
TEST(ScenarioFile, DurationBounded) {
  EXPECT_EQ(errorOfFile("name: bad\nrobot: robots/aros.yaml\nduration_s: 1e9\ninitial: {q_deg: [0, 0, 0, -60, 0, 0, 0]}\n"
                        "task: {mode: hand_velocity, axes: [vx]}\n"),
            "3: duration_s: expected a value in (0, 3600], got 1e+09");
}

TEST(ScenarioFile, NegativeJointLimitGainRefused) {
  EXPECT_EQ(errorOf("controller: {joint_limits: {k_j1: -0.4}}\n"),
            "6: controller.joint_limits.k_j1: expected >= 0, got -0.4");
}

TEST(ScenarioFile, PositionMarginOutOfRangeRefused) {
  EXPECT_EQ(errorOf("controller: {hard_limits: {position_margin_rad: -0.01}}\n"),
            "6: controller.hard_limits.position_margin_rad: expected 0 to 0.1, got -0.01");
  EXPECT_EQ(errorOf("controller: {hard_limits: {position_margin_rad: 0.5}}\n"),
            "6: controller.hard_limits.position_margin_rad: expected 0 to 0.1, got 0.5");
}

TEST(ScenarioFile, DuplicateKeyRefused) {
  EXPECT_EQ(errorOf("noise: {amplitude_mm: 1, seed: 3, seed: 4}\n"), "6: noise.seed: duplicate key (first at line 6)");
}

TEST(ScenarioFile, HexadecimalNumberRefused) {
  EXPECT_EQ(errorOf("link_radius_mm: 0x1F\n"), "6: link_radius_mm: expected a decimal number, got '0x1F'");
}
// Found by the config fuzzer: a robot path that names no file was reported as that path alone
// ("…/aros.yeml: cannot open file"), without the scenario's file, line or key.
TEST(ScenarioFile, AMissingRobotIsTheRobotKeysError) {
  const std::string e = errorOfFile("name: bad\nrobot: robots/aros.yeml\nduration_s: 5\ninitial: {q_deg: [0, 0, 0, -60, 0, 0, 0]}\ntask: {mode: hold}\n");
  EXPECT_EQ(e.substr(0, 17), "2: robot: cannot ") << e;
  EXPECT_NE(e.find("robots/aros.yeml' (relative to the scenario file)"), std::string::npos) << e;
}

// A ground obstacle beyond the world a scenario can describe (a wall at 1e12 mm hung the plots).
TEST(ScenarioFile, GroundObstaclesStayWithinTheWorld) {
  EXPECT_EQ(errorOfFile(std::string(kHead) + "platform:\n  ground_obstacles:\n    - {shape: wall, from_mm: [0, 0], to_mm: [1e12, 0]}\n"),
            "7: platform.ground_obstacles[0].to_mm: expected values in [-1e+06, 1e+06], got [1e+12, 0]");
  EXPECT_EQ(errorOfFile(std::string(kHead) +
                        "platform:\n  ground_obstacles:\n    - {shape: wall, from_mm: [0, 0], to_mm: [1, 0], thickness_mm: 1e6}\n"),
            "7: platform.ground_obstacles[0].thickness_mm: expected <= 100000, got 1e+06");
}
}  // namespace

// An object to grasp needs the task that grasps it, with the goal the run judges it by.
TEST(ScenarioFile, AGraspNeedsTrackGraspDropWithItsGoal) {
  EXPECT_EQ(errorOf("grasp: {}\n"), "6: grasp: expected task.mode target_tracking (the object moves on task.target), got hand_velocity");
  EXPECT_EQ(errorOfFile(std::string(kHead) + "task: {mode: target_tracking, target: {start_mm: [500, -400, -400]}}\ngrasp: {}\n"),
            "6: grasp: expected task.supervisor.task track_grasp_drop (what to do with the object)");
  const std::string tracking = "task: {mode: target_tracking, target: {start_mm: [500, -400, -400]}, supervisor: "
                               "{task: track_grasp_drop, parameters: {goal_x_mm: 450, goal_y_mm: -250}}}\n";
  EXPECT_EQ(errorOfFile(std::string(kHead) + tracking + "grasp: {object_diameter_mm: 200}\n"),
            "6: grasp.object_diameter_mm: expected in (0, gripper.open_diameter_mm = 180), got 200");
  EXPECT_EQ(errorOfFile(std::string(kHead) + tracking + "grasp: {}\n"),
            "5: task.supervisor.parameters: expected goal_z_mm (where the object goes: the run judges it)");
}

// The object seen by phri-perception: only with an object, and with the arm's obstacles from the
// same images (one source for what the cameras see).
TEST(ScenarioFile, ATaskObjectFromImagesNeedsAnObjectAndObstaclesFromImages) {
  EXPECT_EQ(errorOf("sim: {task_object_from: images, arm_obstacles_from: images}\n"),
            "6: sim.task_object_from: expected truth without grasp: (no object to see)");
  const std::string tracking = "task: {mode: target_tracking, target: {start_mm: [500, -400, -400]}, supervisor: "
                               "{task: track_grasp_drop, parameters: {goal_x_mm: 450, goal_y_mm: -250, goal_z_mm: -400}}}\n";
  EXPECT_EQ(errorOfFile(std::string(kHead) + tracking + "grasp: {}\nsim: {task_object_from: images}\n"),
            "7: sim.arm_obstacles_from: expected images with task_object_from: images (phri-perception sees both)");
  // Valid as far as these keys go (the helper's file then fails on its robot path, later).
  const std::string both = errorOfFile(std::string(kHead) + tracking + "grasp: {}\nsim: {task_object_from: images, arm_obstacles_from: images}\n");
  EXPECT_EQ(both.find("sim."), std::string::npos) << both;
}

// Fig 5.2's sample angles: both lists or neither, within the angles' ranges.
namespace {
const char* kContact = "contact:\n  admittance: {axes: [vx]}\n";
TEST(ScenarioFile, CalibrationAnglesComeInPairsWithinTheirRanges) {
  EXPECT_EQ(errorOf(std::string(kContact) + "  grid_roll_deg: [-180, 0, 180]\n"),
            "6: contact.grid_pitch_deg: expected both grid_roll_deg and grid_pitch_deg, or neither");
  EXPECT_EQ(errorOf(std::string(kContact) + "  grid_roll_deg: [-180, 0, 190]\n  grid_pitch_deg: [-90, 90]\n"),
            "8: contact.grid_roll_deg: expected angles in [-180, 180], got 190");
  EXPECT_EQ(errorOf(std::string(kContact) + "  grid_roll_deg: [0]\n  grid_pitch_deg: [-90, 90]\n"),
            "8: contact.grid_roll_deg: expected at least 2 roll and 2 pitch angles, got 1 and 2");
}
}  // namespace
