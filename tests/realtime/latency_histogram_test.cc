// Percentiles from the histogram against nearest-rank values worked out by hand, and against a
// second implementation (sort a copy, take rank ceil(p/100*n)) for a wide spread of samples.

#include "hgv/realtime/latency_histogram.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace hgv::realtime {
namespace latency_histogram_test {

// The issue asks for <= 1 %; the header promises half a bucket, 1/256.
constexpr double kSpecBound = 0.01;
constexpr double kPromisedBound = 1.0 / 256.0;

void ExpectWithin(int64_t got, int64_t exact, const char* what) {
  const double err = std::abs(static_cast<double>(got - exact));
  EXPECT_LE(err, kPromisedBound * static_cast<double>(exact))
      << what << ": " << got << " vs " << exact;
  EXPECT_LE(err, kSpecBound * static_cast<double>(exact)) << what;
}

int64_t NearestRank(std::vector<int64_t> v, double p) {
  std::sort(v.begin(), v.end());
  const double r = std::ceil(p / 100.0 * static_cast<double>(v.size()) - 1e-9);
  const size_t rank = std::clamp<size_t>(static_cast<size_t>(r), 1, v.size());
  return v[rank - 1];
}

TEST(LatencyHistogram, EmptyReportsZeros) {
  LatencyHistogram h;
  EXPECT_EQ(h.count(), 0u);
  EXPECT_EQ(h.ValueAtPercentile(99.0), 0);
  EXPECT_EQ(h.min_ns(), 0);
  EXPECT_EQ(h.max_ns(), 0);
}

TEST(LatencyHistogram, ConstantInputGivesThatValueAtEveryPercentile) {
  LatencyHistogram h;
  for (int i = 0; i < 10000; ++i) h.Record(123456);
  const LatencySummary s = h.Summary();
  EXPECT_EQ(s.count, 10000u);
  EXPECT_EQ(s.min_ns, 123456);
  EXPECT_EQ(s.p50_ns, 123456);
  EXPECT_EQ(s.p90_ns, 123456);
  EXPECT_EQ(s.p99_ns, 123456);
  EXPECT_EQ(s.p99_9_ns, 123456);
  EXPECT_EQ(s.max_ns, 123456);
  EXPECT_DOUBLE_EQ(s.mean_ns, 123456.0);
}

TEST(LatencyHistogram, SmallValuesAreExact) {
  // 0..255 once each: rank r holds value r-1. p50: rank 128 -> 127; p90: ceil(230.4) = 231 ->
  // 230; p99: ceil(253.44) = 254 -> 253; p99.9: ceil(255.744) = 256 -> 255.
  LatencyHistogram h;
  for (int v = 0; v < 256; ++v) h.Record(v);
  EXPECT_EQ(h.ValueAtPercentile(50.0), 127);
  EXPECT_EQ(h.ValueAtPercentile(90.0), 230);
  EXPECT_EQ(h.ValueAtPercentile(99.0), 253);
  EXPECT_EQ(h.ValueAtPercentile(99.9), 255);
  EXPECT_EQ(h.ValueAtPercentile(0.0), 0);
  EXPECT_EQ(h.ValueAtPercentile(100.0), 255);
  EXPECT_DOUBLE_EQ(h.mean_ns(), 127.5);
}

TEST(LatencyHistogram, UniformInputWithinErrorBound) {
  // 1..100000 ns once each: the value of rank r is r, so p50 = 50000, p90 = 90000,
  // p99 = 99000, p99.9 = 99900.
  LatencyHistogram h;
  for (int64_t v = 1; v <= 100000; ++v) h.Record(v);
  ExpectWithin(h.ValueAtPercentile(50.0), 50000, "p50");
  ExpectWithin(h.ValueAtPercentile(90.0), 90000, "p90");
  ExpectWithin(h.ValueAtPercentile(99.0), 99000, "p99");
  ExpectWithin(h.ValueAtPercentile(99.9), 99900, "p99.9");
  EXPECT_EQ(h.min_ns(), 1);
  EXPECT_EQ(h.max_ns(), 100000);
  EXPECT_DOUBLE_EQ(h.mean_ns(), 50000.5);
}

TEST(LatencyHistogram, TwoPointDistribution) {
  // 900 x 1 us and 100 x 1 ms: ranks 1..900 are 1000 ns, 901..1000 are 1e6 ns.
  // p50 (rank 500), p90 (rank 900) -> 1000; p99 (rank 990), p99.9 (rank 999) -> 1e6.
  LatencyHistogram h;
  h.RecordN(1000, 900);
  h.RecordN(1'000'000, 100);
  ExpectWithin(h.ValueAtPercentile(50.0), 1000, "p50");
  ExpectWithin(h.ValueAtPercentile(90.0), 1000, "p90");
  ExpectWithin(h.ValueAtPercentile(90.1), 1'000'000, "p90.1");  // rank 901
  ExpectWithin(h.ValueAtPercentile(99.0), 1'000'000, "p99");
  ExpectWithin(h.ValueAtPercentile(99.9), 1'000'000, "p99.9");
  EXPECT_EQ(h.count(), 1000u);
  EXPECT_DOUBLE_EQ(h.mean_ns(), (900.0 * 1000 + 100.0 * 1e6) / 1000.0);
}

TEST(LatencyHistogram, MatchesSortedNearestRankOverNineDecades) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> log10_ns(0.0, 9.5);  // 1 ns .. ~3 s, log-uniform
  std::vector<int64_t> values;
  LatencyHistogram h;
  for (int i = 0; i < 200000; ++i) {
    const int64_t v = static_cast<int64_t>(std::pow(10.0, log10_ns(rng)));
    values.push_back(v);
    h.Record(v);
  }
  for (double p : {1.0, 10.0, 25.0, 50.0, 75.0, 90.0, 99.0, 99.9, 99.99, 100.0}) {
    ExpectWithin(h.ValueAtPercentile(p), NearestRank(values, p), "random");
  }
  EXPECT_EQ(h.min_ns(), *std::min_element(values.begin(), values.end()));
  EXPECT_EQ(h.max_ns(), *std::max_element(values.begin(), values.end()));
}

TEST(LatencyHistogram, BucketsTileTheRangeWithBoundedWidth) {
  int64_t expected_low = 0;
  for (int i = 0; i < LatencyHistogram::BucketCount(); ++i) {
    const int64_t low = LatencyHistogram::BucketLow(i);
    const int64_t high = LatencyHistogram::BucketHigh(i);
    ASSERT_EQ(low, expected_low) << "gap or overlap before bucket " << i;
    ASSERT_GE(high, low);
    // width <= low/128 (or 1 in the exact range)
    ASSERT_LE(static_cast<double>(high - low + 1), std::max(1.0, static_cast<double>(low) / 128.0))
        << "bucket " << i;
    ASSERT_EQ(LatencyHistogram::BucketIndex(low), i);
    ASSERT_EQ(LatencyHistogram::BucketIndex(high), i);
    if (high == std::numeric_limits<int64_t>::max()) {
      EXPECT_EQ(i, LatencyHistogram::BucketCount() - 1);
      break;
    }
    expected_low = high + 1;
  }
  EXPECT_EQ(LatencyHistogram::BucketHigh(LatencyHistogram::BucketCount() - 1),
            std::numeric_limits<int64_t>::max());
}

TEST(LatencyHistogram, HugeValuesAreCountedAndMaxIsExact) {
  LatencyHistogram h;
  h.Record(std::numeric_limits<int64_t>::max());
  h.Record(1);
  EXPECT_EQ(h.max_ns(), std::numeric_limits<int64_t>::max());
  EXPECT_EQ(h.ValueAtPercentile(100.0), std::numeric_limits<int64_t>::max());
}

TEST(LatencyHistogram, MergeEqualsRecordingTheUnion) {
  LatencyHistogram a, b, both;
  for (int64_t v = 1; v <= 5000; ++v) {
    a.Record(v * 7);
    both.Record(v * 7);
  }
  for (int64_t v = 1; v <= 3000; ++v) {
    b.Record(v * 1001);
    both.Record(v * 1001);
  }
  LatencyHistogram merged;
  merged.Merge(a);
  merged.Merge(LatencyHistogram{});  // an empty one changes nothing
  merged.Merge(b);
  EXPECT_EQ(merged.count(), both.count());
  EXPECT_EQ(merged.min_ns(), 7);
  EXPECT_EQ(merged.max_ns(), 3000 * 1001);
  for (double p : {50.0, 90.0, 99.0, 99.9}) {
    EXPECT_EQ(merged.ValueAtPercentile(p), both.ValueAtPercentile(p)) << p;
  }
  EXPECT_DOUBLE_EQ(merged.mean_ns(), both.mean_ns());
}

TEST(LatencyHistogram, NegativeDurationsAreCountedAsZeroAndFlagged) {
  LatencyHistogram h;
  h.Record(-5);
  h.Record(10);
  EXPECT_EQ(h.negative_count(), 1u);
  EXPECT_EQ(h.min_ns(), 0);
  EXPECT_EQ(h.count(), 2u);
}

TEST(LatencyHistogram, RejectsPercentileOutsideRange) {
  LatencyHistogram h;
  h.Record(1);
  EXPECT_THROW(h.ValueAtPercentile(-0.1), std::invalid_argument);
  EXPECT_THROW(h.ValueAtPercentile(100.1), std::invalid_argument);
  EXPECT_THROW(h.ValueAtPercentile(std::nan("")), std::invalid_argument);
}

TEST(LatencyHistogram, ResetEmptiesIt) {
  LatencyHistogram h;
  h.Record(1000);
  h.Reset();
  EXPECT_EQ(h.count(), 0u);
  h.Record(5);
  EXPECT_EQ(h.min_ns(), 5);
  EXPECT_EQ(h.max_ns(), 5);
}

}  // namespace latency_histogram_test
}  // namespace hgv::realtime
