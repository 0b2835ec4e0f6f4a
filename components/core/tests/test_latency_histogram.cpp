#include "phri/core/latency_histogram.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

namespace {
using phri::LatencyHistogram;
using phri::LatencySummary;

TEST(LatencyHistogram, BucketsAreEighthOctaves) {
  EXPECT_EQ(LatencyHistogram::bucketOf(1.0), 0);
  EXPECT_EQ(LatencyHistogram::bucketOf(2.0), 8);
  EXPECT_EQ(LatencyHistogram::bucketOf(1.99), 7);
  EXPECT_EQ(LatencyHistogram::bucketOf(1024.0), 80);
  // Below 1 us, negative (a clock step) and NaN land in the first bucket; past 2^20 us in the last.
  EXPECT_EQ(LatencyHistogram::bucketOf(0.2), 0);
  EXPECT_EQ(LatencyHistogram::bucketOf(-5.0), 0);
  EXPECT_EQ(LatencyHistogram::bucketOf(std::nan("")), 0);
  EXPECT_EQ(LatencyHistogram::bucketOf(1e9), LatencyHistogram::kBuckets - 1);
  for (int k = 0; k < LatencyHistogram::kBuckets; ++k) {
    EXPECT_EQ(LatencyHistogram::bucketOf(LatencyHistogram::lowerUs(k) * 1.0001), k);
    EXPECT_NEAR(LatencyHistogram::lowerUs(k + 1) / LatencyHistogram::lowerUs(k), std::exp2(1.0 / 8), 1e-12);
  }
}

// Property: for any seeded sample set, each percentile from the histogram lies within one bucket
// above the exact order statistic (the maximum past the range), never above the exact maximum.
TEST(LatencyHistogram, PercentilesWithinOneBucketOfTheExactOnes) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937 rng(seed);
    std::lognormal_distribution<double> d(std::log(100.0 * seed), 0.3 + 0.1 * seed);
    LatencyHistogram h;
    std::vector<double> v(5000);
    for (auto& x : v) h.record(x = d(rng));
    std::sort(v.begin(), v.end());
    const LatencySummary s = LatencySummary::of(h);
    ASSERT_EQ(s.count, v.size());
    EXPECT_NEAR(s.max_us, v.back(), 1e-3);
    for (double q : {0.5, 0.9, 0.99, 0.999}) {
      const double exact = v[static_cast<std::size_t>(std::ceil(q * v.size())) - 1];
      const double got = s.percentileUs(q);
      EXPECT_GE(got, exact * (1 - 1e-9)) << "seed " << seed << " q " << q;
      if (exact < LatencyHistogram::lowerUs(LatencyHistogram::kBuckets - 1))
        EXPECT_LE(got, std::max(1.0, exact) * std::exp2(1.0 / 8) + 1e-9) << "seed " << seed << " q " << q;
      else  // in the open-ended last bucket: the exact maximum
        EXPECT_EQ(got, s.max_us) << "seed " << seed << " q " << q;
      EXPECT_LE(got, s.max_us);
    }
  }
}

TEST(LatencyHistogram, EmptyAndMerged) {
  LatencySummary empty;
  EXPECT_EQ(empty.percentileUs(0.99), 0.0);
  EXPECT_EQ(empty.meanUs(), 0.0);
  LatencyHistogram a, b;
  for (int i = 0; i < 100; ++i) a.record(10), b.record(1000);
  LatencySummary s = LatencySummary::of(a);
  s.merge(LatencySummary::of(b));
  s.merge(LatencySummary{});
  EXPECT_EQ(s.count, 200u);
  EXPECT_NEAR(s.meanUs(), 505, 1e-6);
  EXPECT_NEAR(s.max_us, 1000, 1e-9);
  EXPECT_LE(s.percentileUs(0.5), 10 * std::exp2(1.0 / 8));
  EXPECT_NEAR(s.percentileUs(0.99), 1000, 1e-9);  // capped by the exact maximum
}

// Two threads recording at once lose no count (the listener and a loop share one).
TEST(LatencyHistogram, ConcurrentRecordsAllCounted) {
  LatencyHistogram h;
  auto fill = [&h](double us) {
    for (int i = 0; i < 100000; ++i) h.record(us + i % 7);
  };
  std::thread t1(fill, 50.0), t2(fill, 5000.0);
  t1.join(), t2.join();
  const LatencySummary s = LatencySummary::of(h);
  EXPECT_EQ(s.count, 200000u);
  EXPECT_EQ(h.count(), 200000u);
  EXPECT_NEAR(s.max_us, 5006, 1e-6);
}
}  // namespace
