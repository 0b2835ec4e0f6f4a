// phri monitor: a live table of every component on the domain, from what each publishes on
// phri/health at 1 Hz (lifecycle, the loop's rate from its step count, overruns, rejected inputs,
// deadline misses, the loop's lateness and step p99, CPU, the emergency stop) and of every stream a
// component reads (its rate and write -> take p99, from that reader's histogram). A component whose
// health stops for --lost-after seconds, or that reports a fault, ends the monitor with exit 1 and
// a line that names it. Every topic's writers and readers (and their participants) from DDS
// discovery. --json: one object per refresh instead of the table.
#include "common_flags.hpp"
#include "exit_codes.hpp"
#include "list_option.hpp"
#include "timing_report.hpp"

#include "phri/core/log.hpp"
#include "phri/core/process.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

namespace phri::monitor_cli {
namespace {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Args {
  cli::DdsFlags dds;
  bool json_lines = false;
  double duration_s = 0;
  double period_s = 1;
  double lost_after_s = 3;
};

const char* stateName(phri::msg::LifecycleState s) {
  switch (s) {
    case phri::msg::LIFECYCLE_CONFIGURED: return "configured";
    case phri::msg::LIFECYCLE_ACTIVE: return "active";
    case phri::msg::LIFECYCLE_STOPPED: return "stopped";
    case phri::msg::LIFECYCLE_FAULT: return "fault";
  }
  return "?";
}

const phri::msg::LatencyStats* stat(const phri::msg::ComponentHealth& h, const std::string& name) {
  for (const auto& l : h.latency())
    if (l.name().to_string() == name) return &l;
  return nullptr;
}

// What the monitor keeps of a component between refreshes: the last health that changed and when
// it came (health is cumulative, so rates are differences over the component's own uptime).
struct Seen {
  phri::msg::ComponentHealth last;
  Clock::time_point changed_at{};
  double rate_hz = NAN;
  std::map<std::string, double> topic_rate_hz;
  bool lost = false;
};

void updateRates(Seen& s, const phri::msg::ComponentHealth& h) {
  const double dt = h.uptime_s() - s.last.uptime_s();
  if (!(dt > 0)) return;
  const auto* now_step = stat(h, "loop/step");
  const auto* was_step = stat(s.last, "loop/step");
  if (now_step && was_step) s.rate_hz = static_cast<double>(now_step->count() - was_step->count()) / dt;
  for (const auto& l : h.latency()) {
    const std::string name = l.name().to_string();
    if (name.rfind("loop/", 0) == 0 || name.rfind("chain/", 0) == 0) continue;
    if (const auto* was = stat(s.last, name)) s.topic_rate_hz[name] = static_cast<double>(l.count() - was->count()) / dt;
  }
}

double p99Ms(const phri::msg::LatencyStats* s) {
  return s ? run_cli::summaryOf(*s).percentileUs(0.99) / 1000.0 : NAN;
}

json componentJson(const std::string& name, const Seen& s, double age_s) {
  const auto& h = s.last;
  json c = {{"component", name},
            {"state", s.lost ? "lost" : stateName(h.state())},
            {"health_age_s", age_s},
            {"loop_rate_hz", std::isfinite(s.rate_hz) ? json(s.rate_hz) : json(nullptr)},
            {"loop_overruns", h.loop_overruns()},
            {"rejected_inputs", h.rejected_inputs()},
            {"deadline_misses", h.deadline_misses()},
            {"cpu_per_s", h.uptime_s() > 0 ? json(h.cpu_s() / h.uptime_s()) : json(nullptr)},
            {"estop_latched", h.estop_latched()},
            {"message", h.message().to_string()}};
  const double late = p99Ms(stat(h, "loop/lateness")), step = p99Ms(stat(h, "loop/step"));
  c["lateness_p99_ms"] = std::isfinite(late) ? json(late) : json(nullptr);
  c["step_p99_ms"] = std::isfinite(step) ? json(step) : json(nullptr);
  json topics = json::array();
  for (const auto& l : h.latency()) {
    const std::string t = l.name().to_string();
    if (t.rfind("loop/", 0) == 0 || t.rfind("chain/", 0) == 0) continue;
    const auto r = s.topic_rate_hz.find(t);
    topics.push_back({{"topic", t},
                      {"rate_hz", r != s.topic_rate_hz.end() ? json(r->second) : json(nullptr)},
                      {"latency_p99_ms", p99Ms(&l)},
                      {"samples", l.count()}});
  }
  c["reads"] = topics;
  return c;
}

std::string cell(const json& v, const char* fmt) {
  if (v.is_null()) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v.get<double>());
  return buf;
}

void printTable(const json& snapshot) {
  std::printf("%-16s %-10s %8s %8s %8s %8s %9s %9s %6s %5s\n", "component", "state", "rate Hz", "overruns", "rejected",
              "misses", "late p99", "step p99", "cpu", "estop");
  for (const auto& c : snapshot["components"])
    std::printf("%-16s %-10s %8s %8d %8d %8d %9s %9s %6s %5s\n", c["component"].get<std::string>().c_str(),
                c["state"].get<std::string>().c_str(), cell(c["loop_rate_hz"], "%.1f").c_str(), c["loop_overruns"].get<int>(),
                c["rejected_inputs"].get<int>(), c["deadline_misses"].get<int>(), cell(c["lateness_p99_ms"], "%.2f").c_str(),
                cell(c["step_p99_ms"], "%.2f").c_str(), cell(c["cpu_per_s"], "%.2f").c_str(),
                c["estop_latched"].get<bool>() ? "yes" : "no");
  std::printf("%-40s %-16s %8s %12s\n", "stream (read by)", "reader", "rate Hz", "p99 ms");
  for (const auto& c : snapshot["components"])
    for (const auto& t : c["reads"])
      std::printf("%-40s %-16s %8s %12s\n", t["topic"].get<std::string>().c_str(), c["component"].get<std::string>().c_str(),
                  cell(t["rate_hz"], "%.1f").c_str(), cell(t["latency_p99_ms"], "%.2f").c_str());
  std::printf("%-34s %7s %7s  %s\n", "topic (discovery)", "writers", "readers", "written by");
  for (const auto& t : snapshot["topics"]) {
    std::string by;
    for (const auto& w : t["writer_participants"]) by += (by.empty() ? "" : ", ") + w.get<std::string>();
    std::printf("%-34s %7d %7d  %s\n", t["topic"].get<std::string>().c_str(), t["writers"].get<int>(),
                t["readers"].get<int>(), by.c_str());
  }
  std::printf("\n");
  std::fflush(stdout);
}

int run(const Args& a) {
  auto logger = makeLogger("monitor", a.dds.log_level);
  dds::Participant participant(a.dds.participant("phri-monitor"), logger);
  run_cli::HealthLedger health(participant);
  installStopHandlers();
  std::map<std::string, Seen> seen;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(a.period_s);
  auto next = start;
  while (!stopRequested()) {
    next += std::chrono::duration_cast<Clock::duration>(period);
    std::this_thread::sleep_until(next);
    const auto now = Clock::now();
    std::string failed;
    for (const auto& [name, h] : health.snapshot()) {
      Seen& s = seen[name];
      const bool fresh = s.changed_at == Clock::time_point{} || h.uptime_s() != s.last.uptime_s() || h.state() != s.last.state();
      if (fresh) {
        if (s.changed_at != Clock::time_point{}) updateRates(s, h);
        s.last = h, s.changed_at = now, s.lost = false;
      }
    }
    json snapshot = {{"t_s", std::chrono::duration<double>(now - start).count()}, {"components", json::array()}};
    for (auto& [name, s] : seen) {
      const double age = std::chrono::duration<double>(now - s.changed_at).count();
      // A stopped component said so; one that went silent while active is lost.
      if (s.last.state() == phri::msg::LIFECYCLE_ACTIVE && age > a.lost_after_s && !s.lost) {
        s.lost = true;
        failed += "component lost: " + name + " (no health for " + std::to_string(static_cast<int>(age)) + " s)\n";
      }
      if (s.last.state() == phri::msg::LIFECYCLE_FAULT && failed.find(name) == std::string::npos)
        failed += "component failed: " + name + ": " + s.last.message().to_string() + "\n";
      snapshot["components"].push_back(componentJson(name, s, age));
    }
    // Every topic's remote writers and readers, from DDS discovery (this monitor's own are not counted).
    snapshot["topics"] = json::array();
    for (const auto& [topic, e] : participant.discoveredEndpoints())
      snapshot["topics"].push_back({{"topic", topic}, {"writers", e.writers}, {"readers", e.readers},
                                    {"writer_participants", e.writer_participants},
                                    {"reader_participants", e.reader_participants}});
    if (a.json_lines) std::printf("%s\n", snapshot.dump().c_str()), std::fflush(stdout);
    else printTable(snapshot);
    if (!failed.empty()) {
      std::fprintf(stderr, "phri monitor: %s", failed.c_str());
      return cli::kExitFailure;
    }
    if (a.duration_s > 0 && now - start >= std::chrono::duration<double>(a.duration_s)) return cli::kExitOk;
  }
  return cli::kExitInterrupted;
}

}  // namespace

void addCommands(CLI::App& app, int& rc) {
  static Args a;
  auto* m = app.add_subcommand("monitor", "live table of the components (phri/health), the streams they read, and every topic's writers and readers");
  m->add_flag("--json", a.json_lines, "one JSON object per refresh instead of the table");
  m->add_option("--duration", a.duration_s, "stop after S seconds (0: until Ctrl-C)")->check(cli::seconds(7 * 24 * 3600));
  m->add_option("--period", a.period_s, "refresh every S seconds")->check(CLI::Range(0.1, 60.0));
  m->add_option("--lost-after", a.lost_after_s, "a component silent this long is lost (exit 1)")->check(CLI::Range(1.5, 600.0));
  a.dds.add(m);
  m->callback([&rc] { rc = cli::guarded("phri monitor", [] { return run(a); }); });
}

}  // namespace phri::monitor_cli
