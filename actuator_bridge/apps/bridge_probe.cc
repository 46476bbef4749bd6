#include "bridge_probe.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "bridge_probe_report.h"
#include "counters_json.h"
#include "hgv/can/bus_factory.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/realtime/stop_signal.h"
#include "hgv/units.h"

namespace hgv::can {
namespace {

int64_t Ns(double seconds) {
  return static_cast<int64_t>(seconds * 1e9);
}

CanMappingConfig LoadProbeMapping(const ProbeOptions& options) {
  CanMappingConfig config = config::LoadCanMappingFile(options.config_file);
  if (!options.interface.empty()) config.bus.interface = options.interface;
  return config;
}

std::vector<FaultAt> ParseFaults(const std::vector<std::string>& specs) {
  std::vector<FaultAt> faults;
  for (const std::string& s : specs) faults.push_back(ParseFault(s));
  return faults;
}

}  // namespace

BridgeProbe::BridgeProbe(ProbeOptions options)
    : options_(std::move(options)),
      config_(LoadProbeMapping(options_)),
      base_deg_(ParseTriple(options_.command_text, "--command-deg")),
      faults_(ParseFaults(options_.fault_specs)),
      bridge_(config_, MakeCanBus(config_.bus, false)) {}

int BridgeProbe::Run() {
  bridge_.Configure();
  bridge_.Activate();
  realtime::InstallStopSignals();
  t0_ns_ = bridge_.bus().NowNs();
  last_state_ = bridge_.state();
  last_causes_ = bridge_.failsafe_causes();
  const bool servos_seen = WaitForServos();
  if (!options_.ready_file.empty()) std::ofstream(options_.ready_file) << "ready\n";
  RunSteps();
  PollFor(options_.linger_s);
  NoteState();

  const nlohmann::json report = Report(servos_seen);
  if (options_.json_file.empty()) {
    std::cout << report.dump(1) << "\n";
  } else {
    std::ofstream(options_.json_file) << report.dump(1) << "\n";
  }
  std::cerr << "hgv_can_bridge_probe: " << sent_ << " steps sent, " << answered_
            << " answered, rejected " << bridge_.Counters().RejectedTotal() << ", final state "
            << BridgeStateName(bridge_.state()) << "\n";
  return 0;
}

void BridgeProbe::NoteState() {
  if (bridge_.state() == last_state_ && bridge_.failsafe_causes() == last_causes_) return;
  last_state_ = bridge_.state();
  last_causes_ = bridge_.failsafe_causes();
  history_.push_back({{"t_s", ElapsedS()},
                      {"step", current_step_},
                      {"state", BridgeStateName(last_state_)},
                      {"causes", CausesText(last_causes_)}});
}

void BridgeProbe::PollFor(double seconds) {
  CanBus& bus = bridge_.bus();
  const int64_t end = bus.NowNs() + Ns(seconds);
  while (!realtime::StopSignalled() && bus.NowNs() < end) {
    bridge_.Poll(std::chrono::nanoseconds(std::min<int64_t>(end - bus.NowNs(), 10'000'000)));
    NoteState();
  }
}

void BridgeProbe::PollUntil(int64_t bus_time_ns) {
  CanBus& bus = bridge_.bus();
  while (bus.NowNs() < bus_time_ns) {
    bridge_.Poll(std::chrono::nanoseconds(std::max<int64_t>(0, bus_time_ns - bus.NowNs())));
  }
}

// Waits for the heartbeats, so that step 0 is not lost to a servo still starting.
bool BridgeProbe::WaitForServos() {
  CanBus& bus = bridge_.bus();
  const int64_t wait_end = bus.NowNs() + Ns(options_.wait_servos_s);
  while (!realtime::StopSignalled() && bus.NowNs() < wait_end &&
         bridge_.state() != BridgeState::kOperational) {
    bridge_.Poll(std::chrono::milliseconds(10));
    NoteState();
  }
  return bridge_.state() == BridgeState::kOperational;
}

void BridgeProbe::RunSteps() {
  const double period_s = config_.timing.command_period_s;
  next_send_ns_ = bridge_.bus().NowNs();
  for (int64_t k = 0; !options_.listen_only && k < options_.steps && !realtime::StopSignalled();
       ++k) {
    const int64_t step = options_.start_step + k;
    if (options_.stop_after >= 0 && step > options_.stop_after) break;
    if (step == options_.pause_at) PauseBefore(step);
    SendFaults(step);
    const double t_s = step * period_s;
    SendCommand(step, t_s);
    AwaitStep(step);
    NoteState();
    RecordStep(step, t_s);
  }
}

// Polls without sending until the resume file appears (if given), at most pause_s.
void BridgeProbe::PauseBefore(int64_t step) {
  if (!options_.pause_file.empty()) std::ofstream(options_.pause_file) << step << "\n";
  CanBus& bus = bridge_.bus();
  const int64_t pause_end = bus.NowNs() + Ns(options_.pause_s);
  while (bus.NowNs() < pause_end && !realtime::StopSignalled() &&
         (options_.resume_file.empty() || !std::ifstream(options_.resume_file).good())) {
    PollFor(0.01);
  }
}

void BridgeProbe::SendFaults(int64_t step) {
  for (const FaultAt& f : faults_) {
    if (f.step != step) continue;
    for (int i = 0; i < kSurfaceCount; ++i) {
      if (f.surfaces & (1u << i)) bridge_.SendFaultCommand(i, f.message);
    }
  }
}

void BridgeProbe::SendCommand(int64_t step, double t_s) {
  std::array<double, kSurfaceCount> u{};
  for (int i = 0; i < kSurfaceCount; ++i) {
    u[i] =
        (base_deg_[i] + options_.sine_amp_deg * std::sin(2 * kPi * options_.sine_freq_hz * t_s)) /
        kRadToDeg;
  }
  current_step_ = step;
  bridge_.SendCommand(static_cast<uint32_t>(step), u);
  ++sent_;
  NoteState();
}

// Lockstep: until the step's feedback (and no faster than --pace-s if given). Free running: one
// pace. WaitForStep's result is not used: it does not wait for silent servos, and RecordStep
// counts only real answers.
void BridgeProbe::AwaitStep(int64_t step) {
  if (options_.lockstep) {
    const auto timeout =
        std::chrono::nanoseconds(static_cast<int64_t>(options_.step_timeout_ms * 1e6));
    bridge_.WaitForStep(static_cast<uint32_t>(step), timeout);
    if (options_.pace_s > 0) {
      next_send_ns_ += Ns(options_.pace_s);
      PollUntil(next_send_ns_);
    }
    return;
  }
  const double pace_s = options_.pace_s > 0 ? options_.pace_s : config_.timing.command_period_s;
  next_send_ns_ += Ns(pace_s);
  PollUntil(next_send_ns_);
}

void BridgeProbe::RecordStep(int64_t step, double t_s) {
  const auto& fb = bridge_.Feedback();
  bool all_answered = true;
  for (const auto& f : fb) {
    all_answered = all_answered && f.rx_time_ns > 0 && f.step == static_cast<uint32_t>(step);
  }
  if (all_answered) ++answered_;
  nlohmann::json row = {step, t_s};
  for (int i = 0; i < kSurfaceCount; ++i) {
    row.push_back(bridge_.sent_deflections_rad()[i] * kRadToDeg);
  }
  for (int i = 0; i < kSurfaceCount; ++i) {
    row.push_back(fb[i].valid ? nlohmann::json(fb[i].position_rad * kRadToDeg) : nlohmann::json());
  }
  for (int i = 0; i < kSurfaceCount; ++i) {
    row.push_back(fb[i].rx_time_ns > 0 ? nlohmann::json(fb[i].step) : nlohmann::json());
    // One sample per newly answered step, late answers included.
    if (fb[i].rx_time_ns > 0 && fb[i].round_trip_ns >= 0 &&
        (rtt_step_[i] < 0 || static_cast<int64_t>(fb[i].step) != rtt_step_[i])) {
      rtt_step_[i] = fb[i].step;
      rtt_us_.push_back(fb[i].round_trip_ns * 1e-3);
      rtt_surface_us_[i].push_back(fb[i].round_trip_ns * 1e-3);
    }
  }
  row.push_back(BridgeStateName(bridge_.state()));
  if (options_.trace) trace_rows_.push_back(row);
}

nlohmann::json BridgeProbe::Report(bool servos_seen) {
  nlohmann::json report;
  report["bus"] = bridge_.bus().name();
  report["config"] = options_.config_file;
  report["servos_seen"] = servos_seen;
  report["steps_sent"] = sent_;
  report["steps_answered"] = answered_;
  report["final_state"] = BridgeStateName(bridge_.state());
  report["final_causes"] = CausesText(bridge_.failsafe_causes());
  report["state_history"] = history_;
  report["counters"] = CountersJson(bridge_.Counters());
  report["bus_drops"] = DropCountersJson(bridge_.bus());
  report["round_trip_us"] = Percentiles(rtt_us_);
  for (int i = 0; i < kSurfaceCount; ++i) {
    report["round_trip_us_by_surface"][SurfaceName(i)] = Percentiles(rtt_surface_us_[i]);
    report["heartbeat"][SurfaceName(i)] = HeartbeatJson(bridge_.Feedback()[i]);
  }
  report["trace_columns"] = {"step",       "t_s",       "sent_a_deg", "sent_e_deg",
                             "sent_r_deg", "pos_a_deg", "pos_e_deg",  "pos_r_deg",
                             "echo_a",     "echo_e",    "echo_r",     "state"};
  if (options_.trace) report["trace"] = trace_rows_;
  report["bus_stats"] = BusStatsJson(bridge_.bus().stats());
  return report;
}

}  // namespace hgv::can
