// The benchmark's table (LatencyBench::PrintFigures): every figure of one run side by side, as
// ratios where the criteria are ratios, with the load average next to each part.
#include <cstdio>
#include <iostream>

#include "hgv/can/bus_factory.h"
#include "latency_bench.h"

namespace hgv::latency {

namespace {

// The loop's DDS hops: write call plus delivery, each against half a minimal round trip.
bool IsDdsHop(const std::string& hop) {
  return hop == "controller_receives_measurements" || hop == "bridge_receives_command" ||
         hop == "plant_receives_feedback";
}

std::string Ratios(const Percentiles& p, const Percentiles& of, const char* what) {
  const Percentiles r = OverheadRatio(p, of);
  char s[120];
  std::snprintf(s, sizeof s, "x%.2f / x%.2f of %s", r.p50_us, r.p99_us, what);
  return s;
}

std::string Load(const nlohmann::json& j) {
  char s[40];
  std::snprintf(s, sizeof s, "load %.2f", j.value("1min", 0.0));
  return s;
}

std::string Misses(uint64_t misses, uint64_t cycles, uint64_t overruns, uint64_t missed) {
  char s[200];
  std::snprintf(s, sizeof s, "%llu of %llu (%.3f %%: %llu overruns, %llu missed releases)",
                static_cast<unsigned long long>(misses), static_cast<unsigned long long>(cycles),
                cycles ? 100.0 * static_cast<double>(misses) / static_cast<double>(cycles) : 0.0,
                static_cast<unsigned long long>(overruns), static_cast<unsigned long long>(missed));
  return s;
}

}  // namespace

void LatencyBench::PrintFigures() const {
  std::cout << "\nlatency benchmark (this host, " << rate_hz_ << " Hz, CAN "
            << can::DescribeBus(bus_) << "), us; load average at start "
            << result_["loadavg_start"].value("1min", 0.0) << ", at end "
            << result_["loadavg_end"].value("1min", 0.0) << "\n";
  PrintFiguresHeader(std::cout);
  const realtime::SchedulerStats& ts = timer_.stats;
  PrintFiguresRow(std::cout, "bare timer loop, wake-up lateness", PercentilesUs(timer_.lateness));
  std::cout << "    " << Misses(ts.deadline_misses(), ts.releases, ts.overruns, ts.missed_releases)
            << ", " << timer_.setup.Summary() << ", " << Load(result_["timer_loop"]["loadavg"])
            << "\n";
  if (busy_us_ > 0.0) {
    const realtime::SchedulerStats& bs = busy_timer_.stats;
    char name[80];
    std::snprintf(name, sizeof name, "same, busy %.0f us a cycle (chain loop p50)", busy_us_);
    PrintFiguresRow(std::cout, name, PercentilesUs(busy_timer_.lateness));
    std::cout << "    "
              << Misses(bs.deadline_misses(), bs.releases, bs.overruns, bs.missed_releases) << ", "
              << Load(result_["timer_loop_busy"]["loadavg"]) << " (measured after the loops)\n";
  }
  const Percentiles cy{cyclone_.p50_us, cyclone_.p99_us, 0.0, cyclone_.max_us};
  std::cout << "DDS round trips (Fast DDS, as each stands for the plant <-> controller):\n";
  for (const DdsVariant& v : variants_) {
    if (!dds_rtt_.count(v.key)) continue;
    const Percentiles& p = dds_rtt_.at(v.key);
    std::string note = Ratios(p, minimal_rtt_, "minimal");
    if (v.secured && dds_rtt_.count(v.unsecured)) {
      note = Ratios(p, dds_rtt_.at(v.unsecured), "unsecured") + ", " + note;
      if (dds_rtt_.count("alt_shm")) note += ", " + Ratios(p, dds_rtt_.at("alt_shm"), "alt_shm");
    }
    if (cyclone_.ran) note += ", " + Ratios(p, cy, "Cyclone");
    note += ", lost " + result_["dds"][v.key]["lost"].dump() + ", " +
            Load(result_["dds"][v.key]["loadavg"]);
    PrintFiguresRow(std::cout, "  " + v.what, p, note);
  }
  if (cyclone_.ran) {
    PrintFiguresRow(std::cout, "  Cyclone DDS ddsperf, UDP loopback", cy,
                    "p99: median of per-second p99s; " + Load(result_["cyclone"]["loadavg"]));
  }
  PrintFiguresRow(std::cout, "minimal DDS one hop (half a round trip)", Scaled(minimal_rtt_, 0.5));
  PrintFiguresRow(std::cout, "bare CAN round trip", PercentilesUs(can_.rtt),
                  "lost " + std::to_string(can_.lost) + ", " + Load(result_["can"]["loadavg"]));
  PrintFiguresRow(std::cout, "bare loop = 1.5 minimal DDS rtt + CAN", bare_);
  for (const auto& [schedule, loop] : loops_) PrintLoop(schedule, loop);
}

void LatencyBench::PrintLoop(const std::string& schedule, const nlohmann::json& loop) const {
  std::cout << "closed loop, schedule " << schedule << " (" << options_.loop_seconds << " s, "
            << Load(loop["loadavg"]) << "):\n";
  const Percentiles hop = Scaled(minimal_rtt_, 0.5);
  for (const auto& [name, s] : loop.at("hops").items()) {
    if (s.value("count", 0) == 0) continue;
    const Percentiles p = FromSummaryJson(s, name);
    PrintFiguresRow(std::cout, "  hop " + name, p,
                    IsDdsHop(name) ? Ratios(p, hop, "a minimal hop") : "");
  }
  const Percentiles lp = FromSummaryJson(loop.at("loop_us"), "loop_us");
  PrintFiguresRow(std::cout, "  bench loop", lp, Ratios(lp, bare_, "the bare loop"));
  const uint64_t misses = loop.at("deadline_misses").get<uint64_t>();
  const double rate = loop.value("deadline_miss_rate", 0.0);
  std::string ratios;  // miss rate against each bare timer loop's
  const auto against = [&](const TimerLoopResult& bare, const char* what) {
    const double bare_rate = bare.stats.deadline_miss_rate();
    if (bare_rate <= 0.0) return;
    char s[80];
    std::snprintf(s, sizeof s, ", x%.2f of the %s", rate / bare_rate, what);
    ratios += s;
  };
  against(timer_, "bare timer loop's");
  if (schedule == "chain" && busy_us_ > 0.0) against(busy_timer_, "busy one's");
  std::cout << "  deadline misses "
            << Misses(misses, loop.at("cycles").get<uint64_t>(),
                      loop.at("overruns").get<uint64_t>(),
                      loop.at("missed_releases").get<uint64_t>())
            << ratios << "\n";
  if (loop.contains("realtime_setup") && loop["realtime_setup"].is_object()) {
    for (const auto& [who, setup] : loop["realtime_setup"].items()) {
      std::cout << "  set-up in force, " << who << ": " << setup.get<std::string>() << "\n";
    }
  }
}

}  // namespace hgv::latency
