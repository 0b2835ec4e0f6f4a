// phri-bh8-driver as a process, on phri-bh8-emulator's hand (a pty): phri/gripper/state at its
// rate; close grasps the emulated object (every finger stalled on it, strain read), spread and
// open move; a spread outside 0..pi is refused, never sent; the hand unplugged (the emulator
// killed, its pty closed) is said at once, nothing published after, no crash. Then the live
// track-grasp-drop task through them.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <regex>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }

}  // namespace

TEST(Bh8DriverProcess, GraspsSpreadsOpensRefusesABadSpreadAndSaysAnUnpluggedHand) {
  const int domain = testDomain(101);
  const std::vector<std::string> dds = loopbackDds(domain);
  auto with = [&](std::vector<std::string> v) { return withDds(std::move(v), dds); };
  auto command = [&](std::vector<std::string> args) {
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "phri/gripper/command"};
    pub.insert(pub.end(), args.begin(), args.end());
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess p(pub);
    const auto st = p.wait(std::chrono::seconds(20));
    return st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0;
  };
  const std::string cfg = std::string(PHRI_SOURCE_DIR) + "/config/drivers/";
  ChildProcess emulator(with({bin("phri-bh8-emulator"), "--config", cfg + "bh8_emulator.yaml"}));
  ChildProcess driver(with({bin("phri-bh8-driver"), "--config", cfg + "bh8.yaml"}));
  std::string log;
  ASSERT_TRUE(waitForLine(driver, ": initialised", log, std::chrono::seconds(30))) << log;
  ASSERT_TRUE(waitForLine(driver, "] active", log, std::chrono::seconds(10))) << log;
  const int n = samplesOnTopic(dds, "phri/gripper/state", 2.0);
  EXPECT_GE(n, 40) << "30 Hz";
  EXPECT_LE(n, 65);
  // Close: each finger stops on the object at 9000 of 17800 counts (1.2 rad), pressing on it.
  ASSERT_TRUE(command({"--gripper", "close"}));
  ASSERT_TRUE(waitForLine(driver, "close (sequence 1) done: ", log, std::chrono::seconds(10))) << log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(close \(sequence 1\) done: fingers ([0-9.]+) ([0-9.]+) ([0-9.]+) rad.*, grasped)"))) << log;
  for (int i = 1; i <= 3; ++i) EXPECT_NEAR(std::stod(m[i]), 9000 * 140.0 * M_PI / 180 / 17800, 0.03) << log;
  // Spread to 1 rad, then a spread of 4 rad (past pi): refused here, never sent to the hand.
  ASSERT_TRUE(command({"--gripper", "spread", "--spread", "1.0"}));
  ASSERT_TRUE(waitForLine(driver, "spread (sequence 1) done: ", log, std::chrono::seconds(10))) << log;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(spread \(sequence 1\) done: .* spread ([0-9.]+) rad)"))) << log;
  EXPECT_NEAR(std::stod(m[1]), 1.0, 0.002);
  ASSERT_TRUE(command({"--gripper", "spread", "--spread", "4.0"}));
  ASSERT_TRUE(waitForLine(driver, "phri/gripper/command: spread_rad outside 0..pi (sequence 1): not executed", log, std::chrono::seconds(10))) << log;
  // Open: the fingers back to 0.
  ASSERT_TRUE(command({"--gripper", "open"}));
  ASSERT_TRUE(waitForLine(driver, "open (sequence 1) done: fingers 0.000 0.000 0.000 rad", log, std::chrono::seconds(10))) << log;
  // The hand unplugged: said within a state period and a read, nothing published after.
  const auto t = steadyNowNs();
  emulator.signal(SIGKILL);
  ASSERT_TRUE(waitForLine(driver, "closed: publishing nothing", log, std::chrono::seconds(5))) << log;
  EXPECT_LT(steadyNowNs() - t, 200'000'000) << "said within 200 ms";
  EXPECT_EQ(samplesOnTopic(dds, "phri/gripper/state", 1.0), 0);
  EXPECT_FALSE(driver.wait(std::chrono::milliseconds(0)).has_value()) << "the driver still runs (reporting)";
  driver.signal(SIGTERM);
  const auto st = driver.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
}

// Track, grasp and drop (section 4.5) with the hand through phri-bh8-driver on phri-bh8-emulator,
// which closes on the object phri-sim hands it (sim/hand_object): the task succeeds as with
// phri-sim's hand (LiveGrasp), within its tolerance, the object at the goal, no fault.
TEST(DriversLive, TrackGraspDropThroughTheHandDriverSucceedsAsWithPhriSimsHand) {
  const std::string out = testing::TempDir() + "phri_live_grasp_bh8_driver";
  std::string log;
  const nlohmann::json m = runWithStallRetry(
      "DriversLive.TrackGraspDropThroughTheHandDriverSucceedsAsWithPhriSimsHand",
      [&] {
        return phriRunCommand({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_track_grasp_drop.yaml", "--out", out,
                               "--domain", std::to_string(testDomain(102)), "--hand-device", "emulated"},
                              out, log);
      },
      [](const nlohmann::json& r) { return faultsNotFromHostStalls(r) == 0; });
  ASSERT_FALSE(m.is_null()) << log;
  expectGraspTask(m, log);
  EXPECT_NE(log.find("[run]   bh8-driver     phri/gripper/command"), std::string::npos) << log;
  std::printf("through the hand driver: grasped at t = %.2f s, %.1f mm from the hand; released at t = %.2f s, %.1f mm from the goal\n",
              m["object_grasped_s"].get<double>(), m["object_grasp_error_mm"].get<double>(), m["object_released_s"].get<double>(),
              m["object_final_to_goal_mm"].get<double>());
}
