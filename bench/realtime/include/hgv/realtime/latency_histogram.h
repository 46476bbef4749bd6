#pragma once
// Log-linear (HDR-style) histogram of durations in ns. Values below 2*kSubBuckets are counted
// exactly; above, each power of two [2^e, 2^(e+1)) is split into kSubBuckets equal buckets, so a
// bucket's width is at most 1/kSubBuckets of its lower bound (0.78 % for 128). A percentile is
// reported as the midpoint of its bucket, clamped to [min, max]: its relative error is at most
// kMaxRelativeError = 1/(2*kSubBuckets) (0.39 %) of the exact nearest-rank value.
// Record() is O(1) and never allocates (the bucket array is allocated once, at construction);
// count, min, max and sum are exact.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace hgv::realtime {

struct LatencySummary {
  uint64_t count = 0;
  int64_t min_ns = 0;
  int64_t p50_ns = 0;
  int64_t p90_ns = 0;
  int64_t p99_ns = 0;
  int64_t p99_9_ns = 0;
  int64_t max_ns = 0;
  double mean_ns = 0.0;
};

class LatencyHistogram {
 public:
  static constexpr int kSubBucketBits = 7;
  static constexpr int64_t kSubBuckets = int64_t{1} << kSubBucketBits;
  static constexpr double kMaxRelativeError = 0.5 / static_cast<double>(kSubBuckets);

  LatencyHistogram();

  // A negative duration (clock misuse, or stamps from two hosts) is counted as 0 and in
  // negative_count(), so it shows in the report instead of vanishing.
  void Record(int64_t value_ns);
  void RecordN(int64_t value_ns, uint64_t n);
  void Merge(const LatencyHistogram& other);
  void Reset();

  uint64_t count() const { return count_; }
  uint64_t negative_count() const { return negative_; }
  int64_t min_ns() const { return count_ ? min_ : 0; }
  int64_t max_ns() const { return count_ ? max_ : 0; }
  double mean_ns() const;
  // Nearest-rank percentile, p in [0, 100]: the value of the sample of rank ceil(p/100*count)
  // (at least 1), within kMaxRelativeError; ranks 1 and count give min and max exactly. 0 for an
  // empty histogram. Throws std::invalid_argument for p outside [0, 100].
  int64_t ValueAtPercentile(double p) const;
  LatencySummary Summary() const;

  // Bucket layout, exposed for dumps and plots.
  static int BucketIndex(int64_t value_ns);
  static int64_t BucketLow(int index);   // smallest value in the bucket
  static int64_t BucketHigh(int index);  // largest value in the bucket
  static int BucketCount();
  uint64_t CountAt(int index) const { return buckets_[static_cast<size_t>(index)]; }

 private:
  std::vector<uint64_t> buckets_;
  uint64_t count_ = 0;
  uint64_t negative_ = 0;
  int64_t min_ = 0;
  int64_t max_ = 0;
  // Sum in long double: 1e9 samples of 1 s still sum exactly enough for a mean.
  long double sum_ = 0.0L;
};

}  // namespace hgv::realtime
