// The kill/stall matrix: the mobile system (live_passage_left, 16 s) with one component disrupted
// 10 s in: {phri-sim, phri-arm-control, phri-base-control, phri-force-sensing} x {SIGKILL, SIGSTOP
// 0.5 s then SIGCONT} x {under the launcher (a failure stops all), started alone (--keep-going: the
// others run on, as systemd starts them, so only their own supervision acts)}. Each run must show:
//   - no fault before the disruption, none after it but one command deadline per command stream
//     (host-stall-flagged ones are counted apart, live_metrics.hpp);
//   - every actuator whose commands stopped at rest within its deadline plus braking;
//   - the platform still within 1 s of the death of the arm controller or of force sensing (the arm
//     then holds and says it does not follow; status timeout 0.3 s plus
//     braking), and not moving from then on;
//   - the arm holding its hand when a producer it depends on dies (no joint limit reached).
// FaultMatrix (all 16 cells, 3 runs each) runs outside ctest: `make fault-matrix`; FaultMatrixSmoke
// (4 cells, 1 run) is in ctest.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using Clock = std::chrono::steady_clock;

struct Cell {
  std::string component;  // launcher name: sim, arm_control, base_control, force_sensing
  int signal = SIGKILL;   // SIGKILL, or SIGSTOP (0.5 s, then SIGCONT)
  bool alone = false;
  int domain_offset = 0;
};

std::string executableOf(const std::string& component) {
  if (component == "sim") return "phri-sim";
  std::string e = "phri-" + component;
  std::replace(e.begin(), e.end(), '_', '-');
  return e;
}

std::string cellName(const Cell& c) {
  return c.component + (c.signal == SIGKILL ? "_kill_" : "_stop_") + (c.alone ? "alone" : "launcher");
}

struct Outcome {
  double arm_rest_s = -1, platform_rest_s = -1;  // after the last command; -1: no such line
  double platform_travel_after_arm_death_mm = 0;
  int faults_before = 0, faults_after_other = 0, arm_deadline_faults = 0, platform_deadline_faults = 0;
  int host_stall_faults = 0;
  bool arm_held_for_producer = false;
  std::string log;
  nlohmann::json metrics;
};

// Reads lines until `until` or the end of the output.
void readUntil(ChildProcess& p, Clock::time_point until, std::string& log) {
  while (Clock::now() < until) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
    auto line = p.readLine(std::max(std::chrono::milliseconds(1), left));
    if (line) log += *line + "\n";
  }
}

std::vector<std::string> splitCsv(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (char ch : row) {
    if (ch == '"') quoted = !quoted;
    else if (ch == ',' && !quoted) out.push_back(cur), cur.clear();
    else cur += ch;
  }
  out.push_back(cur);
  return out;
}

Outcome runCell(const Cell& cell, int run_index) {
  Outcome o;
  const std::string out = testing::TempDir() + "phri_fault_" + cellName(cell) + "_" + std::to_string(run_index);
  std::vector<std::string> argv{PHRI_BIN, "run", std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml",
                                "--out", out, "--duration", "16", "--domain", std::to_string(testDomain(cell.domain_offset)),
                                "--log-level", "info"};
  if (cell.alone) argv.push_back("--keep-going");
  ChildProcess run(argv);
  std::string& log = o.log;
  const bool started = waitForLine(run, "scenario clock starts", log);
  EXPECT_TRUE(started) << log;
  if (!started) return o;
  const auto t0 = Clock::now();
  readUntil(run, t0 + std::chrono::seconds(10), log);
  const pid_t pid = findProcess(executableOf(cell.component), out);
  EXPECT_GT(pid, 0) << executableOf(cell.component) << " not found\n" << log;
  if (pid <= 0) return o;
  const double t_d = std::chrono::duration<double>(Clock::now() - t0).count();  // scenario time, about
  if (cell.signal == SIGKILL) {
    kill(pid, SIGKILL);
  } else {
    kill(pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    kill(pid, SIGCONT);
  }
  if (cell.alone && cell.signal == SIGKILL && cell.component == "sim") {
    // No robot left to end the run: the controllers must notice and stop commanding; then Ctrl-C.
    readUntil(run, Clock::now() + std::chrono::milliseconds(1500), log);
    run.signal(SIGINT);
  }
  while (auto line = run.readLine(std::chrono::seconds(60))) log += *line + "\n";
  auto st = run.wait(std::chrono::seconds(30));
  EXPECT_TRUE(st && WIFEXITED(*st)) << log;
  if (st && WIFEXITED(*st)) {
    // A component killed is a failure of the run (1), a stall is not (0).
    EXPECT_EQ(WEXITSTATUS(*st), cell.signal == SIGKILL ? 1 : 0) << log;
  }
  if (std::ifstream mf(out + "/metrics.json"); mf.good()) o.metrics = nlohmann::json::parse(mf, nullptr, false);
  // Faults (recording/faults.csv: t_s,kind,joint,value,limit,during_host_stall,detail).
  std::ifstream faults(out + "/recording/faults.csv");
  EXPECT_TRUE(faults.good()) << "no faults.csv\n" << log;
  std::string row;
  std::getline(faults, row);
  while (std::getline(faults, row)) {
    const auto f = splitCsv(row);
    if (f.size() < 7) continue;
    const double t = std::stod(f[0]);
    const bool stall = f[5] == "1";
    const std::string& detail = f[6];
    if (stall) {
      ++o.host_stall_faults;
      continue;
    }
    if (t < t_d - 0.05) {
      ++o.faults_before;
    } else if (detail.rfind("command_deadline:", 0) == 0) {
      (detail.find("platform") != std::string::npos ? o.platform_deadline_faults : o.arm_deadline_faults) += 1;
    } else {
      ++o.faults_after_other;
    }
    std::printf("  fault %s\n", row.c_str());
  }
  // At rest after the disruption: the simulator's lines.
  const std::regex rest(R"(\[sim\] .*?\] (platform )?at rest at t = ([0-9.]+) s, ([0-9.]+) s after the last command)");
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_search(line, m, rest) && std::stod(m[2]) >= t_d - 0.05) {
      double& slot = m[1].matched ? o.platform_rest_s : o.arm_rest_s;
      slot = std::max(slot, std::stod(m[3]));
    }
    if (line.rfind("[arm_control]", 0) == 0 && line.find("silent (") != std::string::npos &&
        line.find("holding the hand") != std::string::npos && line.find("nothing received yet") == std::string::npos)
      o.arm_held_for_producer = true;
  }
  // The platform after the death of the arm controller or of a producer the arm holds for (force
  // sensing): travel from 1 s after it to the end.
  if ((cell.component == "arm_control" || cell.component == "force_sensing") && cell.signal == SIGKILL) {
    std::ifstream gt(out + "/recording/ground_truth.csv");
    std::getline(gt, row);
    double px = NAN, py = NAN;
    while (std::getline(gt, row)) {
      const auto f = splitCsv(row);
      if (f.size() < 3 || std::stod(f[0]) < t_d + 1.0) continue;
      const double x = std::stod(f[1]), y = std::stod(f[2]);
      if (std::isfinite(px)) o.platform_travel_after_arm_death_mm += std::hypot(x - px, y - py);
      px = x, py = y;
    }
  }
  std::printf("%s run %d: disrupted at t = %.2f s; faults before %d, after: arm deadline %d, platform deadline %d, "
              "other %d, with a host stall %d; at rest after the last command: arm %.3f s, platform %.3f s; platform "
              "travel from 1 s after the arm controller's death %.1f mm; arm held for a producer: %s\n",
              cellName(cell).c_str(), run_index, t_d, o.faults_before, o.arm_deadline_faults, o.platform_deadline_faults,
              o.faults_after_other, o.host_stall_faults, o.arm_rest_s, o.platform_rest_s,
              o.platform_travel_after_arm_death_mm, o.arm_held_for_producer ? "yes" : "no");
  return o;
}

// Deadline (arm 3 periods of 10 ms, platform 2 of 20 ms) plus braking from the fastest the drives go at their slowest
// deceleration: arm 0.91 rad/s at 2.876 rad/s^2, platform wheels 8 rad/s at 12 rad/s^2 (+10 ms of
// the simulator's tick and logging).
constexpr double kArmRestBound_s = 0.03 + 0.91 / 2.876 + 0.01;
constexpr double kPlatformRestBound_s = 0.04 + 8.0 / 12.0 + 0.01;

// What a run got wrong ("" when nothing).
std::string violations(const Cell& cell, const Outcome& o) {
  std::ostringstream v;
  const bool kill = cell.signal == SIGKILL;
  if (o.faults_before != 0) v << o.faults_before << " fault(s) before the disruption; ";
  if (o.faults_after_other != 0) v << o.faults_after_other << " fault(s) other than a command deadline; ";
  if (o.arm_deadline_faults > 1) v << o.arm_deadline_faults << " arm command deadlines; ";
  if (o.platform_deadline_faults > 1) v << o.platform_deadline_faults << " platform command deadlines; ";
  // A stopped simulator's clock jumps by the stop when it resumes: its drives' time since their last
  // command then includes the 0.5 s it was frozen (and they brake in the next steps).
  const double frozen_s = cell.component == "sim" && cell.signal == SIGSTOP ? 0.5 : 0.0;
  if (o.arm_rest_s > kArmRestBound_s + frozen_s) v << "arm at rest " << o.arm_rest_s << " s after its last command; ";
  if (o.platform_rest_s > kPlatformRestBound_s + frozen_s)
    v << "platform at rest " << o.platform_rest_s << " s after its last command; ";
  if (cell.component == "arm_control" && kill && o.arm_rest_s < 0) v << "the arm never came to rest; ";
  if (cell.component == "base_control" && kill && o.platform_rest_s < 0) v << "the platform never came to rest; ";
  if (o.platform_travel_after_arm_death_mm >= 1.0)
    v << "the platform moved " << o.platform_travel_after_arm_death_mm << " mm without an arm controller that follows; ";
  if (cell.alone && kill && (cell.component == "base_control" || cell.component == "force_sensing") &&
      !o.arm_held_for_producer)
    v << "the arm did not hold its hand; ";
  if (cell.alone && kill && cell.component == "sim" && o.log.find("joint_states stale: not commanding") == std::string::npos)
    v << "the arm controller did not notice the simulator's death; ";
  return v.str();
}

// Each run must hold every rule. The project's retry rule (live_metrics.hpp): a run that broke one
// while the recorder measured a host stall of 10 ms or more is repeated once, counted and printed.
void checkCell(const Cell& cell, int runs) {
  double arm_rest = -1, platform_rest = -1, travel = 0;
  int retries = 0;
  for (int r = 1; r <= runs; ++r) {
    Outcome o = runCell(cell, r);
    if (::testing::Test::HasFatalFailure()) return;
    std::string bad = violations(cell, o);
    if (!bad.empty() && !o.metrics.is_discarded() && !o.metrics.is_null() && spoiledByHostStall(o.metrics)) {
      recordRetry("FaultMatrix " + cellName(cell) + " run " + std::to_string(r), bad + hostStallSummary(o.metrics));
      ++retries;
      o = runCell(cell, r);
      if (::testing::Test::HasFatalFailure()) return;
      bad = violations(cell, o);
    }
    EXPECT_EQ(bad, "") << cellName(cell) << " run " << r << "\n" << o.log;
    arm_rest = std::max(arm_rest, o.arm_rest_s), platform_rest = std::max(platform_rest, o.platform_rest_s);
    travel = std::max(travel, o.platform_travel_after_arm_death_mm);
  }
  std::printf("CELL %s: %d run(s), %d retried after a host stall; max at rest after the last command: arm %.3f s, "
              "platform %.3f s (-1: none stopped); max platform travel after the arm controller's death %.1f mm\n",
              cellName(cell).c_str(), runs, retries, arm_rest, platform_rest, travel);
}

std::vector<Cell> allCells() {
  std::vector<Cell> cells;
  int offset = 30;
  for (const char* c : {"sim", "arm_control", "base_control", "force_sensing"})
    for (int sig : {SIGKILL, SIGSTOP})
      for (bool alone : {false, true}) cells.push_back({c, sig, alone, offset++});
  return cells;
}

class FaultMatrix : public ::testing::TestWithParam<Cell> {};
TEST_P(FaultMatrix, EveryActuatorAtRestNoLimitExceeded) { checkCell(GetParam(), 3); }
INSTANTIATE_TEST_SUITE_P(All, FaultMatrix, ::testing::ValuesIn(allCells()),
                         [](const ::testing::TestParamInfo<Cell>& i) { return cellName(i.param); });

// In ctest: the cells that need the supervision between components (started alone, nobody stops
// the others) and one stall under the launcher.
TEST(FaultMatrixSmoke, BaseControlKilledAloneTheArmHoldsItsHand) { checkCell({"base_control", SIGKILL, true, 23}, 1); }
TEST(FaultMatrixSmoke, ArmControlKilledAloneThePlatformStops) { checkCell({"arm_control", SIGKILL, true, 24}, 1); }
// Found by the matrix: the arm held its hand for dead force sensing, but its status still said it
// followed, and the platform drove on at 86 mm/s (430 mm in the last 5 s).
TEST(FaultMatrixSmoke, ForceSensingKilledAloneThePlatformStops) { checkCell({"force_sensing", SIGKILL, true, 26}, 1); }
TEST(FaultMatrixSmoke, ForceSensingStalledUnderTheLauncher) { checkCell({"force_sensing", SIGSTOP, false, 25}, 1); }
}  // namespace
