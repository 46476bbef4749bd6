#include "hgv/link/link_spec.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hgv::link {

namespace {

double Number(const std::string& field, const std::string& what, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || !std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument("--link '" + text + "': " + what +
                                " must be a non-negative number (got '" + field + "')");
  }
  return v;
}

}  // namespace

LinkSpec ParseLinkSpec(const std::string& text) {
  std::vector<std::string> f;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) f.push_back(item);
  if (f.size() != 5) {
    throw std::invalid_argument("--link '" + text +
                                "': want NAME,HOLDER_PID,HUB_TAP,DELAY_S,LOSS_PCT");
  }
  LinkSpec spec;
  spec.host = f[0];
  const double pid = Number(f[1], "HOLDER_PID", text);
  if (pid < 1 || pid != std::floor(pid)) {
    throw std::invalid_argument("--link '" + text + "': HOLDER_PID must be a process id");
  }
  spec.holder = static_cast<pid_t>(pid);
  spec.hub_tap = f[2];
  // IFNAMSIZ is 16 with the terminating zero.
  if (spec.host.empty() || spec.hub_tap.empty() || spec.hub_tap.size() > 15) {
    throw std::invalid_argument("--link '" + text + "': NAME and HUB_TAP (1..15 chars) needed");
  }
  spec.delay_s = Number(f[3], "DELAY_S", text);
  spec.loss_pct = Number(f[4], "LOSS_PCT", text);
  if (spec.loss_pct > 100.0 || spec.delay_s > 10.0) {
    throw std::invalid_argument("--link '" + text + "': LOSS_PCT <= 100 and DELAY_S <= 10");
  }
  return spec;
}

std::string FormatLinkSpec(const LinkSpec& spec) {
  std::ostringstream s;
  s.precision(17);
  s << spec.host << "," << spec.holder << "," << spec.hub_tap << "," << spec.delay_s << ","
    << spec.loss_pct;
  return s.str();
}

std::uint64_t LinkSeed(std::uint64_t run_seed, std::size_t index) {
  // splitmix64's finaliser: neighbouring seeds and indices give unrelated generator states.
  std::uint64_t z = run_seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

nlohmann::json LinkReport(const LinkSpec& spec, const DelayLine& toward_hub,
                          std::uint64_t toward_hub_write_errors,
                          const DirectCounters& toward_host) {
  const DelayLineCounters& c = toward_hub.counters();
  const realtime::LatencyHistogram& late = toward_hub.lateness();
  nlohmann::json j;
  j["delay_ms"] = spec.delay_s * 1e3;
  j["loss_pct"] = spec.loss_pct;
  j["applied_by"] = "bench link emulator";
  j["delayed"] = "what the host sends (its eth0 toward the hub); toward the host at once";
  j["frames_in"] = c.frames_in;
  j["frames_out"] = c.frames_out;
  j["dropped_loss"] = c.dropped_loss;
  j["dropped_overflow"] = c.dropped_overflow;
  j["dropped_oversize"] = c.dropped_oversize;
  j["dropped_write"] = toward_hub_write_errors;
  j["still_queued_at_stop"] = toward_hub.depth();
  j["max_queue_depth"] = c.max_queue_depth;
  j["lateness_us"] = {{"p50", late.ValueAtPercentile(50) / 1e3},
                      {"p99", late.ValueAtPercentile(99) / 1e3},
                      {"max", late.max_ns() / 1e3}};
  j["toward_host"] = {{"frames", toward_host.frames}, {"dropped_write", toward_host.dropped_write}};
  return j;
}

}  // namespace hgv::link
