// phri-arm-control as a process over loopback DDS: corrupt inputs never produce a non-finite
// command, an obstacle array over its bound is truncated with a warning, and a stale joint state stops the command stream (the drives then brake on their deadline).
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>
#include <thread>

namespace {
using namespace phri::testing;
using nlohmann::json;

std::string bin(const std::string& name) { return std::string(PHRI_BIN_DIR) + "/" + name; }

// Launches tests/integration/systems/SYSTEM for 5 s: `out` gets its whole output; returns the
// command watcher's last line (its counts), null when the launch failed or the line is missing.
json runAdversarial(const std::string& system, int domain_offset, std::string& out) {
  ChildProcess launch({PHRI_BIN, "launch", std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/" + system,
                       "--duration", "5", "--domain", std::to_string(testDomain(domain_offset))});
  while (auto line = launch.readLine(std::chrono::seconds(30))) out += *line + "\n";
  auto st = launch.wait(std::chrono::seconds(10));
  if (!(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0)) return nullptr;
  const auto pos = out.find("[command_watch] {\"deadline_missed\"");
  if (pos == std::string::npos) return nullptr;
  return json::parse(out.substr(pos + 16, out.find('\n', pos) - pos - 16));
}

TEST(ArmControlProcess, CorruptInputsNeverReachTheCommands) {
  std::string out;
  const json stopped = runAdversarial("arm_adversarial.yaml", 5, out);
  ASSERT_FALSE(stopped.is_null()) << "the launch failed or the command watcher said nothing\n" << out;
  EXPECT_EQ(stopped.value("non_finite_samples", -1), 0);
  EXPECT_GT(stopped.value("samples", 0), 300) << out;  // about 100 Hz for ~4 s after discovery
  // Each kind of corruption was seen and rejected.
  for (const char* why : {"non-finite value", "absurd value (beyond 4 pi rad)", "wrong number of positions"})
    EXPECT_NE(out.find(std::string("rejected input joint_states.position: ") + why), std::string::npos) << why;
  // 100 obstacle points against a bound of 64: truncated, with a warning.
  EXPECT_NE(out.find("phri/perception/arm_obstacles.points: 100 points over the bound 64: truncated"), std::string::npos);
}

// The target stream of target tracking (phri/arm/target) corrupt every 5th sample: each kind is
// rejected with its reason, the last good target holds, and no command is non-finite.
TEST(ArmControlProcess, CorruptTargetsNeverReachTheCommands) {
  std::string out;
  const json stopped = runAdversarial("arm_adversarial_target.yaml", 9, out);
  ASSERT_FALSE(stopped.is_null()) << "the launch failed or the command watcher said nothing\n" << out;
  EXPECT_EQ(stopped.value("non_finite_samples", -1), 0);
  EXPECT_GT(stopped.value("samples", 0), 300);
  EXPECT_NE(out.find("rejected input phri/arm/target: non-finite target or timeout_s not > 0 (last good target holds)"),
            std::string::npos) << out;
  EXPECT_NE(out.find("rejected input phri/arm/target: absurd value (farther than "), std::string::npos) << out;
  EXPECT_NE(out.find("mm, four arm lengths) (last good target holds)"), std::string::npos);
}

TEST(ArmControlProcess, StaleJointStateStopsCommanding) {
  const int domain = testDomain(6);
  const std::vector<std::string> dds{"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(),
                                     "--profile", "phri_loopback"};
  auto with = [&](std::vector<std::string> v) { v.insert(v.end(), dds.begin(), dds.end()); return v; };
  ChildProcess watch(with({PHRI_BIN, "topic", "watch", "phri/arm/joint_velocity_command", "--rate", "100"}));
  ChildProcess arm(with({bin("phri-arm-control"), "--config", std::string(PHRI_SOURCE_DIR) + "/config/arm_control/default.yaml"}));
  ChildProcess source(with({PHRI_BIN, "topic", "pub", "joint_states", "--rate", "100", "--joints", "7"}));
  bool commanding = false;
  while (auto line = watch.readLine(std::chrono::seconds(15)))
    if (line->find("first_sample") != std::string::npos) { commanding = true; break; }
  ASSERT_TRUE(commanding);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const auto killed_at = steadyNowNs();
  source.signal(SIGKILL);
  std::optional<json> missed;
  while (auto line = watch.readLine(std::chrono::seconds(3))) {
    if (line->empty() || (*line)[0] != '{') continue;
    json j = json::parse(*line, nullptr, false);
    if (!j.is_discarded() && j.value("event", "") == "deadline_missed" && j.value("t_ns", std::int64_t{0}) > killed_at) {
      missed = j;
      break;
    }
  }
  ASSERT_TRUE(missed) << "the command stream did not stop after the joint states went stale";
  const double periods = (missed->value("t_ns", std::int64_t{0}) - killed_at) / 1e7;
  EXPECT_LE(periods, 7.0);  // 3 periods to judge the state stale, then the command deadline (3 periods)
  std::printf("command stream stopped %.2f periods after the joint-state source was killed\n", periods);
  arm.signal(SIGTERM);
  auto st = arm.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st && WIFEXITED(*st)) << "phri-arm-control did not stop on SIGTERM";
  EXPECT_EQ(WEXITSTATUS(*st), 0);
  std::string log;
  while (auto line = arm.readLine(std::chrono::milliseconds(200))) log += *line + "\n";
  EXPECT_NE(log.find("joint_states stale: not commanding"), std::string::npos) << log;
}

TEST(ArmControlProcess, BadConfigExitsWithOneLineReason) {
  ChildProcess arm({bin("phri-arm-control"), "--config",
                    std::string(PHRI_SOURCE_DIR) + "/tests/integration/systems/arm_bad_config.yaml"});
  std::string out;
  while (auto line = arm.readLine(std::chrono::seconds(10))) out += *line + "\n";
  auto st = arm.wait(std::chrono::seconds(5));
  ASSERT_TRUE(st && WIFEXITED(*st));
  EXPECT_EQ(WEXITSTATUS(*st), 2);
  EXPECT_NE(out.find("phri-arm-control: bad config: " + std::string(PHRI_SOURCE_DIR) +
                     "/tests/integration/systems/arm_bad_config.yaml:5: controller.hard_limits.enabled: the hard "
                     "limit stage cannot be disabled on a live arm (only in offline baselines)"),
            std::string::npos)
      << out;
}
}  // namespace
