// The NTP-style offset of one host's clock against another's from four timestamps: the exchange
// with the smallest round trip counts, and the true offset lies within half its round trip.
#include <gtest/gtest.h>

#include "hgv/launcher/clock_offset.h"

namespace hgv::launcher {
namespace clock_offset_test {

// An exchange against a clock ahead by `offset_ns`, with one-way delays `out_ns` and `back_ns` and
// `hold_ns` spent in the responder.
Exchange Make(std::int64_t t1, std::int64_t offset_ns, std::int64_t out_ns, std::int64_t hold_ns,
              std::int64_t back_ns) {
  const std::int64_t t2 = t1 + out_ns + offset_ns;
  return {t1, t2, t2 + hold_ns, t1 + out_ns + hold_ns + back_ns};
}

TEST(ClockOffset, SymmetricDelaysGiveTheOffsetExactly) {
  const ClockOffset o = BestExchange({Make(1000, 5000, 40000, 3000, 40000)});
  ASSERT_TRUE(o.measured);
  EXPECT_DOUBLE_EQ(o.offset_us, 5.0);
  EXPECT_DOUBLE_EQ(o.rtt_us, 80.0);  // the responder's hold does not count
  EXPECT_DOUBLE_EQ(o.uncertainty_us, 40.0);
}

TEST(ClockOffset, TheShortestRoundTripWinsAndBoundsTheError) {
  // Asymmetric queueing in the slow exchanges; the fast one is nearly symmetric.
  const ClockOffset o =
      BestExchange({Make(0, -7000, 300000, 1000, 20000), Make(1000000, -7000, 12000, 1000, 10000),
                    Make(2000000, -7000, 20000, 1000, 250000)});
  EXPECT_DOUBLE_EQ(o.rtt_us, 22.0);
  EXPECT_DOUBLE_EQ(o.offset_us, -7.0 + 1.0);  // (12 - 10) / 2 us of asymmetry
  EXPECT_LE(std::abs(o.offset_us - -7.0), o.uncertainty_us);
  EXPECT_EQ(o.exchanges, 3);
}

TEST(ClockOffset, NoAnswerIsNotAMeasurement) {
  const ClockOffset o = BestExchange({});
  EXPECT_FALSE(o.measured);
  EXPECT_EQ(o.note, "no answer");
}

TEST(ClockOffset, BeforeAndAfterAreCombinedWithTheirDrift) {
  ClockOffset b{"sim", true, 2.0, 10.0, 20.0, 200, ""};
  ClockOffset a{"sim", true, 6.0, 12.0, 24.0, 200, ""};
  ClockOffset remote{"target", false, 0, 0, 0, 0, "remote host"};
  const nlohmann::json j = ClockOffsetsJson({b, remote}, {a, remote});
  EXPECT_DOUBLE_EQ(j["hosts"]["sim"]["offset_us"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(j["hosts"]["sim"]["uncertainty_us"].get<double>(), 12.0 + 2.0);
  EXPECT_FALSE(j["hosts"]["target"].contains("offset_us"));
  const auto c = CorrectionsNs(j);
  EXPECT_EQ(c.at("sim"), 4000);
  EXPECT_EQ(c.count("target"), 0u);
}

}  // namespace clock_offset_test
}  // namespace hgv::launcher
