// The bare sensor -> command chain over Fast DDS, as the live chain's yardstick: this process writes
// a 7-joint sensor_msgs JointState on joint_states; a second process (this binary re-executed as
// an echo) takes it and at once writes a JointVelocityCommand on phri/arm/joint_velocity_command
// carrying the joint state's source time; the round trip is measured here when the command
// arrives, exactly as phri-sim measures the live chain (the same types, the same QoS from the topic
// table, the same participant profile). No controller, no timer: what is left is DDS and the host.
//   Arg 0: the profile (0 phri_loopback: UDP on 127.0.0.1, as every live run; 1 phri_local_shm).
//   Arg 1: the pause between round trips in us (0: back to back; 10000: the 100 Hz chain's period).
//   Arg 2: SCHED_FIFO priority of both processes' middleware threads (0: normal scheduling).
//   Arg 3: DDS Security (1: `phri security init`'s governance, data signed; 2: data encrypted; the
//          pinger as phri-sim, the echo as phri-arm-control, as in a secured system). 0: off.
// Counters p50_us, p99_us, max_us: the round trip's percentiles (LatencyHistogram buckets).
#include "phri/core/dds.hpp"
#include "phri/core/latency_histogram.hpp"
#include "phri/core/msg_time.hpp"
#include "phri/core/security_init.hpp"

#include <phri_msgs/armPubSubTypes.h>
#include <phri_msgs/commonPubSubTypes.h>

#include <benchmark/benchmark.h>

#include <condition_variable>
#include <filesystem>
#include <csignal>
#include <cstring>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace {
using namespace phri;
namespace pdds = phri::dds;
const char* kProfiles[] = {"phri_loopback", "phri_local_shm"};
std::string g_self;

bool setFifo(int priority) {
  if (priority <= 0) return true;
  sched_param sp{};
  sp.sched_priority = priority;
  return sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
}

// The echo: joint_states in, the command that "used" it out, until SIGTERM.
volatile std::sig_atomic_t g_echo_stop = 0;
extern "C" void onTerm(int) { g_echo_stop = 1; }

int echoMain(int domain, const char* profile, int priority) {
  std::signal(SIGTERM, onTerm);
  setFifo(priority);
  auto logger = makeLogger("echo", "warn");
  pdds::Participant p({domain, pdds::resolveProfilesFile(""), profile, "bench-echo"}, logger);
  pdds::Writer<phri::msg::JointVelocityCommandPubSubType> cmd(p, "phri/arm/joint_velocity_command", 100);
  phri::msg::JointVelocityCommand c;
  c.velocity_rad_s().assign(7, 0.0);
  std::mutex m;
  pdds::Reader<sensor_msgs::msg::JointStatePubSubType> js(
      p, "joint_states", 100, [&](const sensor_msgs::msg::JointState& s) {
        std::lock_guard<std::mutex> lock(m);
        for (std::size_t i = 0; i < 7 && i < s.position().size(); ++i) c.velocity_rad_s()[i] = -s.position()[i];
        c.sequence_number(c.sequence_number() + 1);
        setTimeNs(c.joint_state_written(), timeNs(s.header().stamp()));  // stamped by the pinger: its write time
        cmd.write(c);
      });
  while (!g_echo_stop) usleep(10000);
  return 0;
}

// One security directory per kind for the whole binary (the keys take a moment to make).
std::string securityDir(bool encrypt) {
  static std::string dirs[2];
  std::string& d = dirs[encrypt ? 1 : 0];
  if (d.empty()) {
    char tmpl[] = "/tmp/phri-bench-security-XXXXXX";
    if (!mkdtemp(tmpl)) return {};
    d = tmpl;
    pdds::SecurityInitOptions o;
    o.encrypt = encrypt;
    o.identities = {"phri-sim", "phri-arm-control"};
    pdds::initSecurityDirectory(d, o);
  }
  return d;
}

void BM_DdsChainRoundTrip(benchmark::State& state) {
  const char* profile = kProfiles[state.range(0)];
  const int secure = static_cast<int>(state.range(3));
  if (secure > 0) {
    setenv("PHRI_SECURITY_DIR", securityDir(secure == 2).c_str(), 1);
    setenv("PHRI_SECURITY_IDENTITY", "phri-arm-control", 1);  // the echo's, inherited at its start
  } else {
    unsetenv("PHRI_SECURITY_DIR");
    unsetenv("PHRI_SECURITY_IDENTITY");
  }
  const auto pause = std::chrono::microseconds(state.range(1));
  const int priority = static_cast<int>(state.range(2));
  const int domain = 200 + static_cast<int>(getpid() % 30);
  if (!setFifo(priority + 10)) {
    state.SkipWithError("SCHED_FIFO not permitted");
    return;
  }
  // The echo process first, at the same priority as this one's middleware threads.
  const std::string d = std::to_string(domain), pr = std::to_string(priority + 10);
  char* argv[] = {g_self.data(), const_cast<char*>("--echo"), const_cast<char*>(d.c_str()), const_cast<char*>(profile),
                  const_cast<char*>(pr.c_str()), nullptr};
  pid_t child = 0;
  if (posix_spawn(&child, g_self.c_str(), nullptr, nullptr, argv, environ) != 0) {
    state.SkipWithError("cannot start the echo process");
    return;
  }
  if (secure > 0) setenv("PHRI_SECURITY_IDENTITY", "phri-sim", 1);
  {
    auto logger = makeLogger("bench", "warn");
    pdds::Participant p({domain, pdds::resolveProfilesFile(""), profile, "bench-ping"}, logger);
    pdds::Writer<sensor_msgs::msg::JointStatePubSubType> js(p, "joint_states", 100);
    sensor_msgs::msg::JointState s;
    s.name({"j1", "j2", "j3", "j4", "j5", "j6", "j7"});
    s.position().assign(7, 0.1), s.velocity().assign(7, 0.0);
    std::mutex m;
    std::condition_variable cv;
    std::uint64_t got = 0;
    LatencyHistogram h;
    pdds::Reader<phri::msg::JointVelocityCommandPubSubType> cmd(
        p, "phri/arm/joint_velocity_command", 100, [&](const phri::msg::JointVelocityCommand& c) {
          h.record(static_cast<double>(phri::wallNs() - timeNs(c.joint_state_written())) * 1e-3);
          std::lock_guard<std::mutex> lock(m);
          ++got;
          cv.notify_one();
        });
    // Both matched: a round trip answers within a second.
    for (int k = 0; k < 100; ++k) {
      setTimeNs(s.header().stamp(), phri::wallNs());
      js.write(s);
      std::unique_lock<std::mutex> lock(m);
      if (cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return got > 0; })) break;
    }
    if (got == 0) {
      state.SkipWithError("the echo never answered");
    } else {
      LatencyHistogram measured;
      std::uint64_t lost = 0;
      for (auto _ : state) {
        std::uint64_t before;
        {
          std::lock_guard<std::mutex> lock(m);
          before = got;
        }
        const auto t0 = std::chrono::steady_clock::now();
        setTimeNs(s.header().stamp(), phri::wallNs());
        js.write(s);
        std::unique_lock<std::mutex> lock(m);
        if (!cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return got > before; })) ++lost;
        const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
        measured.record(us);
        state.SetIterationTime(us * 1e-6);
        lock.unlock();
        if (pause.count() > 0) std::this_thread::sleep_for(pause);
      }
      const LatencySummary r = LatencySummary::of(measured);
      state.counters["p50_us"] = r.percentileUs(0.5);
      state.counters["p99_us"] = r.percentileUs(0.99);
      state.counters["max_us"] = r.max_us;
      state.counters["lost"] = static_cast<double>(lost);
      // The same round trip from the source time stamps, as phri-sim measures the live chain.
      const LatencySummary st = LatencySummary::of(h);
      state.counters["stamp_p99_us"] = st.percentileUs(0.99);
    }
  }
  kill(child, SIGTERM);
  waitpid(child, nullptr, 0);
}
BENCHMARK(BM_DdsChainRoundTrip)
    ->ArgNames({"shm", "pause_us", "prio", "secure"})
    ->Args({0, 0, 0, 0})
    ->Args({1, 0, 0, 0})
    ->Args({0, 10000, 0, 0})
    ->Args({1, 10000, 0, 0})
    ->Args({0, 10000, 70, 0})
    ->Args({1, 10000, 70, 0})
    // The cost of DDS Security on the command chain: the same round trip, plain, signed, encrypted.
    ->Args({0, 1000, 0, 0})
    ->Args({0, 1000, 0, 1})
    ->Args({0, 1000, 0, 2})
    ->Args({0, 10000, 0, 1})   // at the arm chain's period, beside {0, 10000, 0, 0} above
    ->Args({0, 10000, 0, 2})
    ->UseManualTime()
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);
}  // namespace

int main(int argc, char** argv) {
  g_self = std::filesystem::canonical("/proc/self/exe").string();
  if (argc == 5 && std::strcmp(argv[1], "--echo") == 0) return echoMain(std::atoi(argv[2]), argv[3], std::atoi(argv[4]));
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
