// phri run with the platform: phri-sim, phri-arm-control, phri-base-control and phri-force-sensing
// on loopback play the left passage of Fig 6.11: the person's pull moves the hand only through the
// F/T sensor and force sensing, the platform only through the VES. No fault (no collision) and no
// deadline miss on either command stream but those a host stall explains, through the passage, the
// platform path close to the offline run's.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <thread>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

nlohmann::json liveRun(const std::string& out, std::string& log) {
  return phriRun(std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml", out, testDomain(11), log, std::chrono::seconds(120));
}

TEST(LiveMobile, PassageOnTheLeftOverDds) {
  const std::string out = testing::TempDir() + "phri_live_passage_left";
  std::string log;
  // As in LiveRun: a fault or a deadline miss the host's stalls explain is counted and printed but
  // is the host's; one they do not explain fails, unless a measured host stall spoiled the run:
  // then it runs once more, counted (live_metrics.hpp).
  int attempt = 0;
  const nlohmann::json m = runWithStallRetry(
      "LiveMobile.PassageOnTheLeftOverDds",
      [&] {
        nlohmann::json r = liveRun(out, log);
        if (!r.is_null())
          std::printf("attempt %d: faults %d, deadline misses arm %d cmd_vel %d (not from host stalls: faults %d, misses "
                      "arm %d cmd_vel %d), platform x %.0f mm, clearance %.0f mm, path deviation %.1f mm\n",
                      ++attempt, r["faults"].get<int>(), r["deadline_misses"]["phri/arm/joint_velocity_command"].get<int>(),
                      r["deadline_misses"]["cmd_vel"].get<int>(), faultsNotFromHostStalls(r),
                      missesNotFromHostStalls(r, "phri/arm/joint_velocity_command"), missesNotFromHostStalls(r, "cmd_vel"),
                      r["max_platform_x_mm"].get<double>(), r["min_platform_clearance_mm"].get<double>(),
                      r["platform_path_deviation_from_offline_mm"].get<double>());
        return r;
      },
      passageClean);
  ASSERT_FALSE(m.is_null()) << log;
  expectPassageMetrics(m, log);
  for (const char* file : {"/scenario.yaml", "/base_control.yaml", "/force_sensing.yaml", "/recording/ground_truth.csv",
                           "/recording/faults.csv", "/top_view.png", "/offline/metrics.json"})
    EXPECT_TRUE(std::ifstream(out + file).good()) << file;
}
}  // namespace

namespace {
using namespace phri::testing;


// One live passage with `process` stopped for 0.5 s at 10 s (SIGSTOP, then SIGCONT): its metrics
// (null: the run failed or the process was never stopped), and the log in `log`.
nlohmann::json stalledRun(const char* process, const std::string& out, int domain, std::string& log) {
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml", "--out",
                    out, "--duration", "16", "--domain", std::to_string(testDomain(domain))});
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  bool stopped = false;
  while (auto line = run.readLine(std::chrono::seconds(120))) {
    log += *line + "\n";
    if (!pid) pid = findProcess(process, out);
    if (!stopped && pid && std::chrono::steady_clock::now() - start > std::chrono::seconds(10)) {
      kill(pid, SIGSTOP);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      kill(pid, SIGCONT);
      stopped = true;
    }
  }
  auto st = run.wait(std::chrono::seconds(30));
  if (!(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) || !stopped) return nlohmann::json();
  std::ifstream f(out + "/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(f);
  std::printf("faults by kind: %s\n", m["faults_by_kind"].dump().c_str());
  printHostStalls(m);
  return m;
}

void printLines(const std::string& log, const std::string& prefix) {
  for (std::size_t i = 0, j; (j = log.find('\n', i)) != std::string::npos; i = j + 1)
    if (log.compare(i, prefix.size(), prefix) == 0) std::printf("%s\n", log.substr(i, j - i).c_str());
}

// phri-base-control stopped for 0.5 s mid-run (SIGSTOP, then SIGCONT): the simulated drives brake on
// their command deadline (one platform fault), and the VES resumes from the platform's braking, not
// from its last command: no wheel fault follows (before: 9-11 wheel-acceleration faults every run).
// A soak (`make soak-base-stall`, 20 runs), not in ctest: 20 of 20 clean since the VES resumes only
// from odometry written within 3 periods (before: 19 of 20, the twentieth resuming from a pose
// queued while the process stood; docs/architecture.md).
TEST(LiveSoak, BaseControlStalledHalfASecondResumesWithoutAWheelFault) {
  std::string log;
  const auto m = stalledRun("phri-base-control", testing::TempDir() + "phri_live_base_stall", 12, log);
  ASSERT_FALSE(m.is_null()) << "the run failed or the process was not stopped\n" << log;
  printLines(log, "[base_control]");
  const auto kinds = m["faults_by_kind"];
  EXPECT_EQ(kinds.value("wheel_acceleration", 0), 0) << log;
  EXPECT_EQ(kinds.value("wheel_velocity", 0), 0) << log;
  EXPECT_EQ(kinds.value("platform_collision", 0), 0) << log;
  EXPECT_NE(log.find("the drives braked; resuming from"), std::string::npos) << log;
}

// The same for phri-arm-control: the simulated joints brake on the arm command's deadline (one
// command_deadline fault), and the arm controller resumes from their braking: no joint
// acceleration, velocity or position fault follows (`make soak-arm-stall`, 20 runs).
TEST(LiveSoak, ArmControlStalledHalfASecondResumesWithoutAJointFault) {
  std::string log;
  const auto m = stalledRun("phri-arm-control", testing::TempDir() + "phri_live_arm_stall", 17, log);
  ASSERT_FALSE(m.is_null()) << "the run failed or the process was not stopped\n" << log;
  printLines(log, "[arm_control]");
  const auto kinds = m["faults_by_kind"];
  EXPECT_EQ(kinds.value("joint_acceleration", 0), 0) << log;
  EXPECT_EQ(kinds.value("joint_velocity", 0), 0) << log;
  EXPECT_EQ(kinds.value("joint_position", 0), 0) << log;
  EXPECT_GE(kinds.value("command_deadline", 0), 1) << log;  // the stop itself: the joints braked
  EXPECT_LE(faultsNotFromHostStalls(m), 1) << log;           // and nothing else but what a host stall explains
}
}  // namespace
