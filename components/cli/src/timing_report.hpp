// Where the time of a live run went, from what every component reports on phri/health (its loop's
// lateness and step time, each reader's write -> take latency, the simulator's sensor -> command
// chain, its CPU time) and from the recorder's own readers: metrics.json's "timing", the table that
// phri run prints, recording/latency.csv and latency.png.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/latency_histogram.hpp"

#include <phri_msgs/commonPubSubTypes.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace phri::run_cli {

// The newest health of each component on the run's domain (cumulative, so the newest is the whole run
// up to it; the one a component sends as it stops covers all of it).
class HealthLedger {
 public:
  explicit HealthLedger(dds::Participant& p);
  std::map<std::string, phri::msg::ComponentHealth> snapshot() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, phri::msg::ComponentHealth> latest_;
  dds::Reader<phri::msg::ComponentHealthPubSubType> reader_;
};

LatencySummary summaryOf(const phri::msg::LatencyStats& s);
// {count, max_at_run_s, p50_us, p99_us, p999_us, max_us, mean_us}; max_at_run_s: when the maximum
// happened, in s since the run started (the launch).
nlohmann::json summaryJson(const LatencySummary& s, double run_start_wall_s);

struct TimingReport {
  nlohmann::json json;  // metrics.json's "timing"
  std::string table;    // printed at the end of phri run
};
// `recorder`: the recorder's own participant (its readers' latencies, named "run" in the report).
// Writes recording/latency.csv and the latency figure into `out`. run_start_wall_s: the launch's wall clock.
TimingReport timingReport(const std::map<std::string, phri::msg::ComponentHealth>& health, const dds::Participant& recorder,
                          double run_s, double run_start_wall_s, const std::filesystem::path& out);

}  // namespace phri::run_cli
