#pragma once
// The latency benchmark's arithmetic: the bench's loop against its bare hops. One loop step
// crosses DDS three times (measurement, command, feedback) and CAN twice (command frame, feedback
// frame); a bare DDS round trip is two DDS hops and a bare CAN round trip two CAN hops, so
//   bare loop = 1.5 x DDS round trip + 1 x CAN round trip,
// taken percentile by percentile (p50 with p50, p99 with p99: the sum of p99s is an upper
// figure for the p99 of the sum, so the ratio errs on the low side). overhead = loop / bare:
// what the bench adds on top of its transports (plant, controller and servo steps, bridge
// coding, scheduling, cross-process wake-ups). Microseconds throughout.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace hgv::latency {

struct Percentiles {
  double p50_us = 0.0;
  double p99_us = 0.0;
  double p99_9_us = 0.0;  // 0: not known
  double max_us = 0.0;    // 0: not known
};

inline constexpr double kDdsHopsPerLoop = 3.0;
inline constexpr double kCanHopsPerLoop = 2.0;

// Throws std::invalid_argument if a round trip's p50 or p99 is not positive (nothing was
// measured). p99.9 and max are summed the same way (an upper figure).
Percentiles BareLoop(const Percentiles& dds_rtt, const Percentiles& can_rtt);
// Column by column; a column whose denominator is 0 (not known) is 0.
Percentiles OverheadRatio(const Percentiles& loop, const Percentiles& bare);
// Each column times `factor` (half a round trip: one hop).
Percentiles Scaled(const Percentiles& p, double factor);

// p50, p99 (required), p99_9 and max (if present) of a latency.json summary object
// ({"count", "p50", "p99", "p99_9", "max", ...}).
Percentiles FromSummaryJson(const nlohmann::json& s, const std::string& what);
nlohmann::json ToJson(const Percentiles& p);

// One row of the benchmark's table: p50, p99, p99.9, max, then `note`.
void PrintFiguresRow(std::ostream& os, const std::string& name, const Percentiles& p,
                     const std::string& note = "");
void PrintFiguresHeader(std::ostream& os);

}  // namespace hgv::latency
