// phri-ft-driver as a process, on phri-ft-emulator loaded through sim/ft_truth: nothing published
// before a load is known, then force/raw at the sensor's rate; a load past the gauges' range is said saturated and never published; the sensor
// unplugged (the emulator killed) is said within one deadline, nothing published after, no crash.
// The live passage through it (with the laser's driver too) is DriversLive, below.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using nlohmann::json;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }


}  // namespace

TEST(FtDriverProcess, PublishesAtItsRateWithholdsASaturatedLoadAndSaysAnUnpluggedSensor) {
  const int domain = testDomain(94);
  const std::vector<std::string> dds = loopbackDds(domain);
  auto with = [&](std::vector<std::string> v) { return withDds(std::move(v), dds); };
  const std::string cfg = std::string(PHRI_SOURCE_DIR) + "/config/drivers/";
  ChildProcess emulator(with({bin("phri-ft-emulator"), "--config", cfg + "ft_emulator.yaml"}));
  ChildProcess driver(with({bin("phri-ft-driver"), "--config", cfg + "ft.yaml"}));
  std::string log;
  ASSERT_TRUE(waitForLine(driver, "F/T sensor FT-EMU1 on unix:ft-" + std::to_string(domain) + ": its own calibration, 400 counts/N, 8000 counts/N m",
                          log, std::chrono::seconds(30)))
      << log;
  ASSERT_TRUE(waitForLine(driver, "] active", log, std::chrono::seconds(10))) << log;
  // No load known yet (nothing on sim/ft_truth): the sensor is silent, nothing published.
  ASSERT_TRUE(waitForLine(driver, "stale: 0 of 2 answer frames within 8 ms on unix:ft-" + std::to_string(domain), log, std::chrono::seconds(5))) << log;
  EXPECT_EQ(samplesOnTopic(dds, "force/raw", 0.5), 0);
  {
    // 5 N along z from phri-sim's place: readings at 100 Hz.
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "sim/ft_truth", "--rate", "100", "--wrench", "0,0,5,0,0,0", "--count", "500"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess load(pub);
    ASSERT_TRUE(waitForLine(driver, "readings again", log, std::chrono::seconds(10))) << log;
    // 3 s of watching, the watcher's own discovery (0.1-0.5 s here) included.
    const int n = samplesOnTopic(dds, "force/raw", 3.0);
    EXPECT_GE(n, 230) << "100 Hz";
    EXPECT_LE(n, 310);
    load.wait(std::chrono::seconds(10));
  }
  {
    // 90 N along x: past the 80 N the int16 gauges hold at 400 counts/N.
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "sim/ft_truth", "--rate", "100", "--wrench", "90,0,0,0,0,0"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess load(pub);
    ASSERT_TRUE(waitForLine(driver, "saturated: gauge 0 saturated (", log, std::chrono::seconds(10))) << log;
    EXPECT_EQ(samplesOnTopic(dds, "force/raw", 1.0), 0) << "a saturated reading is never published";
    load.signal(SIGTERM);
    load.wait(std::chrono::seconds(5));
  }
  // 10 N again (the emulator keeps the last load): readings again.
  {
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "sim/ft_truth", "--rate", "100", "--wrench", "10,0,0,0,0,0", "--count", "50"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess load(pub);
    ASSERT_TRUE(waitForLine(driver, "readings again", log, std::chrono::seconds(10))) << log;
    load.wait(std::chrono::seconds(5));
  }
  const auto t = steadyNowNs();
  emulator.signal(SIGKILL);
  ASSERT_TRUE(waitForLine(driver, ", publishing nothing", log, std::chrono::seconds(5))) << log;
  EXPECT_LT(steadyNowNs() - t, 100'000'000) << "said within one deadline (30 ms) and a cycle";
  EXPECT_EQ(samplesOnTopic(dds, "force/raw", 1.0), 0);
  EXPECT_FALSE(driver.wait(std::chrono::milliseconds(0)).has_value()) << "the driver still runs (reporting)";
  driver.signal(SIGTERM);
  const auto st = driver.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
}

// The live passage (Fig 6.11, left) with `scan` through phri-urg-driver, force/raw through
// phri-ft-driver, the platform through phri-wheel-driver and the arm through phri-lwa-driver, each
// on its emulator (15 processes, every device of the mobile scenario through its driver):
// the metrics of LiveMobile.PassageOnTheLeftOverDds (`make drivers-live` repeats it 5 times).
// phri-sim follows the wheel driver's odometry and, without it, holds the platform where it last
// was: a driver that halts shows as a platform that stops short, never as the model's motion.
TEST(DriversLive, PassageThroughEveryDriverMatchesTheOfflineRun) {
  const std::string out = testing::TempDir() + "phri_live_passage_urg_ft_wheel_drivers";
  std::string log;
  const json m = runWithStallRetry(
      "DriversLive.PassageThroughEveryDriverMatchesTheOfflineRun",
      [&] {
        json r = phriRunCommand({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml", "--out",
                                 out, "--domain", std::to_string(testDomain(93)), "--laser-device", "emulated", "--ft-device", "emulated",
                                 "--base-device", "emulated", "--arm-device", "emulated"},
                                out, log);
        if (!r.is_null()) printPassage("through the laser, force, wheel and arm drivers", r);
        return r;
      },
      passageClean);
  ASSERT_FALSE(m.is_null()) << log;
  expectPassageMetrics(m, log);
  // Every component's health reached the recorder (14 instances on phri/health).
  for (const char* p : {"[run]   urg-driver ", "[run]   ft-driver ", "[run]   ft-emulator ", "[run]   wheel-driver ", "[run]   wheel-emulator ",
                        "[run]   lwa-driver ", "[run]   lwa-emulator "})
    EXPECT_NE(log.find(p), std::string::npos) << p;
  EXPECT_EQ(log.find("[wheel-driver] halted"), std::string::npos) << log;
  EXPECT_EQ(log.find("[lwa-driver] halted"), std::string::npos) << log;
  std::ifstream played(out + "/scenario.yaml");
  const std::string text((std::istreambuf_iterator<char>(played)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("ft_device: external"), std::string::npos);
  EXPECT_NE(text.find("base_device: external"), std::string::npos);
  EXPECT_NE(text.find("arm_device: external"), std::string::npos);
  EXPECT_NE(text.find("laser_device: external"), std::string::npos);
}
