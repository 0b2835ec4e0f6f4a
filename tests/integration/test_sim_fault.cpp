// phri-arm-control killed with SIGKILL mid-motion: the simulated arm is at rest within its command
// deadline plus the braking time, with no limit exceeded; a restarted controller resumes the task.
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <regex>
#include <sys/wait.h>
#include <thread>

namespace {
using namespace phri::testing;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }

// Reads lines until one contains `what`; all lines go to `log`.
bool waitFor(ChildProcess& p, const std::string& what, std::chrono::seconds timeout, std::string& log, std::string* line_out = nullptr) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    auto line = p.readLine(std::chrono::milliseconds(200));
    if (!line) continue;
    log += *line + "\n";
    if (line->find(what) != std::string::npos) {
      if (line_out) *line_out = *line;
      return true;
    }
  }
  return false;
}

// What both tests start phri-sim and phri-arm-control with.
struct SimArmRun {
  explicit SimArmRun(int domain)
      : dds{"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(), "--profile", "phri_loopback",
            "--log-level", "info"} {}
  std::vector<std::string> with(std::vector<std::string> v) const {
    v.insert(v.end(), dds.begin(), dds.end());
    return v;
  }
  std::vector<std::string> dds;
  std::string scenario = std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/sim_fault_scenario.yaml";
  std::string arm_cfg = std::string(PHRI_SOURCE_DIR) + "/config/arm_control/default.yaml";
};

TEST(SimFault, ControllerKilledMidMotionArmBrakesAndResumes) {
  const int domain = testDomain(8);
  const SimArmRun set(domain);
  auto with = [&](std::vector<std::string> v) { return set.with(std::move(v)); };
  const std::string& scenario = set.scenario;
  const std::string& arm_cfg = set.arm_cfg;
  ChildProcess sim(with({bin("phri-sim"), "--config", scenario}));
  std::string sim_log, line;
  {
    ChildProcess arm(with({bin("phri-arm-control"), "--config", arm_cfg}));
    ASSERT_TRUE(waitFor(sim, "scenario clock starts", std::chrono::seconds(20), sim_log)) << sim_log;
    std::this_thread::sleep_for(std::chrono::seconds(3));  // mid-motion: the hand moves at 60 mm/s
    // What phri-sim logged before the kill (a host stall may have made it brake and resume once)
    // is read now, so the "at rest" line below is the one after the kill.
    while (auto l = sim.readLine(std::chrono::milliseconds(50))) sim_log += *l + "\n";
    arm.signal(SIGKILL);
    arm.wait(std::chrono::seconds(5));
  }
  ASSERT_TRUE(waitFor(sim, "at rest at t =", std::chrono::seconds(5), sim_log, &line)) << sim_log;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(line, m, std::regex(R"(([0-9.]+) s after the last command)"))) << line;
  const double rest_after = std::stod(m[1]);
  // Deadline (3 periods, 30 ms) plus braking from at most 0.91 rad/s at the LWA's slowest
  // deceleration (2.88 rad/s^2) is 0.34 s; the ellipse's joint speeds are far lower.
  std::printf("simulated arm at rest %.3f s after the controller's last command\n", rest_after);
  EXPECT_LE(rest_after, 0.03 + 0.91 / 2.876 + 0.01);
  // A restarted controller resumes the task.
  ChildProcess arm2(with({bin("phri-arm-control"), "--config", arm_cfg}));
  ASSERT_TRUE(waitFor(sim, "commands resumed at t =", std::chrono::seconds(20), sim_log)) << sim_log;
  ASSERT_TRUE(waitFor(sim, "scenario done", std::chrono::seconds(30), sim_log)) << sim_log;
  arm2.signal(SIGTERM);
  auto st = sim.wait(std::chrono::seconds(10));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << sim_log;
  // The only fault is the command deadline itself: no position, velocity or acceleration excess.
  EXPECT_NE(sim_log.find("command_deadline"), std::string::npos) << sim_log;
  for (const char* kind : {"joint_position", "joint_velocity", "joint_acceleration", "bad_command"})
    EXPECT_EQ(sim_log.find(std::string(" s: ") + kind), std::string::npos) << kind << "\n" << sim_log;
}

// Two controllers commanding one arm: the simulated drives cannot tell which to obey, and a
// keep-last-1 reader would take whichever came last unnoticed. phri-sim reports it as a fault.
TEST(SimFault, ASecondCommandWriterIsReported) {
  const int domain = testDomain(19);
  const SimArmRun set(domain);
  auto with = [&](std::vector<std::string> v) { return set.with(std::move(v)); };
  const std::string& scenario = set.scenario;
  const std::string& arm_cfg = set.arm_cfg;
  ChildProcess sim(with({bin("phri-sim"), "--config", scenario}));
  ChildProcess arm(with({bin("phri-arm-control"), "--config", arm_cfg}));
  std::string sim_log;
  ASSERT_TRUE(waitFor(sim, "scenario clock starts", std::chrono::seconds(20), sim_log)) << sim_log;
  EXPECT_EQ(sim_log.find("writers on"), std::string::npos) << sim_log;
  ChildProcess rogue(with({bin("phri-arm-control"), "--config", arm_cfg}));
  EXPECT_TRUE(waitFor(sim, "bad_command (joint or wheel -1) value 2.0000 limit 1.0000 2 writers on "
                           "phri/arm/joint_velocity_command: commands from more than one controller",
                      std::chrono::seconds(20), sim_log))
      << sim_log;
  rogue.signal(SIGTERM), arm.signal(SIGTERM), sim.signal(SIGTERM);
}
// A controller restarted at once after a kill takes over within the killed one's last 100 ms: one
// switch between writers is a handover, not two controllers commanding at once.
TEST(SimFault, AnImmediateRestartIsAHandoverNotASecondWriter) {
  const int domain = testDomain(20);
  const SimArmRun set(domain);
  auto with = [&](std::vector<std::string> v) { return set.with(std::move(v)); };
  ChildProcess sim(with({bin("phri-sim"), "--config", set.scenario}));
  std::string sim_log;
  auto arm = std::make_unique<ChildProcess>(with({bin("phri-arm-control"), "--config", set.arm_cfg}));
  ASSERT_TRUE(waitFor(sim, "scenario clock starts", std::chrono::seconds(20), sim_log)) << sim_log;
  std::this_thread::sleep_for(std::chrono::seconds(1));
  arm->signal(SIGKILL);
  arm->wait(std::chrono::seconds(5));
  arm = std::make_unique<ChildProcess>(with({bin("phri-arm-control"), "--config", set.arm_cfg}));
  ASSERT_TRUE(waitFor(sim, "commands resumed at t =", std::chrono::seconds(20), sim_log)) << sim_log;
  std::this_thread::sleep_for(std::chrono::seconds(1));
  while (auto l = sim.readLine(std::chrono::milliseconds(50))) sim_log += *l + "\n";
  EXPECT_EQ(sim_log.find("writers on"), std::string::npos) << sim_log;
  arm->signal(SIGTERM), sim.signal(SIGTERM);
}
}  // namespace
