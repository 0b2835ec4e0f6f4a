// phri run: phri-sim and phri-arm-control on loopback play the ellipse-with-obstacle scenario for
// one period: no faults and no deadline misses on the command topic but those a host stall explains,
// the hand path within 2 mm of the offline run's (the live controller counts the time that really
// passed, so a skipped tick does not shift the rest of the path).
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include <optional>

#include <fstream>
#include <sys/wait.h>

namespace {
using namespace phri::testing;

// One live run; the metrics it wrote.
nlohmann::json liveRun(const std::string& out, std::string& log) {
  return phriRun(std::string(PHRI_SOURCE_DIR) + "/config/scenarios/arm_fig4_8_ellipse_avoid.yaml", out, testDomain(7), log);
}

TEST(LiveRun, EllipseWithObstacleMatchesTheOfflineRun) {
  const std::string out = testing::TempDir() + "phri_live_fig4_8";
  std::string log;
  // This machine is a shared 2-core VM without a real-time kernel: now and then the whole VM stalls
  // for tens of ms, a command misses its 30 ms deadline, the simulated drives brake (a recorded
  // fault) and the controller resumes. The run says which faults and misses came with such a host
  // stall; those are printed and are the host's. One it does not explain fails the test, unless
  // the run was measurably spoiled by a host stall: then it is run once more (live_metrics.hpp).
  const std::string topic = "phri/arm/joint_velocity_command";
  int attempt = 0;
  const nlohmann::json m = runWithStallRetry(
      "LiveRun.EllipseWithObstacleMatchesTheOfflineRun",
      [&] {
        nlohmann::json r = liveRun(out, log);
        if (!r.is_null())
          std::printf("attempt %d: faults %d, command deadline misses %d (not from host stalls: %d and %d), hand path "
                      "deviation %.3f mm, clearance %.1f mm\n",
                      ++attempt, r["faults"].get<int>(), r["deadline_misses"][topic].get<int>(), faultsNotFromHostStalls(r),
                      missesNotFromHostStalls(r, topic), r["hand_path_deviation_from_offline_mm"].get<double>(),
                      r["min_obstacle_clearance_mm"].get<double>());
        return r;
      },
      [&](const nlohmann::json& r) { return missesNotFromHostStalls(r, topic) == 0 && faultsNotFromHostStalls(r) == 0; });
  ASSERT_FALSE(m.is_null()) << log;
  EXPECT_EQ(missesNotFromHostStalls(m, topic), 0) << log;
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  // 0.1-0.5 mm without a stall; a host stall brakes the drives and leaves up to about 1.2 mm.
  EXPECT_LE(m["hand_path_deviation_from_offline_mm"].get<double>(), 2.0);
  EXPECT_LE(m["hand_end_gap_from_offline_mm"].get<double>(), 10.0);  // it did not stop short (1.5 mm measured)
  EXPECT_GT(m["min_obstacle_clearance_mm"].get<double>(), 0.0);
  // 31.4 s at 100 Hz, less what the host's stalls took: a frozen VM runs no simulator tick, and the
  // simulator skips the ticks it missed (measured: 37 stalls in one run left 2978 samples).
  const double stalled_s = m["host_stalls"]["total_ms"].get<double>() / 1000;
  EXPECT_GT(m["samples"]["joint_states"].get<int>(), 0.95 * 100 * (m["duration_s"].get<double>() - stalled_s));
  // Where the time went: every component's loop and CPU, the simulator's sensor -> command chain
  // (one latency per command computed from a joint state, between the 100 Hz periods' bounds).
  const auto& timing = m["timing"];
  printf("  chain p50 %.0f us, p99 %.0f us; CPU of all components %.3f s per s\n",
         timing["chain"]["joint_states->phri/arm/joint_velocity_command"]["p50_us"].get<double>(),
         timing["chain"]["joint_states->phri/arm/joint_velocity_command"]["p99_us"].get<double>(),
         timing["cpu_per_s_total"].get<double>());
  for (const char* c : {"sim", "arm-control"}) {
    ASSERT_TRUE(timing["components"].contains(c)) << timing.dump();
    EXPECT_GT(timing["components"][c]["cpu_s"].get<double>(), 0.0) << c;
    EXPECT_GT(timing["components"][c]["lateness"]["count"].get<double>(), 0.0) << c;
  }
  const auto& chain = timing["chain"]["joint_states->phri/arm/joint_velocity_command"];
  EXPECT_GT(chain["count"].get<double>(), 0.9 * m["samples"][topic].get<double>());
  EXPECT_GT(chain["p50_us"].get<double>(), 10.0);
  EXPECT_LT(chain["p50_us"].get<double>(), 20000.0);  // two periods
  EXPECT_GT(timing["components"]["arm-control"]["topics"]["joint_states"]["count"].get<double>(), 0.0);
  for (const char* file : {"/scenario.yaml", "/arm_control.yaml", "/recording/joint_states.csv",
                           "/recording/ground_truth.csv", "/recording/faults.csv", "/joint_velocities.png",
                           "/offline/metrics.json", "/recording/latency.csv", "/latency.png"})
    EXPECT_TRUE(std::ifstream(out + file).good()) << file;
}
// Ctrl-C mid-run: the controller stops first (its safe stop), phri-sim a second later, so the
// recording shows the arm at rest; exit code 130 and metrics.json says the run was interrupted.
TEST(LiveRun, AnInterruptedRunIsMarkedAndRecordsTheArmAtRest) {
  const std::string out = testing::TempDir() + "phri_live_interrupted";
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/arm_fig4_8_ellipse_avoid.yaml",
                    "--out", out, "--domain", std::to_string(testDomain(22)), "--log-level", "info"});
  std::string log;
  bool started = false, sent = false;
  while (!started) {
    auto line = run.readLine(std::chrono::seconds(60));
    if (!line) break;
    log += *line + "\n";
    started = line->find("scenario clock starts") != std::string::npos;
  }
  if (started) {
    std::this_thread::sleep_for(std::chrono::seconds(3));  // mid-ellipse
    run.signal(SIGINT);
    sent = true;
  }
  while (auto line = run.readLine(std::chrono::seconds(60))) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  ASSERT_TRUE(sent) << log;
  ASSERT_TRUE(st && WIFEXITED(*st)) << log;
  EXPECT_EQ(WEXITSTATUS(*st), 130) << log;
  std::ifstream f(out + "/metrics.json");
  ASSERT_TRUE(f.good()) << log;
  const nlohmann::json m = nlohmann::json::parse(f);
  EXPECT_EQ(m["outcome"], "interrupted");
  EXPECT_EQ(m["launch_exit_code"], 130);
  // The last recorded joint state: the arm at rest (the drives braked on their command deadline).
  std::ifstream csv(out + "/recording/joint_states.csv");
  std::string row, last;
  while (std::getline(csv, row)) last = row;
  std::vector<double> v;
  for (std::size_t i = 0, j; i < last.size(); i = j + 1) {
    j = last.find(',', i);
    if (j == std::string::npos) j = last.size();
    v.push_back(std::stod(last.substr(i, j - i)));
  }
  ASSERT_EQ(v.size(), 15u) << last;
  for (int k = 8; k < 15; ++k) EXPECT_NEAR(v[static_cast<std::size_t>(k)], 0.0, 1e-6) << "joint " << k - 7 << ": " << last;
  EXPECT_NE(log.find("at rest at t ="), std::string::npos) << log;
}

}  // namespace
