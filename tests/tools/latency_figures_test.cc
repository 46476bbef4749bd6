// The latency benchmark's arithmetic (bench/tools/latency/bench_figures.h) against hand computation.

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "bench_figures.h"

namespace hgv::latency {
namespace latency_figures_test {

TEST(LatencyFigures, BareLoopIsThreeDdsHopsAndTwoCanHops) {
  // DDS rtt 200/400 us -> one hop 100/200 us, x3 = 300/600; CAN rtt 60/150 us = its two hops.
  const Percentiles bare = BareLoop({200.0, 400.0}, {60.0, 150.0});
  EXPECT_DOUBLE_EQ(bare.p50_us, 360.0);
  EXPECT_DOUBLE_EQ(bare.p99_us, 750.0);
}

TEST(LatencyFigures, TailColumnsAddUpTheSameWayAndUnknownOnesGiveNoRatio) {
  const Percentiles bare = BareLoop({200.0, 400.0, 600.0, 1000.0}, {60.0, 150.0, 200.0, 300.0});
  EXPECT_DOUBLE_EQ(bare.p99_9_us, 1.5 * 600.0 + 200.0);
  EXPECT_DOUBLE_EQ(bare.max_us, 1.5 * 1000.0 + 300.0);
  const Percentiles r = OverheadRatio({720.0, 1500.0, 2200.0, 0.0}, bare);
  EXPECT_DOUBLE_EQ(r.p99_9_us, 2200.0 / 1100.0);
  EXPECT_DOUBLE_EQ(r.max_us, 0.0);
  const Percentiles none = OverheadRatio({1.0, 1.0, 1.0, 1.0}, {1.0, 1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(none.p99_9_us, 0.0);
  const Percentiles hop = Scaled({200.0, 400.0, 600.0, 1000.0}, 0.5);
  EXPECT_DOUBLE_EQ(hop.p50_us, 100.0);
  EXPECT_DOUBLE_EQ(hop.max_us, 500.0);
}

TEST(LatencyFigures, OverheadIsLoopOverBare) {
  const Percentiles r = OverheadRatio({900.0, 3000.0}, {360.0, 750.0});
  EXPECT_DOUBLE_EQ(r.p50_us, 2.5);
  EXPECT_DOUBLE_EQ(r.p99_us, 4.0);
}

TEST(LatencyFigures, NothingMeasuredIsAnErrorNotARatio) {
  EXPECT_THROW(BareLoop({0.0, 0.0}, {60.0, 150.0}), std::invalid_argument);
  EXPECT_THROW(BareLoop({200.0, 400.0}, {0.0, 150.0}), std::invalid_argument);
  EXPECT_THROW(OverheadRatio({1.0, 1.0}, {0.0, 1.0}), std::invalid_argument);
}

TEST(LatencyFigures, ReadsALatencyJsonSummaryAndRefusesAnEmptyOne) {
  const auto s = nlohmann::json::parse(R"({"count": 5, "p50": 12.5, "p99": 40.0, "max": 41})");
  const Percentiles p = FromSummaryJson(s, "loop_us");
  EXPECT_DOUBLE_EQ(p.p50_us, 12.5);
  EXPECT_DOUBLE_EQ(p.p99_us, 40.0);
  EXPECT_DOUBLE_EQ(p.p99_9_us, 0.0);  // absent: not known
  EXPECT_DOUBLE_EQ(p.max_us, 41.0);
  try {
    FromSummaryJson(nlohmann::json::parse(R"({"count": 0, "p50": 0, "p99": 0})"), "loop_us");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("loop_us"), std::string::npos);
  }
  EXPECT_THROW(FromSummaryJson(nlohmann::json::parse(R"({"p50": 1})"), "x"), std::runtime_error);
}

TEST(LatencyFigures, RowShowsBothPercentiles) {
  std::ostringstream os;
  PrintFiguresRow(os, "bench loop", {123.44, 987.66});
  EXPECT_NE(os.str().find("123.4"), std::string::npos) << os.str();
  EXPECT_NE(os.str().find("987.7"), std::string::npos) << os.str();
}

}  // namespace latency_figures_test
}  // namespace hgv::latency
