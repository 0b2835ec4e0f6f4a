// phri-lwa-driver as a process: the closed loop of config/systems/emulated_robot.yaml (arm control
// -> driver -> emulated PowerCube modules -> joint states -> arm control; the wheels' and the hand's
// drivers beside it), and the arm's bus
// unplugged mid-run (the emulator killed): the driver halts and says why, the arm controller
// holds for its stale joint state, nothing crashes.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <sstream>
#include <sys/wait.h>
#include <thread>

namespace {
using namespace phri::testing;
using nlohmann::json;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }

std::vector<double> exitPositions(const std::string& out) {
  const std::string key = "modules at exit (rad): ";
  const auto pos = out.find(key);
  std::vector<double> q;
  if (pos == std::string::npos) return q;
  std::istringstream in(out.substr(pos + key.size(), out.find('\n', pos) - pos - key.size()));
  for (double v; in >> v;) q.push_back(v);
  return q;
}
}  // namespace

TEST(LwaDriverProcess, ClosesTheLoopThroughTheEmulatedModules) {
  const int domain = testDomain(97);
  ChildProcess launch({PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/config/systems/emulated_robot.yaml", "--duration", "6",
                       "--domain", std::to_string(domain)});
  std::string out;
  while (auto line = launch.readLine(std::chrono::seconds(30))) out += *line + "\n";
  const auto st = launch.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << out;
  EXPECT_NE(out.find("[lwa_driver] "), std::string::npos);
  EXPECT_NE(out.find("7 modules on unix:lwa-" + std::to_string(domain) + ": ready"), std::string::npos) << out;
  // The command stream: about 100 Hz from the first command to the end, none non-finite.
  const auto pos = out.find("[command_watch] {\"deadline_missed\"");
  ASSERT_NE(pos, std::string::npos) << out;
  const json watch = json::parse(out.substr(pos + 16, out.find('\n', pos) - pos - 16));
  EXPECT_EQ(watch.value("non_finite_samples", -1), 0);
  EXPECT_GT(watch.value("samples", 0), 250) << out;
  // The driver passed every command on: none refused, never halted while running.
  EXPECT_NE(out.find(" 0 refused, 0 stale,"), std::string::npos) << out;
  EXPECT_EQ(out.find("halted:"), std::string::npos) << out;
  // The modules moved: the hand went +y at 30 mm/s for seconds (from the demo's start pose).
  const std::vector<double> q = exitPositions(out);
  ASSERT_EQ(q.size(), 7u) << out;
  const double start_deg[7] = {-20, -50, 0, -70, 0, -30, 0};
  double moved = 0;
  for (std::size_t j = 0; j < 7; ++j) moved = std::max(moved, std::abs(q[j] - start_deg[j] * M_PI / 180));
  EXPECT_GT(moved, 0.05) << out;
  // The platform crept ahead through the wheel driver (20 mm/s for seconds), and the hand closed
  // on its emulated object through the BH8 driver.
  std::smatch mx;
  ASSERT_TRUE(std::regex_search(out, mx, std::regex(R"(\[wheel-driver\] stopped: odometry x ([0-9.]+) mm)"))) << out;
  EXPECT_GT(std::stod(mx[1]), 40.0) << out;
  EXPECT_NE(out.find("[bh8-driver] close (sequence 1) done: "), std::string::npos) << out;
  EXPECT_NE(out.find(", grasped"), std::string::npos) << out;
}

TEST(LwaDriverProcess, AnUnpluggedBusHaltsTheDriverAndTheArmHolds) {
  const int domain = testDomain(98);
  const std::vector<std::string> dds{"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(),
                                     "--profile", "phri_loopback"};
  auto with = [&](std::vector<std::string> v) { v.insert(v.end(), dds.begin(), dds.end()); return v; };
  const std::string cfg = std::string(PHRI_SOURCE_DIR) + "/config/";
  ChildProcess emulator(with({bin("phri-lwa-emulator"), "--config", cfg + "drivers/lwa_emulator.yaml"}));
  ChildProcess driver(with({bin("phri-lwa-driver"), "--config", cfg + "drivers/lwa.yaml"}));
  ChildProcess arm(with({bin("phri-arm-control"), "--config", cfg + "arm_control/default.yaml"}));
  ChildProcess mode(with({PHRI_BIN, "topic", "pub", "phri/arm/mode", "--mode", "hand_velocity"}));
  ChildProcess task(with({PHRI_BIN, "topic", "pub", "phri/arm/hand_twist", "--rate", "50", "--twist", "0,30,0,0,0,0", "--mask", "7"}));
  std::string log;
  ASSERT_TRUE(waitForLine(driver, "] ok", log, std::chrono::seconds(30))) << log;  // commands are passing
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto t = steadyNowNs();
  emulator.signal(SIGKILL);
  ASSERT_TRUE(waitForLine(driver, "halted: CAN port unix:lwa-" + std::to_string(domain) + ": closed", log, std::chrono::seconds(5))) << log;
  EXPECT_LT(steadyNowNs() - t, 200'000'000) << "detected within 0.2 s";
  std::string arm_log;
  EXPECT_TRUE(waitForLine(arm, "joint_states stale", arm_log, std::chrono::seconds(5))) << arm_log;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_FALSE(driver.wait(std::chrono::milliseconds(0)).has_value()) << "the driver still runs (halted, reporting)";
  driver.signal(SIGTERM);
  const auto st = driver.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  for (auto* p : {&arm, &mode, &task}) p->signal(SIGTERM);
}

// The live Fig 4.8 scenario (the ellipse past the obstacle) with the arm through phri-lwa-driver on
// phri-lwa-emulator instead of phri-sim's drives: the same metrics as with phri-sim within the
// live tolerances of LiveRun.EllipseWithObstacleMatchesTheOfflineRun.
TEST(DriversLiveAlone, Fig48ThroughTheArmDriverMatchesTheOfflineRun) {
  const std::string out = testing::TempDir() + "phri_live_fig4_8_lwa_driver";
  const std::string topic = "phri/arm/joint_velocity_command";
  std::string log;
  const json m = runWithStallRetry(
      "DriversLiveAlone.Fig48ThroughTheArmDriverMatchesTheOfflineRun",
      [&] {
        json r = phriRunCommand({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/arm_fig4_8_ellipse_avoid.yaml",
                                 "--out", out, "--domain", std::to_string(testDomain(99)), "--arm-device", "emulated"},
                                out, log);
        if (!r.is_null())
          std::printf("through the driver: faults %d %s, command deadline misses %d, hand path deviation %.3f mm, end gap %.2f mm, "
                      "clearance %.1f mm\n",
                      r["faults"].get<int>(), r["faults_by_kind"].dump().c_str(), r["deadline_misses"][topic].get<int>(),
                      r["hand_path_deviation_from_offline_mm"].get<double>(), r["hand_end_gap_from_offline_mm"].get<double>(),
                      r["min_obstacle_clearance_mm"].get<double>());
        return r;
      },
      [&](const json& r) { return missesNotFromHostStalls(r, topic) == 0 && faultsNotFromHostStalls(r) == 0; });
  ASSERT_FALSE(m.is_null()) << log;
  EXPECT_EQ(missesNotFromHostStalls(m, topic), 0) << log;
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  EXPECT_LE(m["hand_path_deviation_from_offline_mm"].get<double>(), 2.0);
  EXPECT_LE(m["hand_end_gap_from_offline_mm"].get<double>(), 10.0);
  EXPECT_GT(m["min_obstacle_clearance_mm"].get<double>(), 0.0);
  // The joint states are the driver's: recorded in scenario time over the whole run.
  EXPECT_GT(m["samples"]["joint_states"].get<int>(), 2500);
}
