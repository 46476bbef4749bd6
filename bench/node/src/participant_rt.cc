#include "hgv/node/participant_rt.h"

#include <cmath>
#include <iostream>

#include "hgv/realtime/latency_report.h"

namespace hgv::latency {

realtime::RealtimeOptions OptionsFor(const bench::RealtimeConfig& config,
                                     const bench::RealtimeParticipantConfig& participant) {
  realtime::RealtimeOptions o;
  o.lock_memory = config.lock_memory;
  o.timer_slack_ns = config.timer_slack_ns;
  o.fifo_priority = participant.fifo_priority;
  o.cpu_affinity = participant.cpus;
  return o;
}

ParticipantRealtime::ParticipantRealtime(bool enabled, const bench::RealtimeConfig& config,
                                         const bench::RealtimeParticipantConfig& participant,
                                         std::string name, uint8_t source,
                                         const std::string& latency_log, std::string stats_path)
    : enabled_(enabled),
      options_(OptionsFor(config, participant)),
      name_(std::move(name)),
      stats_path_(std::move(stats_path)),
      slow_(participant.slow_every, static_cast<int64_t>(std::llround(participant.slow_us * 1e3))),
      period_ns_(static_cast<int64_t>(std::llround(1e9 / config.plant.rate_hz))) {
  if (enabled_ && !latency_log.empty()) {
    log_ = std::make_unique<realtime::LatencyLogWriter>(latency_log, source);
  }
}

ParticipantRealtime::~ParticipantRealtime() {
  if (log_) log_->Close();
}

void ParticipantRealtime::SetUp() {
  if (!enabled_) return;
  report_ = realtime::ApplyRealtimeOptions(options_);
  std::cerr << name_ << ": real-time set-up: " << report_.Summary() << "\n";
}

void ParticipantRealtime::StepDone(uint64_t step, int64_t t_in_ns, int64_t t_out_ns) {
  if (!enabled_) return;
  ++steps_;
  const int64_t d = t_out_ns - t_in_ns;
  if (d > period_ns_) ++overruns_;
  if (d > max_step_ns_) max_step_ns_ = d;
  if (any_step_ && step > last_step_ + 1) skipped_ += step - last_step_ - 1;
  any_step_ = true;
  last_step_ = step;
}

void ParticipantRealtime::WriteStats(const nlohmann::json& more) {
  if (!enabled_) return;
  if (log_) log_->Close();
  if (stats_path_.empty()) return;
  nlohmann::json j = more;
  j["participant"] = name_;
  j["setup"] = RealtimeReportJson(report_);
  j["triggered_steps"] = {{"steps", steps_},
                          {"overruns", overruns_},
                          {"skipped_inputs", skipped_},
                          {"period_ns", period_ns_},
                          {"max_step_us", static_cast<double>(max_step_ns_) / 1e3}};
  if (log_) j["latency_log"] = {{"records", log_->records_written()},
                                {"write_errors", log_->write_errors()}};
  realtime::WriteJsonFile(stats_path_, j);
}

}  // namespace hgv::latency
