// phri-wheel-driver as a process, on phri-wheel-emulator's CiA 402 drives: a step past the wheels'
// acceleration is refused; cmd_vel drives the platform and odom_pose follows at the driver's rate;
// a stale stream brings the wheels to rest; a
// lateral speed (a differential platform has none) is said and never applied; the drives unplugged
// (the emulator killed) halt the driver within one deadline, naming the wheel, with no crash. The
// passage through it is DriversLive (test_ft_driver_process.cpp).
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }


}  // namespace

TEST(WheelDriverProcess, DrivesOnCmdVelRestsOnAStaleStreamAndHaltsWhenTheDrivesAreUnplugged) {
  const int domain = testDomain(100);
  const std::vector<std::string> dds = loopbackDds(domain);
  auto with = [&](std::vector<std::string> v) { return withDds(std::move(v), dds); };
  const std::string cfg = std::string(PHRI_SOURCE_DIR) + "/config/drivers/";
  ChildProcess emulator(with({bin("phri-wheel-emulator"), "--config", cfg + "wheel_emulator.yaml"}));
  ChildProcess driver(with({bin("phri-wheel-driver"), "--config", cfg + "wheels.yaml"}));
  std::string log;
  ASSERT_TRUE(waitForLine(driver, "wheel drives (nodes 1 and 2) on unix:wheels-" + std::to_string(domain) + ": configured", log,
                          std::chrono::seconds(30)))
      << log;
  ASSERT_TRUE(waitForLine(driver, "operation enabled", log, std::chrono::seconds(10))) << log;
  ASSERT_TRUE(waitForLine(driver, "] active", log, std::chrono::seconds(10))) << log;
  // odom_pose from the start, at the driver's 50 Hz (the watcher's own discovery included).
  const int n = samplesOnTopic(dds, "odom_pose", 2.0);
  EXPECT_GE(n, 70) << "50 Hz";
  EXPECT_LE(n, 105);
  {
    // 0.2 m/s at once: 2 rad/s in one 20 ms period, far past the wheels' 12 rad/s^2: refused (rest).
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "cmd_vel", "--rate", "50", "--twist", "0.2,0,0,0,0,0", "--count", "25",
                                 "--wait-readers", "10"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess cmd(pub);
    ASSERT_TRUE(waitForLine(driver, "command refused: left wheel (node 1): ", log, std::chrono::seconds(10))) << log;
    EXPECT_TRUE(std::regex_search(log, std::regex(R"(command refused: left wheel \(node 1\): \d+\.\d\d rad/s\^2 beyond its limit 12\.00 rad/s\^2)"))) << log;
    cmd.wait(std::chrono::seconds(5));
  }
  {
    // 20 mm/s (0.2 rad/s: within one period's step) for 2 s (100 samples at 50 Hz), then nothing:
    // the stream goes stale.
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "cmd_vel", "--rate", "50", "--twist", "0.02,0,0,0,0,0", "--count", "100",
                                 "--wait-readers", "10"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess cmd(pub);
    ASSERT_TRUE(waitForLine(driver, "] ok", log, std::chrono::seconds(10))) << log;
    ASSERT_TRUE(waitForLine(driver, "no command for 40 ms: decelerating to rest", log, std::chrono::seconds(10))) << log;
    cmd.wait(std::chrono::seconds(5));
  }
  {
    // A lateral speed: said, never applied (the last good command is stale: the wheels stay at rest).
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "cmd_vel", "--rate", "50", "--twist", "0,0.1,0,0,0,0", "--count", "25",
                                 "--wait-readers", "10"};
    pub.insert(pub.end(), dds.begin(), dds.end());
    ChildProcess cmd(pub);
    ASSERT_TRUE(waitForLine(driver, "cmd_vel: a lateral speed on a differential platform (linear.y 0.1", log, std::chrono::seconds(10))) << log;
    cmd.wait(std::chrono::seconds(5));
  }
  const auto t = steadyNowNs();
  emulator.signal(SIGKILL);
  ASSERT_TRUE(waitForLine(driver, "halted: ", log, std::chrono::seconds(5))) << log;
  EXPECT_LT(steadyNowNs() - t, 100'000'000) << "within one deadline (40 ms) and a cycle";
  EXPECT_TRUE(std::regex_search(log, std::regex(R"(halted: (left wheel \(node 1\)|right wheel \(node 2\)): no PDO for \d+ ms)"))) << log;
  EXPECT_EQ(samplesOnTopic(dds, "odom_pose", 1.0), 0) << "halted: no odometry rather than a frozen one";
  EXPECT_FALSE(driver.wait(std::chrono::milliseconds(0)).has_value()) << "the driver still runs (reporting)";
  driver.signal(SIGTERM);
  ASSERT_TRUE(waitForLine(driver, "stopped: odometry x ", log, std::chrono::seconds(5))) << log;
  const auto st = driver.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st.has_value());
  EXPECT_TRUE(WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  // 2 s at 20 mm/s (the first samples may precede the match; the refused ones moved nothing):
  // 25-45 mm ahead, straight.
  std::smatch mx;
  ASSERT_TRUE(std::regex_search(log, mx, std::regex(R"(stopped: odometry x (-?[0-9.]+) mm, y (-?[0-9.]+) mm)"))) << log;
  EXPECT_GT(std::stod(mx[1]), 25);
  EXPECT_LT(std::stod(mx[1]), 45);
  EXPECT_NEAR(std::stod(mx[2]), 0, 1e-3);
}
