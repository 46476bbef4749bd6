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
  const auto sum = [&](double dds, double can) { return dds_per_rtt * dds + can_per_rtt * can; };
  return {sum(dds_rtt.p50_us, can_rtt.p50_us), sum(dds_rtt.p99_us, can_rtt.p99_us),
          sum(dds_rtt.p99_9_us, can_rtt.p99_9_us), sum(dds_rtt.max_us, can_rtt.max_us)};
}

Percentiles OverheadRatio(const Percentiles& loop, const Percentiles& bare) {
  if (!(bare.p50_us > 0.0 && bare.p99_us > 0.0)) {
    throw std::invalid_argument("overhead ratio: the bare loop is not positive");
  }
  const auto ratio = [](double a, double b) { return b > 0.0 ? a / b : 0.0; };
  return {loop.p50_us / bare.p50_us, loop.p99_us / bare.p99_us, ratio(loop.p99_9_us, bare.p99_9_us),
          ratio(loop.max_us, bare.max_us)};
}

Percentiles Scaled(const Percentiles& p, double factor) {
  return {p.p50_us * factor, p.p99_us * factor, p.p99_9_us * factor, p.max_us * factor};
}

Percentiles FromSummaryJson(const nlohmann::json& s, const std::string& what) {
  if (!s.is_object() || !s.contains("p50") || !s.contains("p99") || !s.contains("count")) {
    throw std::runtime_error(what + ": not a latency summary (count, p50, p99)");
  }
  if (s.at("count").get<double>() <= 0) throw std::runtime_error(what + ": no samples");
  return {s.at("p50").get<double>(), s.at("p99").get<double>(), s.value("p99_9", 0.0),
          s.value("max", 0.0)};
}

nlohmann::json ToJson(const Percentiles& p) {
  return {{"p50", p.p50_us}, {"p99", p.p99_us}, {"p99_9", p.p99_9_us}, {"max", p.max_us}};
}

void PrintFiguresHeader(std::ostream& os) {
  char line[160];
  std::snprintf(line, sizeof line, "  %-40s %9s %9s %9s %9s\n", "", "p50", "p99", "p99.9", "max");
  os << line;
}

void PrintFiguresRow(std::ostream& os, const std::string& name, const Percentiles& p,
                     const std::string& note) {
  char line[240];
  std::snprintf(line, sizeof line, "  %-40s %9.1f %9.1f %9.1f %9.1f  %s\n", name.c_str(), p.p50_us,
                p.p99_us, p.p99_9_us, p.max_us, note.c_str());
  os << line;
}

}  // namespace hgv::latency
