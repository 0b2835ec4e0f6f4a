// phri-urg-driver as a process: `scan` through the driver and the emulated URG-04LX (fed by
// phri-sim's ray cast) in the live passage, with the same metrics as with phri-sim's laser; and the
// sensor unplugged mid-run (the emulator killed, its pty gone): the driver says so at once, keeps
// running and publishes nothing.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <sys/wait.h>
#include <thread>

namespace {
using namespace phri::testing;
using nlohmann::json;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST(UrgDriverProcess, AnUnpluggedSensorIsReportedAtOnceAndNothingIsPublished) {
  const int domain = testDomain(96);
  const std::vector<std::string> dds{"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(),
                                     "--profile", "phri_loopback", "--log-level", "info"};
  auto with = [&](std::vector<std::string> v) { v.insert(v.end(), dds.begin(), dds.end()); return v; };
  const std::string emu_cfg = writeFile("urg_emulator_unplug.yaml", "serial: pty:urg-unplug\n");
  const std::string drv_cfg = writeFile("urg_unplug.yaml", "serial: pty:urg-unplug\nconnect_timeout_s: 10\n");
  ChildProcess emulator(with({bin("phri-urg-emulator"), "--config", emu_cfg}));
  ChildProcess driver(with({bin("phri-urg-driver"), "--config", drv_cfg}));
  std::string log;
  ASSERT_TRUE(waitForLine(driver, "URG-04LX (phri emulator) on ", log, std::chrono::seconds(30))) << log;
  ASSERT_TRUE(waitForLine(driver, "] active", log, std::chrono::seconds(10))) << log;
  // Scans arrive at the sensor's 10 Hz (3 s of watching, the watcher's own discovery included).
  ChildProcess watch(with({PHRI_BIN, "topic", "watch", "scan", "--duration", "3"}));
  std::string wlog;
  ASSERT_TRUE(waitForLine(watch, "\"event\":\"stopped\"", wlog, std::chrono::seconds(10))) << wlog;
  const auto at = wlog.find("\"samples\":");
  ASSERT_NE(at, std::string::npos) << wlog;
  const int samples = std::stoi(wlog.substr(at + 10));
  EXPECT_GE(samples, 23) << wlog;
  EXPECT_LE(samples, 31) << wlog;
  const auto t = steadyNowNs();
  emulator.signal(SIGKILL);
  ASSERT_TRUE(waitForLine(driver, "closed (unplugged?): publishing nothing", log, std::chrono::seconds(5))) << log;
  EXPECT_LT(steadyNowNs() - t, 300'000'000) << "detected within one deadline (0.3 s)";
  ChildProcess after(with({PHRI_BIN, "topic", "watch", "scan", "--duration", "1.0"}));
  std::string alog;
  ASSERT_TRUE(waitForLine(after, "\"event\":\"stopped\"", alog, std::chrono::seconds(10))) << alog;
  EXPECT_NE(alog.find("\"samples\":0"), std::string::npos) << alog;
  EXPECT_FALSE(driver.wait(std::chrono::milliseconds(0)).has_value()) << "the driver still runs (reporting)";
  driver.signal(SIGTERM);
  const auto st = driver.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
}

// The live passage (Fig 6.11, left) with `scan` from phri-urg-driver on phri-urg-emulator instead of
// phri-sim: the metrics of LiveMobile.PassageOnTheLeftOverDds, within its tolerances.
TEST(DriversLiveAlone, PassageThroughTheLaserDriverMatchesTheOfflineRun) {
  const std::string out = testing::TempDir() + "phri_live_passage_urg_driver";
  std::string log;
  const json m = runWithStallRetry(
      "DriversLiveAlone.PassageThroughTheLaserDriverMatchesTheOfflineRun",
      [&] {
        json r = phriRunCommand({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml",
                                 "--out", out, "--domain", std::to_string(testDomain(95)), "--laser-device", "emulated"},
                                out, log);
        if (!r.is_null()) printPassage("through the laser driver", r);
        return r;
      },
      passageClean);
  ASSERT_FALSE(m.is_null()) << log;
  expectPassageMetrics(m, log);
  // The scans were the driver's: it ran the whole run, and phri-sim published its ray cast as truth.
  EXPECT_NE(log.find("[run]   urg-driver "), std::string::npos) << log;
  EXPECT_NE(log.find("[run]   urg-emulator "), std::string::npos) << log;
  std::ifstream played(out + "/scenario.yaml");
  const std::string text((std::istreambuf_iterator<char>(played)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("laser_device: external"), std::string::npos);
}
