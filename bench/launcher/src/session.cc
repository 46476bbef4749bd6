#include "hgv/launcher/session.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "hgv/launcher/can_setup.h"
#include "hgv/launcher/child_process.h"
#include "executables.h"
#include "hgv/launcher/fault_commander.h"
#include "hgv/report/report.h"
#include "hgv/can/bus_factory.h"
#include "hgv/node/bench_node.h"
#include "hgv/launcher/recorder.h"
#include "hgv/report/run_latency.h"
#include "hgv/launcher/summary_extras.h"

namespace hgv::launcher {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// The control steps of the scenario: what a run is asked for, and what an incomplete one missed.
std::uint64_t PlannedSteps(const bench::ScenarioConfig& config) {
  return static_cast<std::uint64_t>(std::lround(config.duration_s / config.steps.control_period_s));
}

struct Participant {
  std::string name;
  bool dds = false;                       // publishes a heartbeat
  std::unique_ptr<ChildProcess> process;  // null when external
};

class Run {
 public:
  Run(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
      const SessionOptions& options, Recorder& recorder, FaultCommander* faults, int domain_id,
      std::string mapping_path)
      : config_(config),
        bench_(bench),
        options_(options),
        recorder_(recorder),
        faults_(faults),
        domain_id_(domain_id),
        mapping_path_(std::move(mapping_path)) {}

  // Returns "" on success, else what went wrong (naming the participant).
  std::string Execute(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats);
  bool interrupted() const { return interrupted_; }

 private:
  std::vector<std::string> NodeArgs(const char* exe, std::uint32_t run_id) const;
  void Start(std::uint32_t run_id, const std::string& tag);
  std::string CheckHealth(bool running);
  bool StopRequested();
  void StopAll();
  std::string InjectFaults(std::uint32_t run_id, RunStats& stats);

  const bench::ScenarioConfig& config_;
  const bench::BenchConfig& bench_;
  const SessionOptions& options_;
  Recorder& recorder_;
  FaultCommander* faults_;  // null: the faults are not injected over DDS
  int domain_id_;
  std::string mapping_path_;
  std::vector<Participant> parts_;
  bool interrupted_ = false;
};

std::vector<std::string> Run::NodeArgs(const char* exe, std::uint32_t run_id) const {
  const auto& s = bench_.supervision;
  // clang-format off
  return {exe,
          "--config", config_.source_path,
          "--qos", bench_.dds.qos_profiles,
          "--participant-profile", bench_.dds.participant_profile,
          "--domain", std::to_string(domain_id_),
          "--run-id", std::to_string(run_id),
          "--heartbeat-period", std::to_string(s.heartbeat_period_s),
          "--start-timeout", std::to_string(s.start_timeout_s),
          "--step-timeout", std::to_string(s.step_timeout_s),
          "--resend-period", std::to_string(s.resend_period_s)};
  // clang-format on
}

// Real-time mode: where participant `name` of run `tag` leaves its latency hops and figures.
std::string LatencyLogPath(const std::string& out_dir, const std::string& name,
                           const std::string& tag) {
  return out_dir + "/latency/latency_" + name + "_" + tag + ".lat";
}
std::string RtStatsPath(const std::string& out_dir, const std::string& name,
                        const std::string& tag) {
  return out_dir + "/latency/rt_" + name + "_" + tag + ".json";
}

void Run::Start(std::uint32_t run_id, const std::string& tag) {
  const std::string logs = options_.out_dir + "/logs/";
  fs::create_directories(logs);
  const bool can = bench_.actuator_path == bench::ActuatorPath::kCan;
  const bool rt = bench_.realtime_mode();
  if (rt) fs::create_directories(options_.out_dir + "/latency");
  const auto rt_args = [&](const std::string& name, std::vector<std::string> argv) {
    if (!rt) return argv;
    argv.insert(argv.end(), {"--latency-log", LatencyLogPath(options_.out_dir, name, tag),
                             "--rt-stats", RtStatsPath(options_.out_dir, name, tag)});
    return argv;
  };
  const auto add = [&](const std::string& name, bool dds, bench::Launch launch,
                       std::vector<std::string> argv, std::string out = "") {
    Participant p{name, dds, nullptr};
    if (launch == bench::Launch::kLaunch) {
      const std::string log = logs + name + "_" + tag + ".log";
      p.process =
          std::make_unique<ChildProcess>(name, std::move(argv), out.empty() ? log : out, log);
    } else {
      // Started by hand, or replaced by something that speaks the same topics (or CAN frames).
      std::string line;
      for (const std::string& a : argv) line += (line.empty() ? "'" : " '") + a + "'";
      std::cout << tag << ": participant '" << name << "' is external; waiting for it"
                << (dds ? " (its heartbeat)" : "") << ". Start it with: " << line << "\n"
                << std::flush;
    }
    parts_.push_back(std::move(p));
  };
  if (can) {
    const can::BusConfig bus = BridgeBus(bench_);
    const bool watchable = can::CandumpCanWatch(bus);
    const std::string candump_log = options_.out_dir + "/candump_" + tag + ".log";
    if (bench_.can.candump && watchable) {
      add("candump", false, bench::Launch::kLaunch, {"/usr/bin/candump", "-L", bus.interface},
          candump_log);
    }
    // The servo emulator takes the other end of the link (cannelloni: local and remote swapped,
    // from the mapping) and, where candump cannot watch the bus, records it itself.
    std::vector<std::string> emu{
        kServoEmulatorExe, "--config",        mapping_path_,        "--clock",
        "lockstep",        "--fault-profile", kScenarioFaultProfile};
    if (watchable) {
      emu.insert(emu.end(), {"--interface", bus.interface});
    } else {
      emu.push_back("--peer");
      if (bench_.can.candump) emu.insert(emu.end(), {"--candump-log", candump_log});
    }
    if (rt) {
      const auto& s = bench_.realtime.servo_emulator;
      emu.insert(emu.end(), {"--latency-log", LatencyLogPath(options_.out_dir, "servo", tag)});
      if (bench_.realtime.lock_memory) emu.push_back("--realtime");
      if (s.fifo_priority > 0)
        emu.insert(emu.end(), {"--rt-fifo", std::to_string(s.fifo_priority)});
      if (!s.cpus.empty()) {
        emu.push_back("--rt-cpus");
        for (int c : s.cpus) emu.push_back(std::to_string(c));
      }
    }
    add("servo_emulator", false, bench_.participants.servo_emulator, emu);
    std::vector<std::string> bridge = rt_args("bridge", NodeArgs(kDdsBridgeExe, run_id));
    bridge.insert(bridge.end(), {"--interface", bus.interface, "--mapping", mapping_path_});
    add("bridge", true, bench_.participants.bridge, bridge);
  }
  add("controller", true, bench_.participants.controller,
      rt_args("controller", NodeArgs(kControllerNodeExe, run_id)));
  add("plant", true, bench_.participants.plant, rt_args("plant", NodeArgs(kPlantNodeExe, run_id)));
}

bool Run::StopRequested() {
  if (dds::StopSignalled()) interrupted_ = true;
  if (!options_.stop_file.empty() && fs::exists(options_.stop_file)) interrupted_ = true;
  return interrupted_;
}

// A participant that died, failed or fell silent, or "" if all are well.
std::string Run::CheckHealth(bool running) {
  for (auto& p : parts_) {
    if (p.process && !p.process->Running()) {
      return "participant '" + p.name + "' (pid " + std::to_string(p.process->pid()) + ") " +
             p.process->ExitDescription() + (running ? " during the run" : " before the start") +
             "; its log: " + p.process->log_path();
    }
  }
  const auto now = Clock::now();
  for (const auto& p : parts_) {
    if (!p.dds) continue;
    auto it = recorder_.participants().find(p.name);
    if (it == recorder_.participants().end()) continue;
    const ParticipantStatus& s = it->second;
    if (s.state == dds::NodeState::kFailed) {
      return "participant '" + p.name + "' failed at step " + std::to_string(s.step) + ": " +
             s.detail;
    }
    if (Seconds(now - s.last_heard) > bench_.supervision.silence_timeout_s) {
      return "participant '" + p.name + "' fell silent: no heartbeat for " +
             std::to_string(Seconds(now - s.last_heard)) + " s (last at step " +
             std::to_string(s.step) + ", " + dds::ToString(s.state) + ")";
    }
  }
  const std::string dds_errors = recorder_.DdsErrors();
  if (!dds_errors.empty()) return "launcher: " + dds_errors;
  return "";
}

void Run::StopAll() {
  recorder_.SendStop();
  // DDS nodes leave on the stop command; the rest (servo emulator, candump) on SIGTERM.
  for (auto& p : parts_) {
    if (p.process && p.dds) p.process->WaitExit(std::chrono::milliseconds(10000));
  }
  for (auto& p : parts_) {
    if (p.process) p.process->Terminate(std::chrono::milliseconds(3000));
  }
}

// bench.faults.injection: bridge. Sends each surface's fault and waits, supervising, until the
// bridge has acknowledged all three: a refusal, a dead participant or no answer within
// start_timeout_s stops the start. Returns "" when every fault is in place.
std::string Run::InjectFaults(std::uint32_t run_id, RunStats& stats) {
  faults_->Send(run_id, config_.faults);
  const auto deadline =
      Clock::now() + std::chrono::duration<double>(bench_.supervision.start_timeout_s);
  std::string error;
  while (error.empty()) {
    recorder_.Poll();
    faults_->Poll();
    if (faults_->complete()) break;
    if (StopRequested()) error = "interrupted before the start";
    if (error.empty()) error = CheckHealth(false);
    if (error.empty() && !faults_->error().empty()) error = "launcher: " + faults_->error();
    if (error.empty() && Clock::now() > deadline) {
      error = "the bridge did not acknowledge the fault commands within " +
              std::to_string(bench_.supervision.start_timeout_s) + " s: " + faults_->Missing();
    }
    recorder_.wakeup().WaitFor(std::chrono::milliseconds(20), [] { return false; });
  }
  stats.fault_injection = faults_->Summary();
  if (error.empty() && !faults_->Rejections().empty()) {
    error = "the bridge refused the scenario's fault: " + faults_->Rejections();
  }
  if (error.empty()) {
    std::cout << "faults acknowledged by the bridge (command path):";
    for (const auto& [surface, s] : stats.fault_injection["surfaces"].items()) {
      std::cout << " " << surface << " " << s["applied"]["mode"].get<std::string>();
    }
    std::cout << "\n" << std::flush;
  }
  return error;
}

std::string Run::Execute(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats) {
  const std::string tag = bench::ToString(kind);
  recorder_.BeginRun(run_id, kind);
  const auto t0 = Clock::now();
  std::string error;
  try {
    Start(run_id, tag);
  } catch (const std::exception& e) {
    error = e.what();
  }

  // Discovery and matching: every DDS participant says it is ready (all its readers and writers
  // matched), and the launcher's own readers are matched. No fixed sleeps.
  const auto ready = [&] {
    if (!recorder_.recorder_matched()) return false;
    for (const auto& p : parts_) {
      if (!p.dds) continue;
      auto it = recorder_.participants().find(p.name);
      if (it == recorder_.participants().end() || it->second.state != dds::NodeState::kReady) {
        return false;
      }
    }
    return true;
  };
  const auto start_deadline =
      t0 + std::chrono::duration<double>(bench_.supervision.start_timeout_s);
  while (error.empty()) {
    recorder_.Poll();
    if (ready()) break;
    if (StopRequested()) {
      error = "interrupted before the start";
      break;
    }
    // Before the start a participant is not silent yet, only not ready. One that failed (QoS that
    // cannot match, a CAN interface missing) says why in its last heartbeat.
    for (const auto& [name, s] : recorder_.participants()) {
      if (error.empty() && s.state == dds::NodeState::kFailed) {
        error = "participant '" + name + "' failed before the start: " + s.detail;
      }
    }
    if (error.empty() && !recorder_.DdsErrors().empty()) {
      error = "launcher: QoS cannot match: " + recorder_.DdsErrors();
    }
    for (auto& p : parts_) {
      if (error.empty() && p.process && !p.process->Running()) {
        error = "participant '" + p.name + "' " + p.process->ExitDescription() +
                " before the start; its log: " + p.process->log_path();
        // Its failure heartbeat may still be on its way: wait briefly for the reason.
        recorder_.wakeup().WaitFor(std::chrono::milliseconds(500), [&] {
          recorder_.Poll();
          auto it = recorder_.participants().find(p.name);
          return it != recorder_.participants().end() &&
                 it->second.state == dds::NodeState::kFailed;
        });
        auto it = recorder_.participants().find(p.name);
        if (it != recorder_.participants().end() && it->second.state == dds::NodeState::kFailed) {
          error += " (it said: " + it->second.detail + ")";
        }
      }
    }
    if (error.empty() && Clock::now() > start_deadline) {
      error = "not ready within " + std::to_string(bench_.supervision.start_timeout_s) + " s:";
      for (const auto& p : parts_) {
        if (!p.dds) continue;
        auto it = recorder_.participants().find(p.name);
        if (it == recorder_.participants().end()) {
          error += " '" + p.name + "' never heard;";
        } else if (it->second.state != dds::NodeState::kReady) {
          error += " '" + p.name + "' " + dds::ToString(it->second.state) + " (" +
                   it->second.detail + ");";
        }
      }
      if (!recorder_.recorder_matched()) error += " the recorder has no plant/controller match;";
    }
    recorder_.wakeup().WaitFor(std::chrono::milliseconds(50), [] { return false; });
  }
  if (error.empty() && faults_ != nullptr) error = InjectFaults(run_id, stats);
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
    std::uint64_t last_progress = 0;
    auto last_progress_time = Clock::now();
    auto last_print = Clock::now();
    while (true) {
      recorder_.Poll();
      if (recorder_.complete()) break;
      if (StopRequested()) {
        error = "interrupted at step " + std::to_string(recorder_.steps_recorded());
        break;
      }
      error = CheckHealth(true);
      if (!error.empty()) break;
      const auto now = Clock::now();
      if (recorder_.steps_recorded() != last_progress) {
        last_progress = recorder_.steps_recorded();
        last_progress_time = now;
      } else if (Seconds(now - last_progress_time) > bench_.supervision.step_timeout_s) {
        error = "lockstep stalled at step " + std::to_string(last_progress) + " for " +
                std::to_string(bench_.supervision.step_timeout_s) + " s; last steps:";
        for (const auto& [name, s] : recorder_.participants()) {
          error += " " + name + " " + std::to_string(s.step);
        }
        break;
      }
      if (Seconds(now - last_print) > 5.0) {
        last_print = now;
        std::cout << tag << ": step " << last_progress << "/" << steps << " ("
                  << static_cast<int>(100.0 * last_progress / steps) << " %), "
                  << static_cast<int>(Seconds(now - t_start)) << " s\n"
                  << std::flush;
      }
      recorder_.wakeup().WaitFor(std::chrono::milliseconds(50),
                                 [&] { return recorder_.complete(); });
    }
  }
  stats.run_s = Seconds(Clock::now() - t_start);
  StopAll();
  recorder_.Poll();
  stats.steps = recorder_.steps_recorded();
  stats.deadline_misses = recorder_.deadline_misses();
  for (const auto& [name, s] : recorder_.participants()) stats.last_detail[name] = s.detail;
  parts_.clear();
  return error;
}

int AutoDomain() {
  return 1 + static_cast<int>(getpid() % 200);
}

}  // namespace

int RunSession(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
               const SessionOptions& options) {
  const bool can = bench.actuator_path == bench::ActuatorPath::kCan;
  if (can && bench.can.backend == "socketcan" &&
      !fs::exists("/sys/class/net/" + bench.can.interface)) {
    std::cerr << "error: CAN interface " << bench.can.interface << " does not exist here\n";
    return 1;
  }
  if (can && (std::string(kDdsBridgeExe).empty() || std::string(kServoEmulatorExe).empty())) {
    std::cerr << "error: the bridge or the servo emulator was not built\n";
    return 1;
  }
  bool any_fault = false;
  for (const auto& f : config.faults) any_fault |= f.mode != actuator::FaultMode::kNone;
  if (can && any_fault && bench.participants.servo_emulator == bench::Launch::kExternal &&
      bench.faults.injection == bench::FaultInjection::kServoEmulator) {
    std::cerr << "warning: the scenario's faults are left to the external servos (bench.faults."
                 "injection: servo_emulator); real servos do not run them: use injection: bridge\n";
  }
  const int domain = bench.dds.domain_id >= 0 ? bench.dds.domain_id : AutoDomain();
  // Written and checked by the launcher before the session (PrepareCanMapping).
  const std::string mapping = can ? CanMappingPath(options.out_dir) : "";
  Recorder recorder(config, bench, domain);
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
    Run run(config, bench, options, recorder, faults.get(), domain, mapping);
    RunStats s;
    s.controller = kind;
    error = run.Execute(static_cast<std::uint32_t>(i + 1), kind, s);
    interrupted = run.interrupted();
    results.push_back(recorder.Result());
    s.error = error;
    stats.push_back(s);
    bench::WriteHistoryCsv(results.back(),
                           options.out_dir + "/history_" + bench::ToString(kind) + ".csv");
    if (!error.empty()) {
      std::cerr << "error: " << bench::ToString(kind) << " run: " << error << "\n"
                << "the record so far (" << results.back().control_steps << " steps) is kept in "
                << options.out_dir << "\n";
    }
  }
  const double wall_s = Seconds(Clock::now() - t0);
  const nlohmann::json summary =
      WriteSummary(config, bench, options, results, stats, domain, wall_s);
  const can::BusConfig bus = BridgeBus(bench);
  std::cout << "scenario " << config.name << " (" << config.source_path << "), "
            << config.duration_s << " s, noise seed " << config.seed << ", " << bench.mode
            << " over DDS"
            << (can ? " and CAN (" + can::DescribeBus(bus) + ")"
                    : std::string(" (actuators in the plant)"))
            << ", " << options.environment << ", " << wall_s << " s wall\n";
  // A run that recorded nothing has no sigma; one that ended early has one over what it ran.
  std::vector<bench::RunResult> recorded;
  for (const bench::RunResult& r : results) {
    if (r.control_steps > 0) recorded.push_back(r);
  }
  if (recorded.empty()) {
    std::cout << "no step was recorded: no sigma table\n";
  } else {
    bench::PrintSigmaTable(std::cout, recorded);
  }
  const std::uint64_t planned = PlannedSteps(config);
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (!stats[i].error.empty() && results[i].control_steps > 0) {
      std::cout << "WARNING: the " << bench::ToString(results[i].controller)
                << " run is incomplete: its sigma covers " << results[i].control_steps << " of "
                << planned << " steps\n";
    }
  }
  if (bench.realtime_mode()) {
    // Every hop of every run, merged: latency.json, the histogram dump and PNG, the table.
    std::vector<latency::RunLatencyFiles> files;
    for (const RunStats& s : stats) {
      const std::string tag = bench::ToString(s.controller);
      latency::RunLatencyFiles f{tag, {}, RtStatsPath(options.out_dir, "plant", tag), {}};
      for (const char* name : {"plant", "controller", "bridge", "servo"}) {
        f.logs.push_back(LatencyLogPath(options.out_dir, name, tag));
      }
      for (const char* name : {"controller", "bridge"}) {
        f.other_stats.push_back(RtStatsPath(options.out_dir, name, tag));
      }
      files.push_back(f);
    }
    latency::RunLatencyOptions lo;
    lo.out_dir = options.out_dir;
    lo.plot_script = std::string(kSourceDir) + "/bench/report/scripts/latency_log.py";
    lo.extra = {{"can_backend", can ? can::DescribeBus(bus) : std::string("none")},
                {"environment", options.environment},
                {"mode", bench.mode},
                {"rate_hz", bench.realtime.plant.rate_hz}};
    try {
      latency::WriteRunLatency(files, lo, std::cout);
    } catch (const std::exception& e) {
      std::cerr << "error: latency report: " << e.what() << "\n";
      if (error.empty()) error = e.what();
    }
  }
  PrintMilComparison(std::cout, summary);
  if (error.empty()) RunPlots(options.out_dir);
  std::cout << "results in " << options.out_dir << "/\n";
  if (interrupted) return 130;
  return error.empty() ? 0 : 1;
}

}  // namespace hgv::launcher
