// The delay line of the bench's link emulator, driven by given times (the injected clock): each
// frame is released exactly its arrival plus the delay, in order, its bytes intact; the loss
// pattern depends only on the seed and the order of arrival, and its rate is right; a full ring
// drops and counts the newcomers; the lateness is what the sender was late by.
#include "hgv/link/delay_line.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace hgv::link {
namespace delay_line_test {

std::vector<std::uint8_t> Frame(std::uint32_t id, std::size_t bytes = 64) {
  std::vector<std::uint8_t> f(bytes);
  for (std::size_t i = 0; i < bytes; ++i) f[i] = static_cast<std::uint8_t>(id * 7 + i);
  return f;
}

TEST(DelayLine, ReleasesEachFrameAtItsArrivalPlusTheDelayInOrder) {
  const std::int64_t delay = 200000;  // 0.2 ms
  DelayLine line(delay, 0.0, 1, 16);
  const std::int64_t arrivals[] = {1000, 1000, 5001, 170000, 999999};
  for (std::uint32_t i = 0; i < 5; ++i) {
    const auto f = Frame(i, 60 + i);
    ASSERT_TRUE(line.Push(arrivals[i], f.data(), f.size()));
  }
  EXPECT_EQ(line.depth(), 5u);
  for (std::uint32_t i = 0; i < 5; ++i) {
    ASSERT_FALSE(line.empty());
    const DelayLine::Frame out = line.front();
    EXPECT_EQ(out.release_ns, arrivals[i] + delay) << i;
    const auto expected = Frame(i, 60 + i);
    ASSERT_EQ(out.bytes, expected.size());
    EXPECT_TRUE(std::equal(expected.begin(), expected.end(), out.data)) << i;
    line.Pop(out.release_ns + 1000 * i);  // sent i us late
  }
  EXPECT_TRUE(line.empty());
  EXPECT_EQ(line.counters().frames_in, 5u);
  EXPECT_EQ(line.counters().frames_out, 5u);
  EXPECT_EQ(line.counters().max_queue_depth, 5u);
  EXPECT_EQ(line.lateness().count(), 5u);
  EXPECT_EQ(line.lateness().max_ns(), 4000);
  EXPECT_EQ(line.lateness().min_ns(), 0);
}

TEST(DelayLine, ZeroDelayReleasesAtArrival) {
  DelayLine line(0, 0.0, 1, 4);
  const auto f = Frame(3);
  ASSERT_TRUE(line.Push(42, f.data(), f.size()));
  EXPECT_EQ(line.front().release_ns, 42);
}

// Which of n frames (by order of arrival) a line with this seed loses.
std::vector<std::uint32_t> Lost(std::uint64_t seed, double loss_pct, std::uint32_t n) {
  DelayLine line(1000, loss_pct, seed, 8);
  std::vector<std::uint32_t> lost;
  const auto f = Frame(0);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!line.Push(i, f.data(), f.size())) lost.push_back(i);
    while (!line.empty()) line.Pop(line.front().release_ns);
  }
  EXPECT_EQ(line.counters().dropped_loss, lost.size());
  EXPECT_EQ(line.counters().dropped_overflow, 0u);
  return lost;
}

TEST(DelayLine, LossPatternIsTheSeedsAndItsRateIsRight) {
  const std::uint32_t n = 100000;
  const std::vector<std::uint32_t> a = Lost(7, 10.0, n);
  EXPECT_EQ(a, Lost(7, 10.0, n)) << "the same seed must lose the same frames";
  EXPECT_NE(a, Lost(8, 10.0, n)) << "another seed, another pattern";
  // Binomial(n, 0.1): mean 10000, sigma 94.9; 4 sigma is 380.
  const double sigma = std::sqrt(n * 0.1 * 0.9);
  EXPECT_LT(std::abs(static_cast<double>(a.size()) - n * 0.1), 4 * sigma) << a.size();
  // Independent frames: losses of two frames in a row as often as 0.1 * 0.1 of pairs.
  std::size_t pairs = 0;
  for (std::size_t i = 1; i < a.size(); ++i) pairs += a[i] == a[i - 1] + 1;
  const double p2 = 0.01 * (n - 1);
  EXPECT_LT(std::abs(static_cast<double>(pairs) - p2), 4 * std::sqrt(p2 * 0.99)) << pairs;
  EXPECT_TRUE(Lost(7, 0.0, 1000).empty());
  EXPECT_EQ(Lost(7, 100.0, 1000).size(), 1000u);
}

TEST(DelayLine, AFullRingDropsAndCountsNewFramesAndKeepsTheQueued) {
  DelayLine line(1000000, 0.0, 1, 3);
  for (std::uint32_t i = 0; i < 5; ++i) {
    const auto f = Frame(i);
    EXPECT_EQ(line.Push(10 * i, f.data(), f.size()), i < 3) << i;
  }
  EXPECT_EQ(line.counters().dropped_overflow, 2u);
  EXPECT_EQ(line.counters().frames_in, 5u);
  EXPECT_EQ(line.counters().max_queue_depth, 3u);
  // The first three wait, then the ring takes new ones again: order kept across the wrap.
  line.Pop(line.front().release_ns);
  const auto f5 = Frame(5);
  ASSERT_TRUE(line.Push(100, f5.data(), f5.size()));
  const std::int64_t expect[] = {1000010, 1000020, 1000100};
  for (std::int64_t release : expect) {
    EXPECT_EQ(line.front().release_ns, release);
    line.Pop(release);
  }
  EXPECT_TRUE(line.empty());
}

TEST(DelayLine, OversizeFramesAndBadParametersAreRefused) {
  DelayLine line(0, 0.0, 1, 4, 100);
  const auto big = Frame(1, 101);
  EXPECT_FALSE(line.Push(0, big.data(), big.size()));
  EXPECT_EQ(line.counters().dropped_oversize, 1u);
  EXPECT_THROW(DelayLine(-1, 0.0, 1), std::invalid_argument);
  EXPECT_THROW(DelayLine(0, 100.5, 1), std::invalid_argument);
  EXPECT_THROW(DelayLine(0, 0.0, 1, 0), std::invalid_argument);
}

}  // namespace delay_line_test
}  // namespace hgv::link
