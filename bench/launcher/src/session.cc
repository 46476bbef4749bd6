#include "hgv/launcher/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "executables.h"
#include "hgv/launcher/bench_summary.h"
#include "hgv/launcher/clock_offset.h"
#include "hgv/launcher/fault_commander.h"
#include "hgv/launcher/host_can.h"
#include "hgv/launcher/host_network.h"
#include "hgv/launcher/recorder.h"
#include "hgv/launcher/run_namespace.h"
#include "hgv/node/bench_node.h"
#include "hgv/report/exit_code.h"
#include "hgv/report/mil_comparison.h"
#include "hgv/report/report.h"
#include "hgv/units.h"
#include "run.h"
#include "session_report.h"

namespace hgv::launcher {

std::uint64_t PlannedSteps(const bench::ScenarioConfig& config) {
  return static_cast<std::uint64_t>(std::lround(config.duration_s / config.steps.control_period_s));
}

// Processes started, discovered, matched and ready, in at most supervision.start_attempts
// starts. Only a stall is tried again (nobody failed, died or refused a QoS: someone just never
// got ready), and only when the launcher started every DDS participant itself. Why: with
// DDS-Security, Fast DDS 2.9.1 now and then (3 in 132 starts across namespaces here)
// leaves one pair's authentication handshake pending for good: both discovered each other, and
// neither is authorised nor refused (the participants' "peers" in their integrity reports show
// it). Fresh processes get fresh GUIDs and a fresh handshake. Each attempt has its own run id, so
// that the stop sent to the first (transient-local) cannot stop the next.
std::string Run::StartAll(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats) {
  const std::string tag = bench::ToString(kind);
  std::string error;
  for (int attempt = 1;; ++attempt) {
    const std::uint32_t id = run_id + kRetryRunIdStride * static_cast<std::uint32_t>(attempt - 1);
    recorder_.BeginRun(id, kind, PlannedSteps(config_));
    const auto t0 = Clock::now();
    error.clear();
    bool stalled = false;
    try {
      Start(id, tag);
    } catch (const std::exception& e) {
      error = e.what();
    }
    if (error.empty()) error = WaitReady(t0, stalled);
    stats.start_attempts = attempt;
    const bool all_ours = std::all_of(parts_.begin(), parts_.end(), [](const Participant& p) {
      return !p.dds || p.process != nullptr;
    });
    if (error.empty() || !stalled || !all_ours || attempt >= bench_.supervision.start_attempts) {
      break;
    }
    std::cerr << "warning: " << tag << " run: start " << attempt << " of "
              << bench_.supervision.start_attempts << " stalled (" << error
              << "); starting every participant again\n"
              << std::flush;
    stats.stalled_starts.push_back(error);
    StopAll(true);
    parts_.clear();
    KeepLogsOfStart(tag, attempt);
  }
  return error;
}

// The next start writes the same log files: this one's go to logs/<tag>_start<N>/, whole, with
// the bus record of the run folder (candump_<tag>.log), which the next start would overwrite.
// Every writer of them has been stopped by now.
void Run::KeepLogsOfStart(const std::string& tag, int attempt) const {
  namespace fs = std::filesystem;
  const fs::path logs = fs::path(options_.out_dir) / "logs";
  const fs::path kept = logs / (tag + "_start" + std::to_string(attempt));
  std::error_code ec;
  fs::create_directories(kept, ec);
  for (const auto& entry : fs::directory_iterator(logs, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.find("_" + tag + ".") != std::string::npos) {
      fs::rename(entry.path(), kept / name, ec);
    }
  }
  const std::string candump = "candump_" + tag + ".log";
  const fs::path bus_record = fs::path(options_.out_dir) / candump;
  if (fs::is_regular_file(bus_record, ec)) fs::rename(bus_record, kept / candump, ec);
}

std::string Run::Execute(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats) {
  const std::string tag = bench::ToString(kind);
  const auto t0 = Clock::now();
  std::string error = StartAll(run_id, kind, stats);
  if (error.empty() && faults_ != nullptr) error = InjectFaults(recorder_.run_id(), stats);
  stats.ready_s = Seconds(Clock::now() - t0);

  const std::uint64_t steps = PlannedSteps(config_);
  const auto t_start = Clock::now();
  if (error.empty()) {
    recorder_.SendStart(steps);
    std::cout << tag << ": all participants ready after " << stats.ready_s << " s; running "
              << steps << (bench_.realtime_mode() ? " real-time steps at " : " lockstep steps")
              << (bench_.realtime_mode() ? std::to_string(bench_.realtime.plant.rate_hz) + " Hz"
                                         : std::string())
              << "\n"
              << std::flush;
    error = Supervise(tag, steps);
  }
  stats.run_s = Seconds(Clock::now() - t_start);
  // Said before the stop, which may wait for a participant that is stuck because of this error:
  // a death is on screen within the supervisor's poll (50 ms), not after the others' shutdown.
  if (!error.empty()) {
    std::cerr << "error: " << tag << " run: " << error << "\n" << std::flush;
  }
  StopAll(!error.empty());
  recorder_.Poll();
  stats.steps = recorder_.steps_recorded();
  if (bench_.actuator_path == bench::ActuatorPath::kCan) stats.can = ReadCanReports(tag);
  stats.integrity = ReadIntegrityReports(tag);
  stats.integrity["launcher"] = recorder_.IntegrityReport();
  stats.deadline_misses = recorder_.deadline_misses();
  for (const auto& [name, s] : recorder_.participants()) stats.last_detail[name] = s.detail;
  parts_.clear();
  return error;
}

namespace {

// Per surface, the resolution of the positions the recorder measures the saturation from: they
// crossed CAN at the mapping's scaling, or come unquantized from the plant's actuator model.
std::array<double, 3> FedBackResolution(bool over_can, const can::CanMappingConfig& mapping) {
  std::array<double, 3> resolution_rad{};
  if (!over_can) return resolution_rad;
  for (int i = 0; i < 3; ++i) {
    resolution_rad[i] = mapping.servos[i].scaling.deflection_deg_per_bit * kDegToRad;
  }
  return resolution_rad;
}

}  // namespace

// bench.hosts' discovery server, before any participant of the session (the launcher's recorder
// is a client too); on a remote host the command to start there. Not supervised: a bench whose
// participants have matched runs on without it (they keep their endpoints; a newcomer cannot join).
std::unique_ptr<ChildProcess> StartDiscoveryServer(const bench::BenchConfig& bench,
                                                   const SessionOptions& options) {
  const bench::HostConfig* host = bench.hosts.HostOf("discovery_server");
  if (host == nullptr || !bench.hosts.cross_host()) return nullptr;
  const std::vector<std::string> argv = DiscoveryServerArgv(bench);
  if (host->kind == bench::HostKind::kRemote) {
    std::string line;
    for (const std::string& a : argv) line += (line.empty() ? "" : " ") + a;
    std::cout << "the discovery server is on remote host " << host->name << " (" << host->address
              << "); start it there with: " << line << "\n"
              << std::flush;
    return nullptr;
  }
  const auto ns = options.host_netns.find(host->name);
  const std::string log = options.out_dir + "/logs/discovery_server.log";
  return std::make_unique<ChildProcess>("discovery_server", argv, log, log,
                                        ns == options.host_netns.end() ? "" : ns->second);
}

// Across hosts: each host's clock offset against the launcher's, before the runs and after them
// (then printed, one line per host).
std::vector<ClockOffset> MeasureClocks(const SessionOptions& options) {
  return options.clocks ? options.clocks->Measure() : std::vector<ClockOffset>{};
}

nlohmann::json ClockOffsetsAfter(const SessionOptions& options,
                                 const std::vector<ClockOffset>& before) {
  if (options.clocks == nullptr) return nullptr;
  const nlohmann::json j = ClockOffsetsJson(before, MeasureClocks(options));
  for (const auto& [host, h] : j["hosts"].items()) {
    std::cout << "clock of host " << host << ": "
              << (h.contains("offset_us")
                      ? "offset " + std::to_string(h["offset_us"].get<double>()) + " us +- " +
                            std::to_string(h["uncertainty_us"].get<double>()) + " us"
                      : h["before"]["note"].get<std::string>())
              << "\n";
  }
  std::cout << "PTP: " << j["ptp"].get<std::string>() << "\n";
  return j;
}

std::string ExternalCanMappingPath(const std::string& out_dir) {
  return out_dir + "/can_mapping.yaml";
}

namespace {

void WarnIfFaultsAreLeftToExternalServos(const bench::ScenarioConfig& config,
                                         const bench::BenchConfig& bench) {
  bool any_fault = false;
  for (const auto& f : config.faults) any_fault |= f.mode != actuator::FaultMode::kNone;
  const bool own_emulator = bench.participants.servo_emulator == bench::Launch::kLaunch &&
                            bench.can.actuator_command.empty();
  if (any_fault && !own_emulator &&
      bench.faults.injection == bench::FaultInjection::kServoEmulator) {
    std::cerr << "warning: the scenario's faults are left to the external servos (bench.faults."
                 "injection: servo_emulator); real servos do not run them: use injection: bridge\n";
  }
}

}  // namespace

int RunSession(const config::RunPlan& plan, const SessionOptions& options) {
  const bench::ScenarioConfig& config = plan.scenario;
  const bench::BenchConfig& bench = plan.bench;
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  const bool split = bench.can.environment == bench::CanEnvironment::kSplit;
  // In split placement the interface is the guest's, made when it boots.
  if (can && !split && bench.can.backend == "socketcan" &&
      !CanInterfaceExists(bench.can.interface)) {
    std::cerr << "error: CAN interface " << bench.can.interface << " does not exist here\n";
    return 1;
  }
  if (can && (std::string(kDdsBridgeExe).empty() || std::string(kServoEmulatorExe).empty() ||
              (split && std::string(kGatewayExe).empty()))) {
    std::cerr << "error: the bridge, the servo emulator or the CAN gateway was not built\n";
    return 1;
  }
  if (can) WarnIfFaultsAreLeftToExternalServos(config, bench);
  const std::vector<ClockOffset> clocks_before = MeasureClocks(options);
  const std::unique_ptr<ChildProcess> discovery_server = StartDiscoveryServer(bench, options);
  Recorder recorder(config, bench, bench.dds.domain_id, FedBackResolution(can, plan.mapping),
                    dds::ParticipantSecurity(bench, plan.path, "launcher"));
  std::unique_ptr<FaultCommander> faults;
  if (can && bench.faults.injection == bench::FaultInjection::kBridge) {
    faults = std::make_unique<FaultCommander>(recorder.participant(), &recorder.wakeup());
  }

  std::vector<bench::RunResult> results;
  std::vector<RunStats> stats;
  std::string error;
  bool interrupted = false;
  const auto t0 = Clock::now();
  for (std::size_t i = 0; i < config.controllers.size() && error.empty(); ++i) {
    const bench::ControllerKind kind = config.controllers[i];
    Run run(plan, options, recorder, faults.get());
    RunStats s;
    s.controller = kind;
    error = run.Execute(static_cast<std::uint32_t>(i + 1), kind, s);
    interrupted = run.interrupted();
    if (discovery_server) {
      s.discovery_server =
          discovery_server->Running() ? "running" : discovery_server->ExitDescription();
    }
    results.push_back(recorder.Result());
    s.error = error;
    stats.push_back(s);
    bench::WriteHistoryCsv(results.back(),
                           options.out_dir + "/history_" + bench::ToString(kind) + ".csv");
    if (!error.empty()) {
      std::cerr << "the record so far (" << results.back().control_steps << " steps) is kept in "
                << options.out_dir << "\n";
    }
  }
  const double wall_s = Seconds(Clock::now() - t0);
  const nlohmann::json offsets = ClockOffsetsAfter(options, clocks_before);
  // The links' counters are complete only once nothing sends any more.
  const nlohmann::json links = options.hosts ? options.hosts->StopLinks() : nlohmann::json();
  const nlohmann::json summary =
      WriteSummary(plan, options, results, stats, wall_s, offsets, links);
  std::cout << DescribeLinks(links);
  const can::BusConfig& bus = plan.mapping.bus;
  PrintSessionLine(config, bench, options, bus, wall_s);
  PrintSigmas(config, results, stats);
  PrintIntegrity(summary);
  if (bench.realtime_mode()) {
    const std::string latency_error = MergeRunLatency(bench, options, bus, stats, offsets);
    if (error.empty()) error = latency_error;
  }
  report::PrintMilComparison(std::cout, summary);
  if (error.empty()) DrawRunFigures(options.out_dir);
  std::cout << "results in " << options.out_dir << "/\n";
  if (interrupted) return report::kExitInterrupted;
  if (!error.empty()) return report::kExitRunFailed;
  for (const bench::RunResult& r : results) {
    if (r.diverged) return report::kExitDiverged;
  }
  return report::kExitComplete;
}

}  // namespace hgv::launcher
