// Bad robot files fail with file, line and key.
#include "phri/core/config.hpp"
#include "phri/kinematics/model.hpp"

#include <gtest/gtest.h>

namespace {
using phri::kin::ChainModel;

const char* kHeader = "name: test\nkey_frames: {shoulder: 1, elbow: 1, wrist: 2, hand: 2}\njoints:\n";

std::string errorOf(const std::string& joints) {
  try {
    ChainModel::fromYamlString(std::string(kHeader) + joints, "robot.yaml");
  } catch (const phri::config::Error& e) {
    return e.what();
  }
  return "no error";
}

const std::string kGood =
    "  - {name: j1, dh: [90, 0, 340, 0], position_deg: [-165, 165], max_velocity_deg_s: 50, max_acceleration_deg_s2: 200}\n";

TEST(RobotYaml, LoadsTheThesisArm) {
  const auto m = ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros.yaml");
  EXPECT_EQ(m.nq(), 7);
  EXPECT_TRUE(m.srs().has_value());
  EXPECT_NEAR(m.limits()[3].min_rad, -115 * M_PI / 180, 1e-15);
  EXPECT_NEAR(m.limits()[6].max_acceleration_rad_s2, 1440 * M_PI / 180, 1e-12);
  const auto m11 = ChainModel::fromYamlFile(std::string(PHRI_SOURCE_DIR) + "/config/robots/aros11.yaml");
  EXPECT_EQ(m11.nq(), 11);
  EXPECT_FALSE(m11.srs().has_value());
}

TEST(RobotYaml, WrongNumberOfDhValues) {
  EXPECT_EQ(errorOf(kGood + "  - {name: j2, dh: [90, 0, 340], position_deg: [-1, 1], max_velocity_deg_s: 5, "
                            "max_acceleration_deg_s2: 9}\n"),
            "robot.yaml:5: joints[1].dh: expected 4 values, got 3");
}

TEST(RobotYaml, LimitMinAboveMax) {
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, 340, 0], position_deg: [10, -10], max_velocity_deg_s: 50, "
                    "max_acceleration_deg_s2: 200}\n  - {name: j2, dh: [0, 0, 0, 0], position_deg: [-1, 1], "
                    "max_velocity_deg_s: 5, max_acceleration_deg_s2: 9}\n"),
            "robot.yaml:4: joints[0].position_deg: expected min < max, got min 10 >= max -10");
}

TEST(RobotYaml, NaNValue) {
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, nan, 0], position_deg: [-1, 1], max_velocity_deg_s: 50, "
                    "max_acceleration_deg_s2: 200}\n"),
            "robot.yaml:4: joints[0].dh[2]: expected a finite number, got nan");
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, .nan, 0], position_deg: [-1, 1], max_velocity_deg_s: 50, "
                    "max_acceleration_deg_s2: 200}\n"),
            "robot.yaml:4: joints[0].dh[2]: expected a number, got '.nan'");
}

TEST(RobotYaml, ZeroJoints) {
  EXPECT_EQ(errorOf("  []\n"), "robot.yaml:3: joints: expected 1 to 12 joints, got 0");
}

TEST(RobotYaml, TooManyJoints) {
  std::string many;
  for (int i = 0; i < 13; ++i) many += kGood;
  EXPECT_EQ(errorOf(many), "robot.yaml:3: joints: expected 1 to 12 joints, got 13");
}

TEST(RobotYaml, NonPositiveVelocityLimit) {
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, 1, 0], position_deg: [-1, 1], max_velocity_deg_s: 0, "
                    "max_acceleration_deg_s2: 200}\n  - {name: j2, dh: [0, 0, 0, 0], position_deg: [-1, 1], "
                    "max_velocity_deg_s: 5, max_acceleration_deg_s2: 9}\n"),
            "robot.yaml:4: joints[0].max_velocity_deg_s: expected a value in (0, 3600], got 0");
}

TEST(RobotYaml, KeyFrameOutOfRange) {
  try {
    ChainModel::fromYamlString("name: t\nkey_frames: {shoulder: 1, elbow: 1, wrist: 1, hand: 9}\njoints:\n" + kGood,
                               "robot.yaml");
    FAIL();
  } catch (const phri::config::Error& e) {
    EXPECT_STREQ(e.what(), "robot.yaml:2: key_frames.hand: expected a frame index in [0, 1], got 9");
  }
}

TEST(RobotYaml, UnknownJointKey) {
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, 1, 0], position_deg: [-1, 1], max_velocity_deg_s: 1, "
                    "max_acceleration_deg_s2: 2, max_jerk: 3}\n"),
            "robot.yaml:4: joints[0].max_jerk: unknown key (expected one of: dh, max_acceleration_deg_s2, "
            "max_velocity_deg_s, name, position_deg)");
}
// A DH length of -1e308 was accepted and hung the run folder's plots.
TEST(RobotYaml, DhValuesWithinWhatAnArmCanBe) {
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, -1e308, 1, 0], position_deg: [-1, 1], max_velocity_deg_s: 1, "
                    "max_acceleration_deg_s2: 2}\n"),
            "robot.yaml:4: joints[0].dh: expected angles in [-360, 360] deg and lengths in [-10000, 10000] mm, got "
            "[90, -1e+308, 1, 0]");
  EXPECT_EQ(errorOf("  - {name: j1, dh: [90, 0, 1, 0], position_deg: [-1e9, 1], max_velocity_deg_s: 1, "
                    "max_acceleration_deg_s2: 2}\n"),
            "robot.yaml:4: joints[0].position_deg: expected values in [-720, 720], got [-1e+09, 1]");
}
}  // namespace
