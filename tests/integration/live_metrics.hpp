// What a live run's metrics.json says about the software, with the host set apart: a fault or a
// deadline miss that came with a host stall (the simulator and the recorder were frozen through
// most of the silence, see phri/core/host_stall.hpp) is counted and printed, never required to be
// zero, since on a shared VM without a real-time kernel it is the host's.
#pragma once

#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

namespace phri::testing {

// A command that runs phri run into OUT (argv: the whole command line): its output into `log`, the
// metrics it wrote (null when it failed or wrote none).
inline nlohmann::json phriRunCommand(const std::vector<std::string>& argv, const std::string& out, std::string& log,
                                     std::chrono::seconds line_timeout = std::chrono::seconds(90)) {
  ChildProcess run(argv);
  log.clear();
  while (auto line = run.readLine(line_timeout)) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  if (!(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0)) return nullptr;
  std::ifstream f(out + "/metrics.json");
  return f.good() ? nlohmann::json::parse(f) : nlohmann::json(nullptr);
}

// `phri run SCENARIO --out OUT --domain D`.
inline nlohmann::json phriRun(const std::string& scenario_file, const std::string& out, int domain, std::string& log,
                              std::chrono::seconds line_timeout = std::chrono::seconds(90)) {
  return phriRunCommand({PHRI_BIN, "run", scenario_file, "--out", out, "--domain", std::to_string(domain)}, out, log,
                        line_timeout);
}

inline int faultsNotFromHostStalls(const nlohmann::json& m) {
  return m["faults"].get<int>() - m["faults_during_host_stalls"].get<int>();
}

inline int missesNotFromHostStalls(const nlohmann::json& m, const std::string& topic) {
  return m["deadline_misses"][topic].get<int>() - m["deadline_misses_during_host_stalls"][topic].get<int>();
}

inline void printHostStalls(const nlohmann::json& m) {
  std::printf("  host stalls %d (longest %.0f ms); with a stall: %d fault(s), misses %s\n",
              m["host_stalls"]["count"].get<int>(), m["host_stalls"]["longest_ms"].get<double>(),
              m["faults_during_host_stalls"].get<int>(), m["deadline_misses_during_host_stalls"].dump().c_str());
}

// The retry rule: a live run is repeated at most once, and only when the host measurably stalled
// during it (a stall watch saw the whole process frozen for >= 10 ms, half the platform's 20 ms of slack):
// a stall brakes the drives, and what follows (late joint states, a stale controller) is the
// host's too but cannot be told apart sample by sample. A run with an unexplained fault and no
// such stall fails at once. Every retry is printed and appended to the build tree's
// test-retries.log, which `make test` prints at the end.
inline bool spoiledByHostStall(const nlohmann::json& m) {
  return m["host_stalls"]["count"].get<int>() > 0 && m["host_stalls"]["longest_ms"].get<double>() >= 10.0;
}

inline void recordRetry(const std::string& test, const std::string& why) {
  std::printf("RETRY %s: %s\n", test.c_str(), why.c_str());
  std::ofstream(PHRI_RETRY_LOG, std::ios::app) << test << ": " << why << "\n";
}

inline std::string hostStallSummary(const nlohmann::json& m) {
  return std::to_string(m["host_stalls"]["count"].get<int>()) + " host stall(s), longest " +
         std::to_string(static_cast<int>(m["host_stalls"]["longest_ms"].get<double>())) + " ms";
}

// The retry rule for one live run: `run` once more only when `clean` fails for the first run and
// the host measurably stalled during it (counted by recordRetry). The last run's metrics (null
// when a run failed).
inline nlohmann::json runWithStallRetry(const std::string& test, const std::function<nlohmann::json()>& run,
                                        const std::function<bool(const nlohmann::json&)>& clean) {
  nlohmann::json m;
  for (int attempt = 1; attempt <= 2; ++attempt) {
    m = run();
    if (m.is_null()) return m;
    printHostStalls(m);
    if (clean(m) || attempt == 2 || !spoiledByHostStall(m)) break;
    recordRetry(test, hostStallSummary(m));
  }
  return m;
}

// phriRun under the retry rule, clean meaning no fault that no host stall explains.
inline nlohmann::json phriRunWithStallRetry(const std::string& test, const std::string& scenario_file, const std::string& out,
                                            int domain, std::string& log) {
  return runWithStallRetry(
      test, [&] { return phriRun(scenario_file, out, domain, log); },
      [](const nlohmann::json& m) { return faultsNotFromHostStalls(m) == 0; });
}

// The live passage (live_passage_left): clean under the retry rule means no fault and no deadline
// miss of the arm's or the platform's command stream that no host stall explains.
inline bool passageClean(const nlohmann::json& r) {
  return missesNotFromHostStalls(r, "phri/arm/joint_velocity_command") == 0 && missesNotFromHostStalls(r, "cmd_vel") == 0 &&
         faultsNotFromHostStalls(r) == 0;
}

// One line per live passage attempt: what it measured, for the log.
inline void printPassage(const char* through, const nlohmann::json& r) {
  std::printf("%s: faults %d %s, deadline misses arm %d cmd_vel %d, platform x %.0f mm, clearance %.0f mm (offline %.0f), "
              "path deviation %.1f mm\n",
              through, r["faults"].get<int>(), r["faults_by_kind"].dump().c_str(),
              r["deadline_misses"]["phri/arm/joint_velocity_command"].get<int>(), r["deadline_misses"]["cmd_vel"].get<int>(),
              r["max_platform_x_mm"].get<double>(), r["min_platform_clearance_mm"].get<double>(),
              r["offline"]["min_platform_clearance_mm"].get<double>(), r["platform_path_deviation_from_offline_mm"].get<double>());
}

// What every live passage must show, whatever carries its topics: clean, no collision, through
// the passage (the wall is at 2300 mm), clear of the obstacles, on the offline run's path to its end.
inline void expectPassageMetrics(const nlohmann::json& m, const std::string& log) {
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0);
  EXPECT_EQ(missesNotFromHostStalls(m, "phri/arm/joint_velocity_command"), 0) << log;
  EXPECT_EQ(missesNotFromHostStalls(m, "cmd_vel"), 0) << log;
  EXPECT_GT(m["max_platform_x_mm"].get<double>(), 3000.0);
  EXPECT_GT(m["min_platform_clearance_mm"].get<double>(), 20.0);
  EXPECT_LT(m["platform_path_deviation_from_offline_mm"].get<double>(), 100.0);
  EXPECT_LT(m["platform_end_gap_from_offline_mm"].get<double>(), 100.0);  // it did not stop short (3.7 mm measured)
}

// What every live track-grasp-drop run must show, whatever carries the hand: the task succeeded,
// the hand closed within its tolerance, the object ended at the goal, no fault.
inline void expectGraspTask(const nlohmann::json& m, const std::string& log) {
  ASSERT_TRUE(m["task_state"].is_string()) << log;
  EXPECT_EQ(m["task_state"].get<std::string>(), "succeeded") << m["task_detail"] << "\n" << log;
  ASSERT_TRUE(m["object_grasp_error_mm"].is_number()) << log;
  EXPECT_LE(m["object_grasp_error_mm"].get<double>(), 20.0);  // the task's tolerance_mm
  ASSERT_TRUE(m["object_final_to_goal_mm"].is_number());
  EXPECT_LE(m["object_final_to_goal_mm"].get<double>(), 30.0);
  EXPECT_TRUE(m["object_released_s"].is_number());
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
}

}  // namespace phri::testing
