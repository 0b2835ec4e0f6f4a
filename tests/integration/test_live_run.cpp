// phri run: phri-sim and phri-arm-control on loopback play the ellipse-with-obstacle scenario for
// one period: no faults, (almost) no deadline misses on the command topic, the hand path within
// 2 mm of the offline run's.
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

// One live run; the metrics it wrote.
nlohmann::json liveRun(const std::string& out, std::string& log) {
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/arm_fig4_8_ellipse_avoid.yaml",
                    "--out", out, "--domain", std::to_string(testDomain(7))});
  log.clear();
  while (auto line = run.readLine(std::chrono::seconds(90))) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  if (!(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0)) return nullptr;
  std::ifstream f(out + "/metrics.json");
  return f.good() ? nlohmann::json::parse(f) : nlohmann::json(nullptr);
}

TEST(LiveRun, EllipseWithObstacleMatchesTheOfflineRun) {
  const std::string out = testing::TempDir() + "phri_live_fig4_8";
  std::string log;
  const nlohmann::json m = liveRun(out, log);
  ASSERT_FALSE(m.is_null()) << log;
  std::printf("live run: faults %d, command deadline misses %d, hand path deviation %.3f mm, clearance %.1f mm\n",
              m["faults"].get<int>(), m["deadline_misses"]["phri/arm/joint_velocity_command"].get<int>(),
              m["hand_path_deviation_from_offline_mm"].get<double>(), m["min_obstacle_clearance_mm"].get<double>());
  EXPECT_EQ(m["faults"].get<int>(), 0) << log;
  // Zero is the target (issue 5). This machine is a shared 2-core VM without a real-time kernel:
  // a stall of the whole VM can hold one 10 ms command past its 20 ms deadline (0 to 3 per
  // 31 s run measured, with SCHED_FIFO). The bound here catches a broken stream, not a stall.
  EXPECT_LE(m["deadline_misses"]["phri/arm/joint_velocity_command"].get<int>(), 5) << log;
  EXPECT_LE(m["hand_path_deviation_from_offline_mm"].get<double>(), 2.0);
  EXPECT_GT(m["min_obstacle_clearance_mm"].get<double>(), 0.0);
  EXPECT_GT(m["samples"]["joint_states"].get<int>(), 3000);  // 31.4 s at 100 Hz
  for (const char* file : {"/scenario.yaml", "/arm_control.yaml", "/recording/joint_states.csv",
                           "/recording/ground_truth.csv", "/recording/faults.csv", "/joint_velocities.png",
                           "/offline/metrics.json"})
    EXPECT_TRUE(std::ifstream(out + file).good()) << file;
}
}  // namespace
