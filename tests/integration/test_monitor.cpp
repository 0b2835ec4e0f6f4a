// phri monitor against a running phri-arm-control: the component's loop rate and the joint-state
// stream it reads, as JSON lines; then the process killed: the monitor names it lost and exits 1.
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using nlohmann::json;

TEST(Monitor, ShowsTheLoopAndItsStreamsAndNamesAComponentLost) {
  const std::vector<std::string> dds{"--domain", std::to_string(testDomain(16)), "--profiles", loopbackProfilesFile(),
                                     "--profile", "phri_loopback"};
  auto with = [&](std::vector<std::string> v) { v.insert(v.end(), dds.begin(), dds.end()); return v; };
  ChildProcess arm(with({std::string(PHRI_BIN_DIR) + "/phri-arm-control", "--config",
                         std::string(PHRI_SOURCE_DIR) + "/config/arm_control/default.yaml"}));
  ChildProcess source(with({PHRI_BIN, "topic", "pub", "joint_states", "--rate", "100", "--joints", "7"}));
  ChildProcess monitor(with({PHRI_BIN, "monitor", "--json", "--duration", "60", "--lost-after", "2"}));
  std::string log;
  json arm_seen;
  // Wait for a refresh that has the loop's rate (it needs two health samples).
  while (auto line = monitor.readLine(std::chrono::seconds(20))) {
    log += *line + "\n";
    if (line->empty() || (*line)[0] != '{') continue;
    const json j = json::parse(*line, nullptr, false);
    if (j.is_discarded()) continue;
    for (const auto& c : j["components"])
      if (c["component"] == "arm-control" && c["loop_rate_hz"].is_number()) arm_seen = c;
    if (!arm_seen.is_null()) break;
  }
  ASSERT_FALSE(arm_seen.is_null()) << log;
  // From discovery: joint_states written by the stand-in driver, read by the arm controller; the
  // arm's command stream written by it.
  json topics;
  for (std::size_t i = log.rfind("{\"components\""); i != std::string::npos;) {
    topics = json::parse(log.substr(i, log.find('\n', i) - i), nullptr, false)["topics"];
    break;
  }
  auto topic = [&](const std::string& name) {
    for (const auto& t : topics)
      if (t["topic"] == name) return t;
    return json();
  };
  const json js = topic("joint_states"), cmd = topic("phri/arm/joint_velocity_command");
  ASSERT_FALSE(js.is_null() || cmd.is_null()) << topics.dump();
  EXPECT_EQ(js["writers"], 1) << js.dump();
  EXPECT_EQ(js["writer_participants"], json::array({"phri-topic-pub"})) << js.dump();
  EXPECT_GE(js["readers"].get<int>(), 1) << js.dump();
  EXPECT_NE(js["reader_participants"].dump().find("phri-arm-control"), std::string::npos) << js.dump();
  EXPECT_EQ(cmd["writer_participants"], json::array({"phri-arm-control"})) << cmd.dump();
  EXPECT_EQ(arm_seen["state"], "active");
  EXPECT_NEAR(arm_seen["loop_rate_hz"].get<double>(), 100.0, 10.0) << arm_seen.dump();
  bool joint_states = false;
  for (const auto& t : arm_seen["reads"])
    if (t["topic"] == "joint_states" && t["rate_hz"].is_number()) {
      joint_states = true;
      EXPECT_NEAR(t["rate_hz"].get<double>(), 100.0, 15.0) << t.dump();
    }
  EXPECT_TRUE(joint_states) << arm_seen.dump();
  arm.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  while (auto line = monitor.readLine(std::chrono::seconds(10))) log += *line + "\n";
  auto st = monitor.wait(std::chrono::seconds(10));
  const double after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_TRUE(st && WIFEXITED(*st)) << log;
  EXPECT_EQ(WEXITSTATUS(*st), 1) << log;
  EXPECT_NE(log.find("phri monitor: component lost: arm-control (no health for "), std::string::npos) << log;
  EXPECT_LT(after_s, 6.0);
  std::printf("monitor: arm-control at %.1f Hz; lost reported %.1f s after SIGKILL\n", arm_seen["loop_rate_hz"].get<double>(), after_s);
}
}  // namespace
