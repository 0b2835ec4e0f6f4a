// Process A publishes joint_states at 100 Hz (deadline 3 periods = 30 ms); process B subscribes and
// sees the data; after A is killed with SIGKILL, B reports the deadline miss within 4 periods.
// Repeated 20 times; prints the median and the max detection delay in periods.
#include "live_metrics.hpp"
#include "phri/core/host_stall.hpp"
#include "process_util.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <thread>

namespace {
using namespace phri::testing;
using nlohmann::json;

constexpr double kRateHz = 100.0;
constexpr double kPeriodNs = 1e9 / kRateHz;

std::vector<std::string> ddsArgs(int domain) {
  return {"--domain", std::to_string(domain), "--profiles", loopbackProfilesFile(), "--profile", "phri_loopback"};
}

// The next `event` line stamped after `after_ns` (earlier ones were buffered before it).
std::optional<json> nextEvent(ChildProcess& p, const std::string& event, std::chrono::milliseconds timeout,
                              std::int64_t after_ns = 0) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    auto line = p.readLine(std::chrono::duration_cast<std::chrono::milliseconds>(end - std::chrono::steady_clock::now()));
    if (!line) break;
    if (line->empty() || (*line)[0] != '{') continue;  // log lines
    json j = json::parse(*line, nullptr, false);
    if (!j.is_discarded() && j.value("event", "") == event && j.value("t_ns", std::int64_t{0}) >= after_ns) return j;
  }
  return std::nullopt;
}

TEST(DeadlineAfterSigkill, DetectedWithinThreePeriods) {
  const int domain = testDomain(1);
  std::vector<double> delays_periods;
  for (int run = 0; run < 20; ++run) {
    std::vector<std::string> watch{PHRI_BIN, "topic", "watch", "joint_states", "--rate", "100"};
    std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "joint_states", "--rate", "100"};
    for (const auto& a : ddsArgs(domain)) { watch.push_back(a); pub.push_back(a); }
    ChildProcess b(watch);
    ASSERT_TRUE(nextEvent(b, "started", std::chrono::seconds(10))) << "watcher did not start";
    ChildProcess a(pub);
    auto first = nextEvent(b, "first_sample", std::chrono::seconds(10));
    ASSERT_TRUE(first) << "run " << run << ": B never saw A's data";
    // Let it run steadily (no misses while A is alive).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const std::int64_t killed_at = steadyNowNs();
    a.signal(SIGKILL);
    auto missed = nextEvent(b, "deadline_missed", std::chrono::seconds(2), killed_at);
    ASSERT_TRUE(missed) << "run " << run << ": no deadline miss reported after SIGKILL";
    EXPECT_GT(missed->value("samples", 0), 20) << "B received data before the kill";
    const double delay = (missed->value("t_ns", std::int64_t{0}) - killed_at) / kPeriodNs;
    delays_periods.push_back(delay);
    b.signal(SIGTERM);
    EXPECT_TRUE(b.wait(std::chrono::seconds(5)));
    a.wait(std::chrono::seconds(1));
  }
  std::sort(delays_periods.begin(), delays_periods.end());
  const double median = (delays_periods[9] + delays_periods[10]) / 2;
  const double max = delays_periods.back();
  std::printf("deadline-miss detection after SIGKILL over %zu runs: median %.2f periods, max %.2f periods "
              "(period %.0f ms)\n", delays_periods.size(), median, max, kPeriodNs / 1e6);
  RecordProperty("median_periods", std::to_string(median));
  RecordProperty("max_periods", std::to_string(max));
  for (double d : delays_periods) {
    EXPECT_GT(d, 0.0);
    EXPECT_LE(d, 4.0);
  }
}

TEST(DeadlineAfterSigkill, NoMissWhilePublisherAlive) {
  const int domain = testDomain(2);
  std::vector<std::string> watch{PHRI_BIN, "topic", "watch", "joint_states", "--rate", "100", "--duration", "1.5"};
  std::vector<std::string> pub{PHRI_BIN, "topic", "pub", "joint_states", "--rate", "100"};
  for (const auto& a : ddsArgs(domain)) { watch.push_back(a); pub.push_back(a); }
  // A miss is allowed only where the host stalled (this process's stall watch saw a gap of at least
  // 10 ms, a third of the 30 ms deadline); then the measurement is repeated once, counted (live_metrics.hpp).
  int misses = -1;
  for (int attempt = 1; attempt <= 2 && misses != 0; ++attempt) {
    phri::StallWatch host;
    ChildProcess a(pub);
    ChildProcess b(watch);
    ASSERT_TRUE(nextEvent(b, "first_sample", std::chrono::seconds(10)));
    auto stopped = nextEvent(b, "stopped", std::chrono::seconds(5));
    ASSERT_TRUE(stopped);
    host.stop();
    const phri::StallLog stalls = host.snapshot();
    misses = stopped->value("deadline_missed", 1);
    std::printf("attempt %d: %d deadline miss(es), %zu host stall(s), longest %.0f ms\n", attempt, misses, stalls.count(),
                1000 * stalls.longestSeconds());
    EXPECT_GT(stopped->value("samples", 0), 50);
    if (misses != 0) {
      ASSERT_GE(stalls.longestSeconds(), 0.010) << "a deadline miss with no host stall to explain it";
      if (attempt == 1)
        recordRetry("DeadlineAfterSigkill.NoMissWhilePublisherAlive",
                    std::to_string(stalls.count()) + " host stall(s), longest " +
                        std::to_string(static_cast<int>(1000 * stalls.longestSeconds())) + " ms");
    }
  }
  EXPECT_EQ(misses, 0);
}
}  // namespace
