// The system across hosts: the simulator, the arm computer (arm control, force sensing) and the base
// computer (base control) as three network namespaces on a bridge (netns_hosts.sh), the operator's
// phri run in a fourth, every sample on the wire (profile phri_hosts: UDPv4, multicast discovery,
// no shared memory). The left passage runs as on loopback; then the base host's link is cut for 1 s:
// each side detects it within its deadline, the platform brakes to rest within its bound, the arm
// holds the hand (no decoupling term from a silent base), and the chain resumes when the link is back,
// with no fault but the platform's command deadline.
#include "live_metrics.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <functional>
#include <optional>
#include <regex>
#include <thread>
#include <sys/wait.h>

namespace {
using namespace phri::testing;
using Clock = std::chrono::system_clock;

const std::string kHosts = std::string(PHRI_SOURCE_DIR) + "/tests/integration/netns_hosts.sh";
const std::string kPassage = std::string(PHRI_SOURCE_DIR) + "/config/scenarios/live_passage_left.yaml";

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// The four namespaces for one test, removed again however the test ends.
class Hosts {
 public:
  explicit Hosts(std::string prefix) : prefix_(std::move(prefix)) {
    sh(kHosts + " down " + prefix_ + " 2>/dev/null");
    ok_ = sh(kHosts + " up " + prefix_ + " sim arm base") == 0;
  }
  ~Hosts() { sh(kHosts + " down " + prefix_); }
  bool ok() const { return ok_; }
  std::string ns(const std::string& host) const { return prefix_ + "-" + host; }
  bool cut(const std::string& host) const { return sh(kHosts + " cut " + prefix_ + " " + host) == 0; }
  bool join(const std::string& host) const { return sh(kHosts + " join " + prefix_ + " " + host) == 0; }
  // phri run in the operator's namespace; `env`: variables for it and its components.
  std::vector<std::string> run(const std::string& out, int domain, double duration_s, const std::string& env = "") const {
    std::vector<std::string> argv{"/usr/sbin/ip", "netns", "exec", ns("op")};
    if (!env.empty()) argv.insert(argv.end(), {"/usr/bin/env", env});
    std::vector<std::string> rest{PHRI_BIN, "run", kPassage, "--out", out, "--domain", std::to_string(domain),
            "--duration", std::to_string(duration_s), "--log-level", "info", "--profile", "phri_hosts",
            "--netns", "sim=" + ns("sim"), "--netns", "arm_control=" + ns("arm"), "--netns", "force_sensing=" + ns("arm"),
            "--netns", "base_control=" + ns("base")};
    argv.insert(argv.end(), rest.begin(), rest.end());
    return argv;
  }

 private:
  std::string prefix_;
  bool ok_ = false;
};

// Seconds of the local day, of now and of a component's log stamp ("HH:MM:SS.mmm", spdlog's).
double secondsOfDay(Clock::time_point t) {
  const std::time_t tt = Clock::to_time_t(t);
  std::tm lt{};
  localtime_r(&tt, &lt);
  const double frac = std::chrono::duration<double>(t - Clock::from_time_t(tt)).count();
  return lt.tm_hour * 3600.0 + lt.tm_min * 60.0 + lt.tm_sec + frac;
}

// The stamp of the first line of `component` after `after_s` (seconds of the day) containing `needle`.
std::optional<double> stampOf(const std::string& log, const std::string& component, const std::string& needle,
                              double after_s, std::string* line_out = nullptr) {
  const std::regex re("^\\[" + component + "\\] ([0-9]{2}):([0-9]{2}):([0-9]{2}\\.[0-9]+) .*");
  std::size_t i = 0, j;
  while ((j = log.find('\n', i)) != std::string::npos) {
    const std::string line = log.substr(i, j - i);
    i = j + 1;
    std::smatch m;
    if (line.find(needle) == std::string::npos || !std::regex_match(line, m, re)) continue;
    const double s = std::stoi(m[1]) * 3600.0 + std::stoi(m[2]) * 60.0 + std::stod(m[3]);
    if (s + 1e-3 < after_s) continue;
    if (line_out) *line_out = line;
    return s;
  }
  return std::nullopt;
}

nlohmann::json metricsOf(const std::string& out) {
  std::ifstream f(out + "/metrics.json");
  return f.good() ? nlohmann::json::parse(f) : nlohmann::json(nullptr);
}

// The passage under the retry rule (live_metrics.hpp). Null when phri run failed.
nlohmann::json passageWithStallRetry(const std::string& test, const std::vector<std::string>& argv, const std::string& out,
                                     std::string& log, const std::function<bool(const nlohmann::json&)>& clean) {
  return runWithStallRetry(test, [&] { return phriRunCommand(argv, out, log, std::chrono::seconds(120)); }, clean);
}

// Discovery through a Fast DDS discovery server (fastdds-tools' fast-discovery-server) in the
// operator's namespace instead of multicast: every participant a client of it (ROS_DISCOVERY_SERVER).
// Without the server nothing meets (so the setting is what discovery goes through); with it, the passage.
TEST(MultiHost, ThePassageWithADiscoveryServerInsteadOfMulticast) {
  Hosts hosts("phri-mh" + std::to_string(testDomain(92)));
  if (!hosts.ok()) GTEST_SKIP() << "cannot create network namespaces here (needs CAP_NET_ADMIN and /usr/sbin/ip)";
  const std::string out = testing::TempDir() + "phri_multi_host_discovery_server";
  std::filesystem::remove_all(out);  // no metrics of an earlier run
  const std::string env = "ROS_DISCOVERY_SERVER=10.231.0.1:11811";
  std::string log;
  {
    // The simulator waits for a controller that never meets it: no scenario clock in 6 s, no joint
    // state at the recorder; interrupted (Ctrl-C) then.
    ChildProcess alone(hosts.run(out, testDomain(92), 3, env));
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(6);
    while (std::chrono::steady_clock::now() < until)
      if (auto line = alone.readLine(std::chrono::milliseconds(200))) log += *line + "\n";
    alone.signal(SIGINT);
    while (auto line = alone.readLine(std::chrono::seconds(20))) log += *line + "\n";
    alone.wait(std::chrono::seconds(20));
    const nlohmann::json none = metricsOf(out);
    const int unmet = none.is_null() ? -1 : none["samples"]["joint_states"].get<int>();
    std::printf("no discovery server: %d joint state(s) recorded in 6 s\n", unmet);
    EXPECT_EQ(unmet, 0) << log;
    EXPECT_EQ(log.find("scenario clock starts"), std::string::npos) << log;
  }
  ChildProcess server({"/usr/sbin/ip", "netns", "exec", hosts.ns("op"), "/usr/bin/fast-discovery-server", "-i", "0", "-l",
                       "10.231.0.1", "-p", "11811"});
  // Stopped with SIGINT however the test ends: on SIGTERM (or SIGKILL) it leaves its shared-memory
  // segments in /dev/shm (a fresh clone's make test found 5).
  struct Interrupt {
    ChildProcess& p;
    ~Interrupt() {
      p.signal(SIGINT);
      p.wait(std::chrono::seconds(5));
    }
  } stop_server{server};
  std::string server_log;
  ASSERT_TRUE(waitForLine(server, "Server is running", server_log, std::chrono::seconds(10))) << server_log;
  const nlohmann::json m = passageWithStallRetry("MultiHost.ThePassageWithADiscoveryServerInsteadOfMulticast",
                                                 hosts.run(out, testDomain(92), 36, env), out, log,
                                                 [](const nlohmann::json& r) { return faultsNotFromHostStalls(r) == 0; });
  ASSERT_FALSE(m.is_null()) << log;
  std::printf("discovery server: platform x max %.0f mm, path %.1f mm from the offline run, faults %d\n",
              m["max_platform_x_mm"].get<double>(), m["platform_path_deviation_from_offline_mm"].get<double>(),
              m["faults"].get<int>());
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0);
  EXPECT_GT(m["max_platform_x_mm"].get<double>(), 3000.0);
  EXPECT_LT(m["platform_path_deviation_from_offline_mm"].get<double>(), 100.0);
}

TEST(MultiHost, ThePassageAcrossThreeHostsRunsAsOnLoopback) {
  Hosts hosts("phri-mh" + std::to_string(testDomain(90)));
  if (!hosts.ok()) GTEST_SKIP() << "cannot create network namespaces here (needs CAP_NET_ADMIN and /usr/sbin/ip)";
  const std::string out = testing::TempDir() + "phri_multi_host_passage";
  std::filesystem::remove_all(out);  // no metrics of an earlier run
  std::string log;
  const nlohmann::json m = passageWithStallRetry("MultiHost.ThePassageAcrossThreeHostsRunsAsOnLoopback", hosts.run(out, testDomain(90), 36), out,
                            log, [](const nlohmann::json& r) {
                              return faultsNotFromHostStalls(r) == 0 && missesNotFromHostStalls(r, "cmd_vel") == 0 &&
                                     missesNotFromHostStalls(r, "phri/arm/joint_velocity_command") == 0;
                            });
  ASSERT_FALSE(m.is_null()) << log;
  std::printf("three hosts: platform x max %.0f mm, clearance %.0f mm, path %.1f mm from the offline run, faults %d\n",
              m["max_platform_x_mm"].get<double>(), m["min_platform_clearance_mm"].get<double>(),
              m["platform_path_deviation_from_offline_mm"].get<double>(), m["faults"].get<int>());
  // The same bounds as LiveMobile.PassageOnTheLeftOverDds on loopback.
  EXPECT_EQ(faultsNotFromHostStalls(m), 0) << log;
  EXPECT_EQ(missesNotFromHostStalls(m, "phri/arm/joint_velocity_command"), 0) << log;
  EXPECT_EQ(missesNotFromHostStalls(m, "cmd_vel"), 0) << log;
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0);
  EXPECT_GT(m["max_platform_x_mm"].get<double>(), 3000.0);
  EXPECT_GT(m["min_platform_clearance_mm"].get<double>(), 20.0);
  EXPECT_LT(m["platform_path_deviation_from_offline_mm"].get<double>(), 100.0);
  EXPECT_LT(m["platform_end_gap_from_offline_mm"].get<double>(), 100.0);
}

TEST(MultiHost, TheBaseHostCutOffForASecondStopsThePlatformAndTheChainResumes) {
  Hosts hosts("phri-mh" + std::to_string(testDomain(91)));
  if (!hosts.ok()) GTEST_SKIP() << "cannot create network namespaces here (needs CAP_NET_ADMIN and /usr/sbin/ip)";
  const std::string out = testing::TempDir() + "phri_multi_host_cut";
  std::filesystem::remove_all(out);  // no metrics of an earlier run
  ChildProcess run(hosts.run(out, testDomain(91), 14));
  std::string log;
  ASSERT_TRUE(waitForLine(run, "scenario clock starts", log)) << log;
  // 4 s into the walk (straight, open floor), the base host's link goes down for 1 s.
  std::this_thread::sleep_for(std::chrono::seconds(4));
  // The link changes at the end of each command (its netlink call), a few ms before it returns:
  // the instants are taken when it returns, and what follows the join is looked for from when the
  // join began (data may pass in those few ms).
  ASSERT_TRUE(hosts.cut("base"));
  const double cut_s = secondsOfDay(Clock::now());
  std::this_thread::sleep_for(std::chrono::seconds(1));
  const double join_begun_s = secondsOfDay(Clock::now());
  ASSERT_TRUE(hosts.join("base"));
  const double join_s = secondsOfDay(Clock::now());
  while (auto line = run.readLine(std::chrono::seconds(120))) log += *line + "\n";
  const auto st = run.wait(std::chrono::seconds(30));
  ASSERT_TRUE(st && WIFEXITED(*st) && WEXITSTATUS(*st) == 0) << log;
  const nlohmann::json m = metricsOf(out);
  ASSERT_FALSE(m.is_null()) << log;

  std::string rest_line;
  const auto sim_fault = stampOf(log, "sim", "platform command stream silent", cut_s);
  const auto sim_rest = stampOf(log, "sim", "platform at rest at t =", cut_s, &rest_line);
  const auto arm_holds = stampOf(log, "arm_control", "phri-base-control silent", cut_s);
  const auto base_stops = stampOf(log, "base_control", "scan stale or unusable: stopping the platform", cut_s);
  const auto sim_resumed = stampOf(log, "sim", "platform commands resumed", join_begun_s);
  const auto arm_back = stampOf(log, "arm_control", "every required producer is back", join_begun_s);
  const auto base_back = stampOf(log, "base_control", "the arm controller follows its task", join_begun_s);
  ASSERT_TRUE(sim_fault && sim_rest && arm_holds && base_stops && sim_resumed && arm_back && base_back) << log;
  std::smatch rm;
  ASSERT_TRUE(std::regex_search(rest_line, rm, std::regex(R"(([0-9.]+) s after the last command)"))) << rest_line;
  const double rest_after_s = std::stod(rm[1]);
  std::printf("link cut at %.3f, back at %.3f (s of the day); detected by: the simulated drives %.0f ms, the arm "
              "%.0f ms, base control %.0f ms; platform at rest %.3f s after its last command; after the link came "
              "back: platform commands %.0f ms, the arm following %.0f ms, base control following %.0f ms\n",
              cut_s, join_s, 1000 * (*sim_fault - cut_s), 1000 * (*arm_holds - cut_s), 1000 * (*base_stops - cut_s),
              rest_after_s, 1000 * (*sim_resumed - join_s), 1000 * (*arm_back - join_s), 1000 * (*base_back - join_s));
  // Detection within each side's deadline: cmd_vel 40 ms at the drives (+ a 10 ms tick and the
  // log's millisecond stamps), the arm's producer timeout (100 ms), base control's scan timeout
  // (ves.scan_timeout_s, 0.3 s from the last scan, which came at most a 10 Hz period before the cut,
  // so 0.2-0.3 s after it) and one of its 50 Hz ticks (+ 30 ms as for the arm). Measured 231-309 ms
  // in 6 runs: the old bound, 330 ms, left the 20 ms tick no room.
  EXPECT_LE(*sim_fault - cut_s, 0.040 + 0.020);
  EXPECT_LE(*arm_holds - cut_s, 0.100 + 0.030);
  EXPECT_LE(*base_stops - cut_s, 0.300 + 0.020 + 0.030);
  // At rest within the platform's bound (deadline, braking from 8 rad/s at 12 rad/s^2, a tick).
  EXPECT_LE(rest_after_s, 0.04 + 8.0 / 12.0 + 0.01);
  // Back within a few of the slowest stream's periods (scan, 10 Hz) once the link is up, and the
  // host's neighbour retry (deploy/sysctl: 100 ms; with the kernel's 1 s the drives' command stream
  // stayed lost up to 1.02 s after the link came back).
  EXPECT_LE(*sim_resumed - join_s, 0.5);
  EXPECT_LE(*arm_back - join_s, 0.5);
  EXPECT_LE(*base_back - join_s, 0.5);
  // Base control's loop ran through the cut: no send blocked it (with blocking sends its socket
  // filled with datagrams queued for the unresolved peers and the loop stopped 0.6-1.6 s).
  double longest_gap_ms = 0;
  const std::regex gap_re(R"(^\[base_control\] .*no command for ([0-9]+) ms)");
  for (std::size_t i = 0, j; (j = log.find('\n', i)) != std::string::npos; i = j + 1) {
    std::smatch g;
    const std::string line = log.substr(i, j - i);
    if (std::regex_search(line, g, gap_re)) longest_gap_ms = std::max(longest_gap_ms, std::stod(g[1]));
  }
  std::printf("base control's longest gap between commands: %.0f ms\n", longest_gap_ms);
  EXPECT_LT(longest_gap_ms, 200.0) << log;
  // No fault but the platform's command deadline: no joint or wheel limit (the drives are not asked
  // to jump when the commands reach them again: base control continues from the odometry), no collision.
  const auto kinds = m["faults_by_kind"];
  std::printf("faults by kind: %s\n", kinds.dump().c_str());
  EXPECT_EQ(kinds.value("command_deadline", 0), 1) << log;
  EXPECT_EQ(m["faults"].get<int>(), kinds.value("command_deadline", 0)) << log;
  EXPECT_EQ(m["platform_collisions"].get<int>(), 0);
  EXPECT_EQ(m["outcome"], "complete");
}
}  // namespace
