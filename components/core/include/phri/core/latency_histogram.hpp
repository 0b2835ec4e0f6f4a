// A latency histogram that a listener or loop thread fills without a lock or an allocation and any
// thread reads: 8 logarithmic buckets per octave from 1 us to about 1 s (each bucket spans 9 %), so
// percentiles come out within one bucket's width. Values below 1 us land in the first bucket,
// values past the last in the last; the count, the sum and the exact maximum are kept beside.
#pragma once

#include "phri/core/wall_clock.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <vector>

namespace phri {

class LatencyHistogram {
 public:
  static constexpr int kPerOctave = 8;
  static constexpr int kBuckets = 20 * kPerOctave;  // 1 us .. 2^20 us

  // Bucket k holds [lower(k), lower(k + 1)) us.
  static double lowerUs(int k) { return std::exp2(static_cast<double>(k) / kPerOctave); }
  static int bucketOf(double us) {
    if (!(us >= 1.0)) return 0;  // also NaN and negative (a clock step)
    return std::min(kBuckets - 1, static_cast<int>(std::log2(us) * kPerOctave));
  }

  void record(double us) {
    buckets_[static_cast<std::size_t>(bucketOf(us))].fetch_add(1, std::memory_order_relaxed);
    count_.fetch_add(1, std::memory_order_relaxed);
    const auto ns = static_cast<std::uint64_t>(std::max(0.0, us) * 1e3);
    sum_ns_.fetch_add(ns, std::memory_order_relaxed);
    std::uint64_t m = max_ns_.load(std::memory_order_relaxed);
    while (ns > m) {
      if (max_ns_.compare_exchange_weak(m, ns, std::memory_order_relaxed)) {
        // When the worst one happened (wall clock), to line it up with the run's other events.
        max_at_ns_.store(wallNs(), std::memory_order_relaxed);
        break;
      }
    }
  }

  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }
  double maxUs() const { return max_ns_.load(std::memory_order_relaxed) * 1e-3; }
  double sumUs() const { return sum_ns_.load(std::memory_order_relaxed) * 1e-3; }
  double maxAtSeconds() const { return max_at_ns_.load(std::memory_order_relaxed) * 1e-9; }  // wall clock; 0: none
  std::uint64_t bucket(int k) const { return buckets_[static_cast<std::size_t>(k)].load(std::memory_order_relaxed); }

 private:
  std::array<std::atomic<std::uint64_t>, kBuckets> buckets_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_ns_{0};
  std::atomic<std::uint64_t> max_ns_{0};
  std::atomic<std::int64_t> max_at_ns_{0};
};

// A histogram as counts (from a LatencyHistogram, or as it came over the wire): percentiles are the
// upper edge of the bucket that holds them, never above the exact maximum.
struct LatencySummary {
  std::uint64_t count = 0;
  double max_us = 0;
  double sum_us = 0;
  double max_at_s = 0;  // wall clock (s since the epoch) of the maximum; 0: unknown
  std::vector<std::uint64_t> buckets;  // LatencyHistogram::kBuckets entries, or empty when count is 0

  static LatencySummary of(const LatencyHistogram& h) {
    LatencySummary s;
    s.buckets.resize(LatencyHistogram::kBuckets);
    for (int k = 0; k < LatencyHistogram::kBuckets; ++k) s.buckets[static_cast<std::size_t>(k)] = h.bucket(k);
    for (auto b : s.buckets) s.count += b;  // the buckets' own total: consistent with the percentiles
    s.max_us = h.maxUs();
    s.sum_us = h.sumUs();
    s.max_at_s = h.maxAtSeconds();
    return s;
  }
  // q in [0, 1]; 0 when empty.
  double percentileUs(double q) const {
    if (count == 0) return 0;
    const double want = std::clamp(q, 0.0, 1.0) * static_cast<double>(count);
    std::uint64_t cum = 0;
    for (std::size_t k = 0; k < buckets.size(); ++k) {
      cum += buckets[k];
      if (static_cast<double>(cum) >= want && cum > 0)  // the last bucket is open-ended
        return k + 1 == buckets.size() ? max_us : std::min(max_us, LatencyHistogram::lowerUs(static_cast<int>(k) + 1));
    }
    return max_us;
  }
  double meanUs() const { return count ? sum_us / static_cast<double>(count) : 0; }
  // Adds another summary's counts (two processes' views of one stream, or successive runs).
  void merge(const LatencySummary& o) {
    if (o.count == 0) return;
    if (buckets.empty()) buckets.assign(o.buckets.size(), 0);
    for (std::size_t k = 0; k < std::min(buckets.size(), o.buckets.size()); ++k) buckets[k] += o.buckets[k];
    count += o.count;
    sum_us += o.sum_us;
    if (o.max_us > max_us) max_us = o.max_us, max_at_s = o.max_at_s;
  }
};

}  // namespace phri
