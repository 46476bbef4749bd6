// hgv_can_bridge_probe: drives the bridge's CAN half (CanServoBridge) through a command sequence
// and prints what came back as JSON: per-step feedback, counters by reason, fail-safe history and
// the CAN round trip. The vcan tests and a person at a rig use it; the DDS bridge does not.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "hgv/can/bus_factory.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/can/servo_bridge.h"
#include "run_control.h"

namespace {

using hgv::can::kSurfaceCount;
constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
constexpr double kPi = 3.14159265358979323846;

struct FaultAt {
  int64_t step;
  unsigned surfaces;
  hgv::can::FaultCommandMessage message;
};

// "STEP:SURFACE|all:clear|gain_bias:GAIN:BIAS_DEG|profile:INDEX|stuck|floating"
FaultAt ParseFault(const std::string& spec) {
  std::vector<std::string> parts;
  std::stringstream ss(spec);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  auto bad = [&spec](const std::string& why) {
    return CLI::ValidationError("--fault", "'" + spec + "': " + why);
  };
  if (parts.size() < 3) throw bad("expected STEP:SURFACE:ACTION[:ARGS]");
  FaultAt f{std::stoll(parts[0]), 0, {}};
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (parts[1] == "all" || parts[1] == hgv::can::SurfaceName(i)) f.surfaces |= 1u << i;
  }
  if (f.surfaces == 0) throw bad("unknown surface '" + parts[1] + "'");
  const std::string& a = parts[2];
  using hgv::can::FaultAction;
  if (a == "clear") {
    f.message.action = FaultAction::kClear;
  } else if (a == "gain_bias" && parts.size() == 5) {
    f.message.action = FaultAction::kGainBias;
    f.message.gain = std::stod(parts[3]);
    f.message.bias_rad = std::stod(parts[4]) / kDegPerRad;
  } else if (a == "profile" && parts.size() == 4) {
    f.message.action = FaultAction::kProfile;
    f.message.profile_index = static_cast<uint8_t>(std::stoi(parts[3]));
  } else if (a == "stuck") {
    f.message.action = FaultAction::kStuck;
  } else if (a == "floating") {
    f.message.action = FaultAction::kFloating;
  } else {
    throw bad("unknown action or wrong number of arguments");
  }
  return f;
}

std::vector<double> ParseTriple(const std::string& text, const char* option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ',')) v.push_back(std::stod(p));
  if (v.size() != 3) throw CLI::ValidationError(option, "expected three comma-separated numbers");
  return v;
}

std::string CausesText(uint32_t causes) {
  using namespace hgv::can::failsafe_cause;
  std::string s;
  auto add = [&s](const char* c) { s += (s.empty() ? "" : ",") + std::string(c); };
  if (causes & kCommandsStopped) add("commands_stopped");
  if (causes & kServoSilent) add("servo_silent");
  if (causes & kFeedbackStopped) add("feedback_stopped");
  if (causes & kBusOff) add("bus_off");
  return s;
}

nlohmann::json CountersJson(const hgv::can::BridgeCounters& c) {
  using hgv::can::RejectReason;
  nlohmann::json j;
  nlohmann::json rejected;
  for (int r = 0; r < hgv::can::kRejectReasonCount; ++r) {
    rejected[hgv::can::RejectReasonName(static_cast<RejectReason>(r))] =
        c.Rejected(static_cast<RejectReason>(r));
  }
  j["rejected"] = rejected;
  j["rejected_total"] = c.RejectedTotal();
  j["frames_received"] = c.frames_received;
  j["unknown_id"] = c.unknown_id;
  j["tx_would_block"] = c.tx_would_block;
  j["tx_superseded"] = c.tx_superseded;
  j["tx_errors"] = c.tx_errors;
  j["bus_errors"] = c.bus_errors;
  j["bus_off_events"] = c.bus_off_events;
  j["failsafe_entries"] = c.failsafe_entries;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const auto& s = c.surfaces[i];
    nlohmann::json sr;
    for (int r = 0; r < hgv::can::kRejectReasonCount; ++r) {
      sr[hgv::can::RejectReasonName(static_cast<RejectReason>(r))] = s.rejected[r];
    }
    j["surfaces"][hgv::can::SurfaceName(i)] = {{"rejected", sr},
                                               {"feedback_accepted", s.feedback_accepted},
                                               {"heartbeats_accepted", s.heartbeats_accepted},
                                               {"lost_frames", s.lost_frames},
                                               {"commands_sent", s.commands_sent},
                                               {"command_saturations", s.command_saturations},
                                               {"heartbeat_timeouts", s.heartbeat_timeouts},
                                               {"feedback_timeouts", s.feedback_timeouts}};
  }
  return j;
}

nlohmann::json Percentiles(std::vector<double> v) {
  if (v.empty()) return {{"count", 0}};
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) { return v[static_cast<size_t>(std::floor(q * (v.size() - 1)))]; };
  return {{"count", v.size()}, {"min", v.front()}, {"median", at(0.5)},
          {"p90", at(0.9)},    {"p99", at(0.99)},  {"max", v.back()}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Drive the bridge's CAN half and report as JSON (see actuator_bridge/README.md)"};
  std::string config_file, interface, json_file, command_text = "0,0,0", ready_file, pause_file,
                                                 resume_file;
  int64_t steps = 100, start_step = 0, stop_after = -1, pause_at = -1;
  double sine_amp_deg = 0.0, sine_freq_hz = 1.0, step_timeout_ms = 50.0, wait_servos_s = 2.0;
  double linger_s = 0.0, pause_s = 0.0, pace_s = 0.0;
  bool lockstep = false, trace = false, listen_only = false;
  std::vector<std::string> fault_specs;
  app.add_option("-c,--config", config_file, "CAN mapping YAML")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-i,--interface", interface, "CAN interface, overrides bus.interface");
  app.add_option("--steps", steps, "number of command steps");
  app.add_option("--start-step", start_step, "first step number");
  app.add_option("--command-deg", command_text, "constant command a,e,r in degrees");
  app.add_option("--sine-amp-deg", sine_amp_deg, "add a sine of this amplitude to every surface");
  app.add_option("--sine-freq-hz", sine_freq_hz, "its frequency (time = step x command_period_s)");
  app.add_flag("--lockstep", lockstep, "wait for the feedback of each step before the next");
  app.add_option("--step-timeout-ms", step_timeout_ms, "lockstep: longest wait for one step");
  app.add_option("--pace-s", pace_s, "time between steps (free-running default: command_period_s)");
  app.add_option("--wait-servos-s", wait_servos_s, "wait this long for every heartbeat first");
  app.add_option("--fault", fault_specs,
                 "STEP:SURFACE|all:clear|gain_bias:G:BIAS_DEG|profile:N|stuck|floating");
  app.add_option("--stop-after-step", stop_after, "send no commands after this step ...");
  app.add_option("--pause-at-step", pause_at, "before this step, poll without sending ...");
  app.add_option("--pause-s", pause_s, "... for this long, then go on");
  app.add_option("--linger-s", linger_s, "keep polling this long after the last step");
  app.add_flag("--listen-only", listen_only, "send nothing; poll for --linger-s");
  app.add_flag("--trace", trace, "include every step's feedback");
  app.add_option("--ready-file", ready_file, "touch this file when the steps begin");
  app.add_option("--pause-file", pause_file, "touch this file when the pause begins");
  app.add_option("--resume-file", resume_file, "end the pause early when this file appears");
  app.add_option("--json", json_file, "write the report here (default: stdout)");
  CLI11_PARSE(app, argc, argv);

  try {
    hgv::can::CanMappingConfig config = hgv::config::LoadCanMappingFile(config_file);
    if (!interface.empty()) config.bus.interface = interface;
    const auto base_deg = ParseTriple(command_text, "--command-deg");
    std::vector<FaultAt> faults;
    for (const std::string& s : fault_specs) faults.push_back(ParseFault(s));
    const double period = config.timing.command_period_s;

    hgv::can::CanServoBridge bridge(config, hgv::can::MakeCanBus(config.bus, false));
    bridge.Configure();
    bridge.Activate();
    hgv::can::InstallStopHandlers();
    auto& bus = bridge.bus();
    const int64_t t0 = bus.NowNs();
    auto elapsed_s = [&] { return (bus.NowNs() - t0) * 1e-9; };

    nlohmann::json history = nlohmann::json::array();
    hgv::can::BridgeState last_state = bridge.state();
    uint32_t last_causes = bridge.failsafe_causes();
    int64_t current_step = -1;
    auto note_state = [&] {
      if (bridge.state() == last_state && bridge.failsafe_causes() == last_causes) return;
      last_state = bridge.state();
      last_causes = bridge.failsafe_causes();
      history.push_back({{"t_s", elapsed_s()},
                         {"step", current_step},
                         {"state", hgv::can::BridgeStateName(last_state)},
                         {"causes", CausesText(last_causes)}});
    };
    auto poll_for = [&](double seconds) {
      const int64_t end = bus.NowNs() + static_cast<int64_t>(seconds * 1e9);
      while (!hgv::can::StopRequested() && bus.NowNs() < end) {
        bridge.Poll(std::chrono::nanoseconds(std::min<int64_t>(end - bus.NowNs(), 10'000'000)));
        note_state();
      }
    };

    // Wait for the heartbeats, so that step 0 is not lost to a servo still starting.
    const int64_t wait_end = bus.NowNs() + static_cast<int64_t>(wait_servos_s * 1e9);
    while (!hgv::can::StopRequested() && bus.NowNs() < wait_end &&
           bridge.state() != hgv::can::BridgeState::kOperational) {
      bridge.Poll(std::chrono::milliseconds(10));
      note_state();
    }
    const bool servos_seen = bridge.state() == hgv::can::BridgeState::kOperational;
    if (!ready_file.empty()) std::ofstream(ready_file) << "ready\n";

    nlohmann::json trace_rows = nlohmann::json::array();
    std::vector<double> rtt_us;
    std::array<std::vector<double>, kSurfaceCount> rtt_surface_us;
    std::array<int64_t, kSurfaceCount> rtt_step{-1, -1, -1};
    int64_t answered = 0, sent = 0;
    const auto step_timeout = std::chrono::nanoseconds(static_cast<int64_t>(step_timeout_ms * 1e6));
    const double pace = pace_s > 0 ? pace_s : period;
    int64_t next_send = bus.NowNs();
    for (int64_t k = 0; !listen_only && k < steps && !hgv::can::StopRequested(); ++k) {
      const int64_t step = start_step + k;
      if (stop_after >= 0 && step > stop_after) break;
      if (step == pause_at) {
        if (!pause_file.empty()) std::ofstream(pause_file) << step << "\n";
        // Until the resume file appears (if given), at most pause_s.
        const int64_t pause_end = bus.NowNs() + static_cast<int64_t>(pause_s * 1e9);
        while (bus.NowNs() < pause_end && !hgv::can::StopRequested() &&
               (resume_file.empty() || !std::ifstream(resume_file).good())) {
          poll_for(0.01);
        }
      }
      for (const FaultAt& f : faults) {
        if (f.step != step) continue;
        for (int i = 0; i < kSurfaceCount; ++i) {
          if (f.surfaces & (1u << i)) bridge.SendFaultCommand(i, f.message);
        }
      }
      const double t = step * period;
      std::array<double, kSurfaceCount> u{};
      for (int i = 0; i < kSurfaceCount; ++i) {
        u[i] = (base_deg[i] + sine_amp_deg * std::sin(2 * kPi * sine_freq_hz * t)) / kDegPerRad;
      }
      current_step = step;
      bridge.SendCommand(static_cast<uint32_t>(step), u);
      ++sent;
      note_state();
      bool ok;
      if (lockstep) {
        ok = bridge.WaitForStep(static_cast<uint32_t>(step), step_timeout);
        if (pace_s > 0) {  // and no faster than the pace
          next_send += static_cast<int64_t>(pace_s * 1e9);
          while (bus.NowNs() < next_send) {
            bridge.Poll(std::chrono::nanoseconds(std::max<int64_t>(0, next_send - bus.NowNs())));
          }
        }
      } else {
        next_send += static_cast<int64_t>(pace * 1e9);
        while (bus.NowNs() < next_send) {
          bridge.Poll(std::chrono::nanoseconds(std::max<int64_t>(0, next_send - bus.NowNs())));
        }
        ok = true;
        for (const auto& fb : bridge.Feedback()) ok = ok && fb.valid && fb.step == step;
      }
      note_state();
      (void)ok;  // WaitForStep does not wait for silent servos: count only real answers
      bool all_answered = true;
      for (const auto& f : bridge.Feedback()) {
        all_answered = all_answered && f.rx_time_ns > 0 && f.step == static_cast<uint32_t>(step);
      }
      if (all_answered) ++answered;
      const auto& fb = bridge.Feedback();
      nlohmann::json row = {step, t};
      for (int i = 0; i < kSurfaceCount; ++i)
        row.push_back(bridge.sent_deflections_rad()[i] * kDegPerRad);
      for (int i = 0; i < kSurfaceCount; ++i) {
        row.push_back(fb[i].valid ? nlohmann::json(fb[i].position_rad * kDegPerRad)
                                  : nlohmann::json());
      }
      for (int i = 0; i < kSurfaceCount; ++i) {
        row.push_back(fb[i].rx_time_ns > 0 ? nlohmann::json(fb[i].step) : nlohmann::json());
        // One sample per newly answered step, late answers included.
        if (fb[i].rx_time_ns > 0 && fb[i].round_trip_ns >= 0 &&
            (rtt_step[i] < 0 || static_cast<int64_t>(fb[i].step) != rtt_step[i])) {
          rtt_step[i] = fb[i].step;
          rtt_us.push_back(fb[i].round_trip_ns * 1e-3);
          rtt_surface_us[i].push_back(fb[i].round_trip_ns * 1e-3);
        }
      }
      row.push_back(hgv::can::BridgeStateName(bridge.state()));
      if (trace) trace_rows.push_back(row);
    }
    poll_for(linger_s);
    note_state();

    nlohmann::json report;
    report["bus"] = bus.name();
    report["config"] = config_file;
    report["servos_seen"] = servos_seen;
    report["steps_sent"] = sent;
    report["steps_answered"] = answered;
    report["final_state"] = hgv::can::BridgeStateName(bridge.state());
    report["final_causes"] = CausesText(bridge.failsafe_causes());
    report["state_history"] = history;
    report["counters"] = CountersJson(bridge.Counters());
    report["round_trip_us"] = Percentiles(rtt_us);
    for (int i = 0; i < kSurfaceCount; ++i) {
      report["round_trip_us_by_surface"][hgv::can::SurfaceName(i)] = Percentiles(rtt_surface_us[i]);
      const auto& fb = bridge.Feedback()[i];
      report["heartbeat"][hgv::can::SurfaceName(i)] = {
          {"seen", fb.heartbeat_seen},
          {"silent", fb.silent},
          {"state", static_cast<int>(fb.heartbeat.state)},
          {"fault", static_cast<int>(fb.heartbeat.fault)},
          {"error_flags", fb.heartbeat.error_flags},
          {"gain", fb.heartbeat.gain},
          {"bias_deg", fb.heartbeat.bias_rad * kDegPerRad}};
    }
    report["trace_columns"] = {"step",       "t_s",       "sent_a_deg", "sent_e_deg",
                               "sent_r_deg", "pos_a_deg", "pos_e_deg",  "pos_r_deg",
                               "echo_a",     "echo_e",    "echo_r",     "state"};
    if (trace) report["trace"] = trace_rows;
    const auto& bs = bus.stats();
    report["bus_stats"] = {{"frames_written", bs.frames_written},
                           {"write_would_block", bs.write_would_block},
                           {"frames_read", bs.frames_read},
                           {"error_frames", bs.error_frames}};
    if (json_file.empty()) {
      std::cout << report.dump(1) << "\n";
    } else {
      std::ofstream(json_file) << report.dump(1) << "\n";
    }
    std::cerr << "hgv_can_bridge_probe: " << sent << " steps sent, " << answered
              << " answered, rejected " << bridge.Counters().RejectedTotal() << ", final state "
              << hgv::can::BridgeStateName(bridge.state()) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hgv_can_bridge_probe: " << e.what() << "\n";
    return 1;
  }
}
