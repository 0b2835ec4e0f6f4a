// Track, grasp and drop live (section 4.5, Fig 4.9): phri-sim moves the handle at 50 mm/s and asks
// phri-supervisor for track_grasp_drop; the supervisor drives the arm's target tracking
// (phri/arm/target) and the BH8 (phri/gripper/command, phri/gripper/state). The task must succeed,
// the hand must close within the task's tolerance of the moving handle, and the object must end at
// the goal; the ground truth judges all three.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {
using namespace phri::testing;
}

TEST(LiveGrasp, AMovingHandleIsGraspedWithinToleranceAndDroppedAtTheGoal) {
  const std::string out = testing::TempDir() + "phri_live_grasp";
  std::filesystem::remove_all(out);
  std::string log;
  const auto m = phriRunWithStallRetry("LiveGrasp", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_track_grasp_drop.yaml", out,
                                       testDomain(81), log);
  ASSERT_FALSE(m.is_null()) << log;
  expectGraspTask(m, log);
  // The object's weight on the wrist sensor: 0.3 kg x g across the grasp.
  ASSERT_TRUE(m["object_weight_step_n"].is_number());
  EXPECT_NEAR(m["object_weight_step_n"].get<double>(), 0.3 * 9.80665, 0.3);
  // The task's steps, in order, in task.csv.
  std::ifstream tc(out + "/task.csv");
  std::string all((std::istreambuf_iterator<char>(tc)), std::istreambuf_iterator<char>());
  std::size_t at = 0;
  for (const char* s : {",approach,", ",close,", ",lift,", ",carry,", ",lower,", ",release,", ",retreat,"}) {
    const auto p = all.find(s, at);
    EXPECT_NE(p, std::string::npos) << s << " missing or out of order in\n" << all;
    if (p != std::string::npos) at = p;
  }
  std::printf("live track_grasp_drop: grasped at t = %.2f s, %.1f mm from the hand; released at t = %.2f s, %.1f mm from the "
              "goal; weight step on the sensor %.2f N\n",
              m["object_grasped_s"].get<double>(), m["object_grasp_error_mm"].get<double>(), m["object_released_s"].get<double>(),
              m["object_final_to_goal_mm"].get<double>(), m["object_weight_step_n"].get<double>());
}
