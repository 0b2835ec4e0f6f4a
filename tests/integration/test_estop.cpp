// The latched emergency stop, live: the mobile system (live_estop_walk: phri-sim, arm, base, force
// sensing, supervisor, speech) with `phri estop` raised at seeded random moments. Each trial must
// show every actuator at rest within its command deadline plus braking at its limits, nothing moving
// until the reset, and the arm still holding after the reset until a task is started again
// (`phri task start guided_walk`). EstopSmoke (one run, 3 trials) is in ctest; EstopCampaign (5
// runs x 10 trials = 50) is `make estop-campaign`.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using Clock = std::chrono::steady_clock;

// Deadline plus braking from the fastest the drives go at their slowest deceleration (the fault
// matrix's bounds): arm 3 periods at 100 Hz + 0.91 rad/s at 2.876 rad/s^2 + the simulator's tick
// and sampling (10 ms); platform 2 periods at 50 Hz + 8 rad/s at 12 rad/s^2 wheel + 10 ms.
constexpr double kArmRestBound_s = 0.03 + 0.91 / 2.876 + 0.01;
constexpr double kPlatformRestBound_s = 0.04 + 8.0 / 12.0 + 0.01;

std::vector<std::vector<double>> readCsv(const std::string& file) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(cell.empty() ? NAN : std::atof(cell.c_str()));
    rows.push_back(std::move(r));
  }
  return rows;
}

int runCli(const std::vector<std::string>& args, std::string& log) {
  std::vector<std::string> argv{PHRI_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.insert(argv.end(), {"--profile", "phri_loopback"});  // the run's profile
  ChildProcess p(argv);
  while (auto line = p.readLine(std::chrono::seconds(20))) log += "  | " + *line + "\n";
  auto st = p.wait(std::chrono::seconds(10));
  return st && WIFEXITED(*st) ? WEXITSTATUS(*st) : -1;
}

struct RunStats {
  int trials = 0, moving_at_raise = 0, failures = 0;
  double max_arm_rest_s = 0, max_platform_rest_s = 0;
  double max_spread_s = 0;  // between the arm's and the platform's latch
};

void runEstops(int domain_offset, unsigned seed, int trials, RunStats& stats) {
  const std::string out = testing::TempDir() + "phri_estop_" + std::to_string(seed);
  const std::string domain = std::to_string(testDomain(domain_offset));
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_estop_walk.yaml", "--out", out,
                    "--duration", std::to_string(10 + 30 * trials), "--domain", domain, "--log-level", "info"});
  std::string log;
  const bool started = waitForLine(run, "scenario clock starts", log);
  ASSERT_TRUE(started) << log;
  // Drain the run's output meanwhile (the sim's latch lines are parsed afterwards).
  std::atomic<bool> done{false};
  std::mutex log_mutex;
  std::thread drain([&] {
    while (!done) {
      if (auto line = run.readLine(std::chrono::milliseconds(100))) {
        std::lock_guard<std::mutex> lock(log_mutex);
        log += *line + "\n";
      }
    }
  });
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> gap(0.8, 2.5);
  std::string cli_log;
  for (int k = 0; k < trials; ++k) {
    std::this_thread::sleep_for(std::chrono::duration<double>(gap(rng)));
    EXPECT_EQ(runCli({"estop", "--domain", domain, "--reason", "trial " + std::to_string(k), "--wait", "0"}, cli_log), 0) << cli_log;
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // at rest, and held
    EXPECT_EQ(runCli({"estop", "--reset", "--domain", domain, "--reason", "trial " + std::to_string(k), "--wait", "0"}, cli_log), 0)
        << cli_log;
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // after the reset the arm holds ...
    // ... until a task is started: the supervisor requests hand-velocity mode again.
    EXPECT_EQ(runCli({"task", "start", "guided_walk", "--domain", domain, "--wait", "10"}, cli_log), 0) << cli_log;
  }
  run.signal(SIGINT);
  auto st = run.wait(std::chrono::seconds(60));
  done = true;
  drain.join();
  EXPECT_TRUE(st && WIFEXITED(*st)) << log;
  // Each component latches and resets when its own reader gets the event: the short-lived
  // `phri estop` sends at its first matched reader and the others follow as they match (on a
  // loaded host up to a second apart). So each actuator is judged from its own component's latch
  // to its own reset (their log lines, mapped to scenario time through the simulator's clock).
  const std::regex sim_line(R"(^\[sim\] (\d\d):(\d\d):([0-9.]+) .*emergency stop (latched|released) at t = ([0-9.]+) s)");
  const std::regex comp_line(
      R"(^\[(arm_control|base_control)\] (\d\d):(\d\d):([0-9.]+) .*emergency stop (latched by|reset by))");
  const auto wall = [](const std::smatch& m, int i) {
    return 3600 * std::stod(m[i]) + 60 * std::stod(m[i + 1]) + std::stod(m[i + 2]);
  };
  double offset = NAN;  // scenario time - wall time of day
  std::vector<double> arm_latch, arm_reset, base_latch, base_reset;
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, comp_line)) {
      const bool arm = m[1] == "arm_control", latch = m[5] == "latched by";
      (arm ? (latch ? arm_latch : arm_reset) : (latch ? base_latch : base_reset)).push_back(wall(m, 2));
    } else if (std::regex_search(line, m, sim_line)) {
      offset = std::stod(m[5]) - wall(m, 1);
    }
  }
  ASSERT_TRUE(std::isfinite(offset)) << log;
  for (auto* v : {&arm_latch, &arm_reset, &base_latch, &base_reset}) {
    ASSERT_EQ(static_cast<int>(v->size()), trials) << log << cli_log;
    for (double& w : *v) w += offset;
  }
  const auto js = readCsv(out + "/recording/joint_states.csv");     // t, q1..7, qdot1..7
  const auto gt = readCsv(out + "/recording/ground_truth.csv");     // t, x, y, yaw, ...
  ASSERT_FALSE(js.empty());
  ASSERT_FALSE(gt.empty());
  for (std::size_t k = 0; k < static_cast<std::size_t>(trials); ++k) {
    ++stats.trials;
    // Moving at the raise (the person leads): any joint faster than 0.01 rad/s or the platform.
    bool moving = false, moved_after_rest = false;
    double arm_rest = NAN, platform_rest = NAN;
    const double a0 = arm_latch[k], a1 = arm_reset[k], b0 = base_latch[k], b1 = base_reset[k];
    for (const auto& r : js) {
      if (r.size() < 15 || r[0] < a0 - 0.1 || r[0] > a1) continue;
      double vmax = 0;
      for (int i = 8; i < 15; ++i) vmax = std::max(vmax, std::abs(r[static_cast<std::size_t>(i)]));
      if (r[0] <= a0) moving |= vmax > 0.01;
      else if (vmax == 0 && std::isnan(arm_rest)) arm_rest = r[0] - a0;
      else if (vmax > 0 && !std::isnan(arm_rest)) moved_after_rest = true;
    }
    for (std::size_t i = 1; i < gt.size(); ++i) {
      const auto &a = gt[i - 1], &b = gt[i];
      if (b[0] < b0 - 0.1 || b[0] > b1) continue;
      const double step = std::hypot(b[1] - a[1], b[2] - a[2]) + 500 * std::abs(b[3] - a[3]);  // yaw at a 0.5 m lever
      if (b[0] <= b0) moving |= step > 0.05;
      else if (step == 0 && std::isnan(platform_rest)) platform_rest = b[0] - b0;
      else if (step > 0 && !std::isnan(platform_rest)) moved_after_rest = true;
    }
    stats.moving_at_raise += moving;
    const bool ok = std::isfinite(arm_rest) && arm_rest <= kArmRestBound_s && std::isfinite(platform_rest) &&
                    platform_rest <= kPlatformRestBound_s && !moved_after_rest;
    stats.failures += !ok;
    if (std::isfinite(arm_rest)) stats.max_arm_rest_s = std::max(stats.max_arm_rest_s, arm_rest);
    if (std::isfinite(platform_rest)) stats.max_platform_rest_s = std::max(stats.max_platform_rest_s, platform_rest);
    stats.max_spread_s = std::max(stats.max_spread_s, std::abs(a0 - b0));
    std::printf("estop seed %u trial %zu: arm latched at t = %.3f s, platform at %.3f s (%s); arm at rest after %.3f s, "
                "platform after %.3f s; reset at %.3f / %.3f s%s\n", seed, k, a0, b0, moving ? "moving" : "at rest already",
                arm_rest, platform_rest, a1, b1, moved_after_rest ? ", MOVED while latched" : "");
    EXPECT_TRUE(ok) << "trial " << k;
  }
  // Nothing restarted by itself: the arm's "holding until a mode is requested" after each reset.
  std::size_t holds = 0;
  for (std::size_t p = log.find("emergency stop reset: holding until a mode is requested"); p != std::string::npos;
       p = log.find("emergency stop reset: holding until a mode is requested", p + 1))
    ++holds;
  EXPECT_EQ(static_cast<int>(holds), trials) << log;
}

void report(const RunStats& s) {
  std::printf("ESTOP %d trial(s), %d with the robot moving at the raise, %d failed; max at rest after the latch: arm "
              "%.3f s (bound %.3f s), platform %.3f s (bound %.3f s); arm and platform latched at most %.3f s apart\n",
              s.trials, s.moving_at_raise, s.failures, s.max_arm_rest_s, kArmRestBound_s, s.max_platform_rest_s,
              kPlatformRestBound_s, s.max_spread_s);
}

}  // namespace

TEST(EstopSmoke, ThreeStopsAtRandomMomentsOfAWalk) {
  RunStats s;
  runEstops(70, 17, 3, s);
  report(s);
  EXPECT_EQ(s.trials, 3);
  EXPECT_GE(s.moving_at_raise, 2);  // the stops do catch the robot moving
}

TEST(EstopCampaign, FiftyStopsAtRandomMoments) {
  RunStats s;
  for (unsigned seed = 1; seed <= 5 && !HasFatalFailure(); ++seed) runEstops(70 + static_cast<int>(seed), 100 + seed, 10, s);
  report(s);
  EXPECT_EQ(s.trials, 50);
  EXPECT_EQ(s.failures, 0);
}

// The gripper too: an emergency stop while the hand carries the grasped object (live
// track_grasp_drop). The arm at rest within its bound and still until the end, the fingers halted
// holding the object (never released), the task aborted, nothing resumed after the reset.
TEST(EstopSmoke, AStopWhileCarryingHaltsTheArmAndTheHandHoldingTheObject) {
  const std::string out = testing::TempDir() + "phri_estop_grasp";
  const std::string domain = std::to_string(testDomain(76));
  ChildProcess run({PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_track_grasp_drop.yaml", "--out", out,
                    "--domain", domain, "--log-level", "info"});
  std::string log, cli_log;
  ASSERT_TRUE(waitForLine(run, "the hand grasped the object", log)) << log;
  std::this_thread::sleep_for(std::chrono::milliseconds(400));  // lifting: the arm moves
  EXPECT_EQ(runCli({"estop", "--domain", domain, "--reason", "carrying", "--wait", "0"}, cli_log), 0) << cli_log;
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(runCli({"estop", "--reset", "--domain", domain, "--reason", "carrying", "--wait", "0"}, cli_log), 0) << cli_log;
  while (auto line = run.readLine(std::chrono::seconds(60))) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  // The arm's latch in scenario time, through the fingers' latch line (it has both clocks).
  const std::regex sim_line(R"(^\[sim\] (\d\d):(\d\d):([0-9.]+) .*emergency stop latched at t = ([0-9.]+) s: the fingers halt)");
  const std::regex arm_line(R"(^\[arm_control\] (\d\d):(\d\d):([0-9.]+) .*emergency stop latched by)");
  const auto wall = [](const std::smatch& m) { return 3600 * std::stod(m[1]) + 60 * std::stod(m[2]) + std::stod(m[3]); };
  double offset = NAN, arm_latch_wall = NAN;
  std::istringstream lines(log);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, sim_line)) offset = std::stod(m[4]) - wall(m);
    else if (std::regex_search(line, m, arm_line)) arm_latch_wall = wall(m);
  }
  ASSERT_TRUE(std::isfinite(offset) && std::isfinite(arm_latch_wall)) << log;
  const double a0 = arm_latch_wall + offset;
  double arm_rest = NAN;
  bool moving = false, moved_after_rest = false;
  for (const auto& r : readCsv(out + "/recording/joint_states.csv")) {
    if (r.size() < 15 || r[0] < a0 - 0.1) continue;
    double vmax = 0;
    for (int i = 8; i < 15; ++i) vmax = std::max(vmax, std::abs(r[static_cast<std::size_t>(i)]));
    if (r[0] <= a0) moving |= vmax > 0.01;
    else if (vmax == 0 && std::isnan(arm_rest)) arm_rest = r[0] - a0;
    else if (vmax > 0 && !std::isnan(arm_rest)) moved_after_rest = true;  // to the end: nothing resumes
  }
  EXPECT_TRUE(moving) << "the stop did not catch the arm moving";
  EXPECT_LE(arm_rest, kArmRestBound_s);
  EXPECT_FALSE(moved_after_rest);
  std::ifstream mf(out + "/metrics.json");
  const auto m = nlohmann::json::parse(mf);
  EXPECT_EQ(m["task_state"], "failed");
  EXPECT_EQ(m["task_detail"], "aborted by the emergency stop");
  EXPECT_TRUE(m["object_grasped_s"].is_number());
  EXPECT_TRUE(m["object_released_s"].is_null()) << "the hand let the object go";
  EXPECT_NE(log.find("emergency stop released at t = "), std::string::npos);
  std::printf("estop while carrying: arm latched at t = %.3f s, at rest after %.3f s (bound %.3f s); the object still held\n", a0,
              arm_rest, kArmRestBound_s);
}
