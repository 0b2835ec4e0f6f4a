#include "timing_report.hpp"

#include "phri/core/atomic_file.hpp"
#include "phri/scenario/plot.hpp"

#include <cstdio>
#include <sstream>

namespace phri::run_cli {
using nlohmann::json;

HealthLedger::HealthLedger(dds::Participant& p)
    : reader_(p, "phri/health", 0, [this](const phri::msg::ComponentHealth& h) {
        std::lock_guard<std::mutex> lock(mutex_);
        latest_[h.component_name().to_string()] = h;
      }) {}

std::map<std::string, phri::msg::ComponentHealth> HealthLedger::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return latest_;
}

LatencySummary summaryOf(const phri::msg::LatencyStats& s) {
  LatencySummary out;
  out.buckets.assign(LatencyHistogram::kBuckets, 0);
  const std::size_t n = std::min(s.bucket().size(), s.bucket_count().size());
  for (std::size_t i = 0; i < n; ++i)
    if (s.bucket()[i] < LatencyHistogram::kBuckets) out.buckets[s.bucket()[i]] += s.bucket_count()[i];
  for (auto c : out.buckets) out.count += c;
  out.max_us = s.max_us();
  out.max_at_s = s.max_at_s();
  out.sum_us = s.sum_us();
  return out;
}

json summaryJson(const LatencySummary& s, double run_start_wall_s) {
  return {{"count", s.count},
          {"max_at_run_s", s.max_at_s > 0 ? s.max_at_s - run_start_wall_s : 0.0},
          {"p50_us", s.percentileUs(0.5)},
          {"p99_us", s.percentileUs(0.99)},
          {"p999_us", s.percentileUs(0.999)},
          {"max_us", s.max_us},
          {"mean_us", s.meanUs()}};
}

namespace {
struct Row {
  std::string component, name;
  LatencySummary s;
};

scenario::LatencyCurve curve(const std::string& label, const LatencySummary& s) {
  scenario::LatencyCurve c;
  c.label = label;
  for (std::size_t k = 0; k < s.buckets.size(); ++k) {
    c.upper_us.push_back(LatencyHistogram::lowerUs(static_cast<int>(k) + 1));
    c.count.push_back(static_cast<double>(s.buckets[k]));
  }
  return c;
}

void writeCsv(const std::filesystem::path& file, const std::vector<Row>& rows) {
  std::ostringstream csv;
  csv << "component,name,bucket_lower_us,bucket_upper_us,count\n";
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.s.buckets.size(); ++k)
      if (r.s.buckets[k])
        csv << r.component << "," << r.name << "," << LatencyHistogram::lowerUs(static_cast<int>(k)) << ","
            << LatencyHistogram::lowerUs(static_cast<int>(k) + 1) << "," << r.s.buckets[k] << "\n";
  writeFileAtomically(file.string(), csv.str());
}
}  // namespace

TimingReport timingReport(const std::map<std::string, phri::msg::ComponentHealth>& health, const dds::Participant& recorder,
                          double run_s, double run_start_wall_s, const std::filesystem::path& out) {
  std::vector<Row> rows;
  json comps = json::object(), chain = json::object();
  double cpu_total = 0, cpu_per_s_total = 0;
  for (const auto& [name, h] : health) {
    json c{{"cpu_s", h.cpu_s()},
           {"uptime_s", h.uptime_s()},
           {"cpu_per_s", h.uptime_s() > 0 ? h.cpu_s() / h.uptime_s() : 0.0},
           {"loop_overruns", h.loop_overruns()},
           {"deadline_misses", h.deadline_misses()},
           {"final_state", static_cast<int>(h.state())}};
    cpu_total += h.cpu_s();
    if (h.uptime_s() > 0) cpu_per_s_total += h.cpu_s() / h.uptime_s();
    json topics = json::object();
    for (const auto& l : h.latency()) {
      Row r{name, l.name().to_string(), summaryOf(l)};
      const std::string& n = r.name;
      if (n.rfind("loop/", 0) == 0)
        c[n.substr(5)] = summaryJson(r.s, run_start_wall_s);
      else if (n.rfind("chain/", 0) == 0)
        chain[n.substr(6)] = summaryJson(r.s, run_start_wall_s);
      else
        topics[n] = summaryJson(r.s, run_start_wall_s);
      rows.push_back(std::move(r));
    }
    c["topics"] = topics;
    comps[name] = c;
  }
  json run_topics = json::object();
  recorder.forEachLatency([&](const std::string& n, const LatencyHistogram& hist) {
    Row r{"run", n, LatencySummary::of(hist)};
    run_topics[n] = summaryJson(r.s, run_start_wall_s);
    rows.push_back(std::move(r));
  });

  TimingReport rep;
  rep.json = {{"components", comps},
              {"chain", chain},
              {"recorder_topics", run_topics},
              {"cpu_s_total", cpu_total},
              {"cpu_per_s_total", cpu_per_s_total},
              {"run_s", run_s},
              {"note", "latencies from DDS source time stamps (wall clock, one host); percentiles are bucket upper "
                       "edges (8 per octave, 9 %), never above the exact max"}};

  std::ostringstream t;
  char line[256];
  std::snprintf(line, sizeof line, "[run] timing        %-52s %8s %9s %9s %9s %9s %8s\n", "stream", "samples", "p50 us",
                "p99 us", "p99.9 us", "max us", "max at s");
  t << line;
  for (const auto& r : rows) {
    if (r.s.count == 0) continue;
    std::snprintf(line, sizeof line, "[run]   %-14s %-52s %8llu %9.0f %9.0f %9.0f %9.0f %8.2f\n", r.component.c_str(),
                  r.name.c_str(), static_cast<unsigned long long>(r.s.count), r.s.percentileUs(0.5),
                  r.s.percentileUs(0.99), r.s.percentileUs(0.999), r.s.max_us,
                  r.s.max_at_s > 0 ? r.s.max_at_s - run_start_wall_s : 0.0);
    t << line;
  }
  for (const auto& [name, h] : health) {
    std::snprintf(line, sizeof line, "[run]   %-14s CPU %.3f s per s of run (%.2f s over %.1f s), %u loop overruns\n",
                  name.c_str(), h.uptime_s() > 0 ? h.cpu_s() / h.uptime_s() : 0.0, h.cpu_s(), h.uptime_s(),
                  h.loop_overruns());
    t << line;
  }
  std::snprintf(line, sizeof line, "[run]   all components: CPU %.3f s per s of run\n", cpu_per_s_total);
  t << line;
  rep.table = t.str();

  writeCsv(out / "recording" / "latency.csv", rows);
  std::vector<scenario::LatencyPanel> panels(3);
  panels[0].title = "topics: write -> take";
  panels[1].title = "loops: wake-up lateness and step time";
  panels[2].title = "sensor -> command chain";
  for (const auto& r : rows) {
    const std::string label = r.component + ": " + r.name;
    if (r.name.rfind("loop/", 0) == 0)
      panels[1].curves.push_back(curve(label, r.s));
    else if (r.name.rfind("chain/", 0) == 0)
      panels[2].curves.push_back(curve(label, r.s));
    else if (r.name == "joint_states" || r.name == "phri/arm/joint_velocity_command" || r.name == "cmd_vel" ||
             r.name == "force/raw")
      panels[0].curves.push_back(curve(label, r.s));
  }
  scenario::plotLatency((out / "latency.png").string(), "where the time of the live run went", panels);
  return rep;
}

}  // namespace phri::run_cli
