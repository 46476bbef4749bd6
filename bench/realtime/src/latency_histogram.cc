#include "hgv/realtime/latency_histogram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace hgv::realtime {
namespace {

constexpr int kTopExponent = 62;  // int64 values are < 2^63

int Log2Floor(uint64_t v) {
  return 63 - __builtin_clzll(v);
}

}  // namespace

int LatencyHistogram::BucketCount() {
  // Indices [0, 2*kSubBuckets) are exact; each exponent above kSubBucketBits adds kSubBuckets.
  return static_cast<int>((kTopExponent - kSubBucketBits + 2) * kSubBuckets);
}

int LatencyHistogram::BucketIndex(int64_t value_ns) {
  if (value_ns < kSubBuckets) return static_cast<int>(value_ns < 0 ? 0 : value_ns);
  const int e = Log2Floor(static_cast<uint64_t>(value_ns));
  const int shift = e - kSubBucketBits;
  const int64_t mantissa = value_ns >> shift;  // in [kSubBuckets, 2*kSubBuckets)
  return static_cast<int>(shift * kSubBuckets + mantissa);
}

int64_t LatencyHistogram::BucketLow(int index) {
  if (index < 2 * kSubBuckets) return index;
  const int shift = static_cast<int>(index / kSubBuckets) - 1;
  const int64_t mantissa = index % kSubBuckets + kSubBuckets;
  return mantissa << shift;
}

int64_t LatencyHistogram::BucketHigh(int index) {
  if (index < 2 * kSubBuckets) return index;
  const int shift = static_cast<int>(index / kSubBuckets) - 1;
  const int64_t mantissa = index % kSubBuckets + kSubBuckets;
  // The top bucket's end is INT64_MAX; (mantissa+1)<<shift would overflow there.
  if (mantissa == 2 * kSubBuckets - 1 && shift + kSubBucketBits + 1 >= 63) {
    return std::numeric_limits<int64_t>::max();
  }
  return ((mantissa + 1) << shift) - 1;
}

LatencyHistogram::LatencyHistogram() : buckets_(static_cast<size_t>(BucketCount()), 0) {}

void LatencyHistogram::Record(int64_t value_ns) {
  RecordN(value_ns, 1);
}

void LatencyHistogram::RecordN(int64_t value_ns, uint64_t n) {
  if (n == 0) return;
  if (value_ns < 0) {
    negative_ += n;
    value_ns = 0;
  }
  buckets_[static_cast<size_t>(BucketIndex(value_ns))] += n;
  if (count_ == 0) {
    min_ = max_ = value_ns;
  } else {
    min_ = std::min(min_, value_ns);
    max_ = std::max(max_, value_ns);
  }
  count_ += n;
  sum_ += static_cast<long double>(value_ns) * static_cast<long double>(n);
}

void LatencyHistogram::Merge(const LatencyHistogram& other) {
  if (other.count_ == 0) return;
  for (size_t i = 0; i < buckets_.size(); ++i) buckets_[i] += other.buckets_[i];
  if (count_ == 0) {
    min_ = other.min_;
    max_ = other.max_;
  } else {
    min_ = std::min(min_, other.min_);
    max_ = std::max(max_, other.max_);
  }
  count_ += other.count_;
  negative_ += other.negative_;
  sum_ += other.sum_;
}

void LatencyHistogram::Reset() {
  std::fill(buckets_.begin(), buckets_.end(), 0);
  count_ = negative_ = 0;
  min_ = max_ = 0;
  sum_ = 0.0L;
}

double LatencyHistogram::mean_ns() const {
  return count_ ? static_cast<double>(sum_ / static_cast<long double>(count_)) : 0.0;
}

int64_t LatencyHistogram::ValueAtPercentile(double p) const {
  if (!(p >= 0.0 && p <= 100.0)) {
    throw std::invalid_argument("LatencyHistogram: percentile " + std::to_string(p) +
                                " outside [0, 100]");
  }
  if (count_ == 0) return 0;
  // The tolerance keeps 99.9 % of 1000 at rank 999 despite 0.999*1000 = 999.0000000000001.
  const double exact_rank = p / 100.0 * static_cast<double>(count_);
  uint64_t rank = static_cast<uint64_t>(std::ceil(exact_rank - 1e-9));
  rank = std::clamp<uint64_t>(rank, 1, count_);
  // The extremes are known exactly.
  if (rank == 1) return min_;
  if (rank == count_) return max_;
  uint64_t seen = 0;
  for (size_t i = 0; i < buckets_.size(); ++i) {
    seen += buckets_[i];
    if (seen >= rank) {
      const int idx = static_cast<int>(i);
      const int64_t low = BucketLow(idx);
      const int64_t mid = low + (BucketHigh(idx) - low) / 2;
      return std::clamp(mid, min_, max_);
    }
  }
  return max_;
}

LatencySummary LatencyHistogram::Summary() const {
  LatencySummary s;
  s.count = count_;
  s.min_ns = min_ns();
  s.max_ns = max_ns();
  s.mean_ns = mean_ns();
  s.p50_ns = ValueAtPercentile(50.0);
  s.p90_ns = ValueAtPercentile(90.0);
  s.p99_ns = ValueAtPercentile(99.0);
  s.p99_9_ns = ValueAtPercentile(99.9);
  return s;
}

}  // namespace hgv::realtime
