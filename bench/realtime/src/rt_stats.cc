#include "hgv/realtime/rt_stats.h"

#include <stdexcept>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/latency_report.h"

namespace hgv::latency {

nlohmann::json SchedulerJson(const realtime::PeriodicScheduler& scheduler) {
  const realtime::SchedulerStats& s = scheduler.stats();
  return {{"period_ns", scheduler.config().period_ns},
          {"grace_ns", scheduler.config().grace_ns},
          {"releases", s.releases},
          {"cycles_run", s.cycles_run},
          {"overruns", s.overruns},
          {"missed_releases", s.missed_releases},
          {"grace_cycles_run", s.grace_cycles_run},
          {"grace_overruns", s.grace_overruns},
          {"grace_missed_releases", s.grace_missed_releases},
          {"wake_lateness_buckets", realtime::HistogramBuckets(scheduler.lateness())}};
}

realtime::SchedulerStats SchedulerStatsFromJson(const nlohmann::json& j) {
  const auto get = [&](const char* key) -> uint64_t {
    if (!j.contains(key)) throw std::runtime_error(std::string("scheduler stats: no '") + key + "'");
    return j.at(key).get<uint64_t>();
  };
  realtime::SchedulerStats s;
  s.releases = get("releases");
  s.cycles_run = get("cycles_run");
  s.overruns = get("overruns");
  s.missed_releases = get("missed_releases");
  s.grace_cycles_run = get("grace_cycles_run");
  s.grace_overruns = get("grace_overruns");
  s.grace_missed_releases = get("grace_missed_releases");
  return s;
}

realtime::LatencyHistogram HistogramFromBuckets(const nlohmann::json& rows) {
  realtime::LatencyHistogram h;
  for (const auto& r : rows) h.RecordN(r.at(0).get<int64_t>(), r.at(2).get<uint64_t>());
  return h;
}

nlohmann::json RealtimeReportJson(const realtime::RealtimeReport& r) {
  return {{"memory_locked", r.memory_locked},   {"fifo_applied", r.fifo_applied},
          {"fifo_priority", r.fifo_priority},   {"affinity_applied", r.affinity_applied},
          {"cpus", r.cpus},                     {"timer_slack_applied", r.timer_slack_applied},
          {"warnings", r.warnings},             {"summary", r.Summary()}};
}

SlowKnob::SlowKnob(uint64_t every, int64_t slow_ns) : every_(every), slow_ns_(slow_ns) {
  if (slow_ns < 0) throw std::invalid_argument("slow knob: slow_ns must be >= 0");
}

bool SlowKnob::Apply(uint64_t step) const {
  if (!enabled() || step % every_ != every_ - 1) return false;
  // Busy, not asleep: a slow computation, which is what the knob stands for.
  realtime::BusyFor(realtime::MonotonicClock(), slow_ns_);
  return true;
}

}  // namespace hgv::latency
