// phri run's view of the host: a stall watch of its own, and each command stream's deadline misses
// while the scenario plays, each judged against the stalls (phri/core/host_stall.hpp). A miss the
// host explains is still counted and reported; the metrics say apart whose it was.
#pragma once

#include "phri/core/dds.hpp"
#include "phri/core/host_stall.hpp"

#include <nlohmann/json.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <ostream>
#include <utility>
#include <cstdio>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace phri::run_cli {

class MissLedger {
 public:
  // Hooks the reader's deadline event; `playing` false stops the count (after the scenario the
  // controllers rightly stop commanding).
  template <class Reader>
  MissLedger(Reader& reader, const std::atomic<bool>& playing) : deadline_s_(reader.qos().deadline_s), playing_(playing) {
    reader.onDeadlineMissed([this, &reader](std::uint64_t total) {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::uint64_t periods = total - std::min(total, seen_);
      seen_ = total;
      if (!playing_.load()) return;
      misses_ += periods;
      events_.push_back({StallWatch::nowSeconds(), std::chrono::duration<double>(reader.age()).count(), periods});
    });
  }
  MissLedger(const MissLedger&) = delete;
  MissLedger& operator=(const MissLedger&) = delete;

  std::uint64_t misses() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return misses_;
  }
  // One row per deadline event: when (s since t0_s), the stream's silence by then, the periods
  // missed, whether the host's stalls explain it.
  void writeCsv(std::ostream& os, const std::string& topic, const StallLog& stalls, double t0_s) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& e : events_)
      os << topic << "," << e.at_s - t0_s << "," << 1000 * e.silence_s << "," << e.periods << ","
         << stalls.explainsSilence(e.at_s, e.silence_s, deadline_s_) << "\n";
  }
  // The misses whose silence the host's stalls explain.
  std::uint64_t duringHostStalls(const StallLog& stalls) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::uint64_t n = 0;
    for (const auto& e : events_)
      if (stalls.explainsSilence(e.at_s, e.silence_s, deadline_s_)) n += e.periods;
    return n;
  }

 private:
  struct Event {
    double at_s, silence_s;
    std::uint64_t periods;
  };
  double deadline_s_;
  const std::atomic<bool>& playing_;
  mutable std::mutex mutex_;
  std::uint64_t seen_ = 0, misses_ = 0;
  std::vector<Event> events_;
};

inline void printStallSummary(const StallLog& s, std::size_t faults_in_stalls, std::uint64_t misses_in_stalls) {
  if (s.count() == 0) return;
  std::printf("[run] the host stalled %zu time(s), longest %.0f ms: %zu fault(s) and %llu command deadline miss(es) "
              "came with a stall\n", s.count(), 1000 * s.longestSeconds(), faults_in_stalls,
              static_cast<unsigned long long>(misses_in_stalls));
}

// recording/host_stalls.csv and recording/deadline_misses.csv: the stalls the watch saw and each
// command stream's deadline events, times in s since t0_s.
inline void writeStallRecordings(const std::filesystem::path& dir, const StallLog& stalls, double t0_s,
                                 std::initializer_list<std::pair<const char*, const MissLedger*>> streams) {
  std::ofstream sc(dir / "host_stalls.csv");
  sc << "start_s,duration_ms\n";
  for (const auto& sp : stalls.spans()) sc << sp.start_s - t0_s << "," << 1000 * (sp.end_s - sp.start_s) << "\n";
  std::ofstream mc(dir / "deadline_misses.csv");
  mc << "topic,t_s,silence_ms,periods,during_host_stall\n";
  for (const auto& [topic, ledger] : streams) ledger->writeCsv(mc, topic, stalls, t0_s);
}

inline nlohmann::json stallsJson(const StallLog& s) {
  return {{"count", s.count()}, {"longest_ms", 1000 * s.longestSeconds()}, {"total_ms", 1000 * s.totalSeconds()}};
}

}  // namespace phri::run_cli
