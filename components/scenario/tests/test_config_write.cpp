// Drake's manner: one field list per struct reads and writes. What is written reads back to the
// same values (written again, the same text), for the defaults and for every scenario's sections;
// and `phri run`'s component configs come out of these structs.
#include "phri/arm_control/process_params.hpp"
#include "phri/base_control/process_params.hpp"
#include "phri/force_sensing/process_params.hpp"
#include "phri/scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace {
using namespace phri;

template <class T>
T roundTrip(const T& value, std::string* text = nullptr) {
  const std::string yaml = config::toYaml(value);
  if (text) *text = yaml;
  return config::loadNode<T>(config::parseString(yaml, "written.yaml"), "written.yaml");
}

template <class T>
void expectStable(const T& value, const std::string& what) {
  std::string first;
  const T back = roundTrip(value, &first);
  EXPECT_EQ(config::toYaml(back), first) << what;
}

TEST(ConfigWrite, DefaultsReadBackUnchanged) {
  arm::ArmProcessParams a;
  a.robot = "robot.yaml";
  expectStable(a, "arm process");
  base::BaseProcessParams b;
  b.robot = "robot.yaml";
  expectStable(b, "base process");
  force::ForceProcessParams f;
  f.robot = "robot.yaml", f.end_effector = "hand";
  expectStable(f, "force process");
}

TEST(ConfigWrite, EveryShippedScenariosSectionsReadBackUnchanged) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PHRI_SOURCE_DIR) + "/config/scenarios")) {
    const scenario::Scenario sc = scenario::loadScenario(e.path().string());
    expectStable(sc.controller, e.path().filename().string() + ": controller");
    if (sc.platform) {
      expectStable(sc.platform->ves, e.path().filename().string() + ": platform.ves");
      expectStable(sc.platform->admittance, e.path().filename().string() + ": platform.admittance");
    }
    ++n;
  }
  EXPECT_GE(n, 20);
}

// The whole scenario, arm and mobile, through its field lists: enums by name, optional sections only
// when present.
TEST(ConfigWrite, EveryShippedScenarioReadsBackUnchanged) {
  int n = 0, mobile = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PHRI_SOURCE_DIR) + "/config/scenarios")) {
    const scenario::Scenario sc = scenario::loadScenario(e.path().string());
    std::string text;
    const scenario::Scenario back = roundTrip(sc, &text);
    EXPECT_EQ(config::toYaml(back), text) << e.path().filename();
    EXPECT_EQ(back.mobile(), sc.mobile()) << e.path().filename();
    EXPECT_EQ(back.task.mode, sc.task.mode) << e.path().filename();
    EXPECT_EQ(text.find("platform:") != std::string::npos, sc.mobile()) << e.path().filename();
    mobile += sc.mobile() ? 1 : 0;
    ++n;
  }
  EXPECT_GE(n, 20);
  EXPECT_GE(mobile, 3);
}

TEST(ConfigWrite, EnumsAreWrittenAndReadByName) {
  scenario::TwistProfile t;
  t.kind = scenario::TwistKind::Ellipse;
  std::string text;
  EXPECT_EQ(roundTrip(t, &text).kind, scenario::TwistKind::Ellipse);
  EXPECT_NE(text.find("kind: ellipse"), std::string::npos) << text;
  try {
    config::loadString<scenario::TwistProfile>("kind: spiral\n", "t.yaml");
    FAIL() << "accepted kind: spiral";
  } catch (const config::Error& e) {
    EXPECT_STREQ(e.what(), "t.yaml:1: kind: expected constant or ellipse, got 'spiral'");
  }
}

TEST(ConfigWrite, NumbersReadBackBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(1e-6, 10.0);
  for (int k = 0; k < 200; ++k) {
    arm::ControllerParams p;
    p.joint_limits.k_j1 = u(rng), p.joint_limits.k_j2 = u(rng), p.joint_limits.k_j3_rad_s = u(rng);
    p.obstacles.k_off_mm = 100 * u(rng), p.obstacles.k_o4 = u(rng) * 1e-4, p.epsilon = u(rng) * 1e-3;
    p.task.tracking_gain_1_s = u(rng);
    const arm::ControllerParams back = roundTrip(p);
    EXPECT_EQ(back.joint_limits.k_j1, p.joint_limits.k_j1);
    EXPECT_EQ(back.joint_limits.k_j2, p.joint_limits.k_j2);
    EXPECT_EQ(back.joint_limits.k_j3_rad_s, p.joint_limits.k_j3_rad_s);
    EXPECT_EQ(back.obstacles.k_off_mm, p.obstacles.k_off_mm);
    EXPECT_EQ(back.obstacles.k_o4, p.obstacles.k_o4);
    EXPECT_EQ(back.epsilon, p.epsilon);
    EXPECT_EQ(back.task.tracking_gain_1_s, p.task.tracking_gain_1_s);
  }
}

TEST(ConfigWrite, WritesEveryKeyOfTheFieldList) {
  arm::ArmProcessParams a;
  a.robot = "r.yaml";
  const std::string y = config::toYaml(a);
  for (const char* key : {"robot:", "rate_hz:", "default_task_timeout_s:", "max_obstacles:", "controller:", "joint_limits:",
                          "k_j1:", "singularity:", "obstacles:", "obstacle_filter:", "hard_limits:", "task:", "epsilon:"})
    EXPECT_NE(y.find(key), std::string::npos) << key << " in\n" << y;
}

TEST(ConfigWrite, WhatIsWrittenIsStillValidated) {
  arm::ArmProcessParams a;
  a.robot = "r.yaml";
  a.controller.hard_limits.enabled = false;  // the live arm refuses it
  try {
    roundTrip(a);
    FAIL() << "accepted";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("controller.hard_limits.enabled"), std::string::npos) << e.what();
  }
}
}  // namespace
