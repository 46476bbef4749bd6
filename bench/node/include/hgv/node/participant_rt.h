#pragma once
// What a participant process adds in real-time mode, in one object: the process set-up from
// config (memory lock, SCHED_FIFO, affinity: refused -> warning), its hops of the latency log,
// the slow knob, the accounting of an input-triggered step against the period, and the figures
// file the launcher merges at the end (rt_stats.h). In lockstep mode (enabled() false) every
// call is a no-op, so the participants' code is the same in both modes.

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "hgv/realtime/clock.h"
#include "hgv/realtime/latency_events.h"
#include "hgv/realtime/latency_log.h"
#include "hgv/realtime/process_setup.h"
#include "hgv/config/realtime_config.h"
#include "hgv/realtime/rt_stats.h"

namespace hgv::latency {

// Latency log sources (LatencyRecord::source).
inline constexpr uint8_t kSourcePlant = 0;
inline constexpr uint8_t kSourceController = 1;
inline constexpr uint8_t kSourceBridge = 2;
inline constexpr uint8_t kSourceServo = 3;

realtime::RealtimeOptions OptionsFor(const bench::RealtimeConfig& config,
                                     const bench::RealtimeParticipantConfig& participant);

class ParticipantRealtime {
 public:
  // `latency_log` / `stats_path` empty: no log / no figures file. Opens the log (throws
  // std::runtime_error naming the path).
  ParticipantRealtime(bool enabled, const bench::RealtimeConfig& config,
                      const bench::RealtimeParticipantConfig& participant, std::string name,
                      uint8_t source, const std::string& latency_log, std::string stats_path);
  ~ParticipantRealtime();

  bool enabled() const { return enabled_; }
  // Applies the process set-up (call before the DDS participant exists, so that its threads
  // inherit the priority); prints what it got on stderr.
  void SetUp();
  const realtime::RealtimeReport& report() const { return report_; }

  void Mark(uint64_t step, realtime::LatencyEvent event, int64_t t_ns) {
    if (log_) log_->Mark(static_cast<uint32_t>(step), event, t_ns);
  }
  int64_t MarkNow(uint64_t step, realtime::LatencyEvent event) {
    if (!log_) return 0;
    const int64_t t = realtime::MonotonicNowNs();
    log_->Mark(static_cast<uint32_t>(step), event, t);
    return t;
  }
  // Busy-waits when the slow knob says so for this step.
  void MaybeSlow(uint64_t step) const {
    if (enabled_) slow_.Apply(step);
  }
  // An input-triggered step from input received to output written (ns): longer than a period is
  // an overrun; a step number that jumps counts the skipped inputs.
  void StepDone(uint64_t step, int64_t t_in_ns, int64_t t_out_ns);

  // Writes the figures file: set-up, triggered-step counts and `more` (e.g. the scheduler's).
  void WriteStats(const nlohmann::json& more = nlohmann::json::object());
  int64_t period_ns() const { return period_ns_; }

 private:
  bool enabled_;
  realtime::RealtimeOptions options_;
  std::string name_;
  std::string stats_path_;
  std::unique_ptr<realtime::LatencyLogWriter> log_;
  SlowKnob slow_;
  int64_t period_ns_;
  realtime::RealtimeReport report_;
  uint64_t steps_ = 0, overruns_ = 0, skipped_ = 0;
  bool any_step_ = false;
  uint64_t last_step_ = 0;
  int64_t max_step_ns_ = 0;
};

}  // namespace hgv::latency
