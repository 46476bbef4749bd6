#include "bench_figures.h"

#include <cstdio>
#include <stdexcept>

namespace hgv::latency {

Percentiles BareLoop(const Percentiles& dds_rtt, const Percentiles& can_rtt) {
  if (!(dds_rtt.p50_us > 0.0 && dds_rtt.p99_us > 0.0)) {
    throw std::invalid_argument("bare loop: the DDS round trip was not measured");
  }
  if (!(can_rtt.p50_us > 0.0 && can_rtt.p99_us > 0.0)) {
    throw std::invalid_argument("bare loop: the CAN round trip was not measured");
  }
  const double dds_per_rtt = kDdsHopsPerLoop / 2.0;
  const double can_per_rtt = kCanHopsPerLoop / 2.0;
  return {dds_per_rtt * dds_rtt.p50_us + can_per_rtt * can_rtt.p50_us,
          dds_per_rtt * dds_rtt.p99_us + can_per_rtt * can_rtt.p99_us};
}

Percentiles OverheadRatio(const Percentiles& loop, const Percentiles& bare) {
  if (!(bare.p50_us > 0.0 && bare.p99_us > 0.0)) {
    throw std::invalid_argument("overhead ratio: the bare loop is not positive");
  }
  return {loop.p50_us / bare.p50_us, loop.p99_us / bare.p99_us};
}

Percentiles FromSummaryJson(const nlohmann::json& s, const std::string& what) {
  if (!s.is_object() || !s.contains("p50") || !s.contains("p99") || !s.contains("count")) {
    throw std::runtime_error(what + ": not a latency summary (count, p50, p99)");
  }
  if (s.at("count").get<double>() <= 0) throw std::runtime_error(what + ": no samples");
  return {s.at("p50").get<double>(), s.at("p99").get<double>()};
}

void PrintFiguresRow(std::ostream& os, const std::string& name, const Percentiles& p,
                     const std::string& note) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-34s %10.1f %10.1f  %s\n", name.c_str(), p.p50_us, p.p99_us,
                note.c_str());
  os << line;
}

}  // namespace hgv::latency
