#include "servo_emulator_app.h"

#include <algorithm>
#include <fstream>
#include <iostream>

#include "counters_json.h"
#include "hgv/can/bus_factory.h"
#include "hgv/can/write_hook_bus.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/can_placement.h"
#include "hgv/config/emulator_config_loader.h"
#include "hgv/config/run_plan.h"
#include "hgv/realtime/rt_stats.h"
#include "hgv/realtime/stop_signal.h"
#include "hgv/units.h"

namespace hgv::can {

EmulatorSetup LoadEmulatorSetup(const EmulatorOptions& options) {
  if (!options.plan_file.empty()) {
    const config::RunPlan plan = config::LoadRunPlan(options.plan_file);
    if (plan.bench.actuator_path != bench::ActuatorPath::kCan) {
      throw config::ConfigError(options.plan_file + ": bench.actuator_path is not can: no servos");
    }
    // The servos sit on the CAN side: in split placement that is the guest's vcan, not the
    // bridge's UDP link to the gateway.
    EmulatorSetup setup{plan.mapping, plan.emulator};
    setup.mapping.bus = config::CanSideBus(plan);
    return setup;
  }
  const std::string& path = options.config_file;
  return {config::LoadCanMappingFile(path), config::LoadEmulatorConfigFile(path)};
}

ServoEmulatorApp::ServoEmulatorApp(EmulatorOptions options)
    : options_(std::move(options)), setup_(LoadEmulatorSetup(options_)) {}

int ServoEmulatorApp::Run() {
  if (!ApplyOverrides()) return 2;
  SetUpRealtime();
  std::unique_ptr<CanBus> bus = MakeBus();
  bus->Open();
  ServoEmulator emu(setup_.mapping, setup_.emulator, *bus, ParseSurfaceList(options_.surfaces));
  EmulatorLatencyMarks marks(
      emu, *bus,
      options_.latency_log.empty()
          ? nullptr
          : std::make_unique<realtime::LatencyLogWriter>(options_.latency_log, 3));
  marks_ = &marks;
  emu.Start();
  realtime::InstallStopSignals();
  PrintStart(*bus);
  if (!options_.ready_file.empty()) std::ofstream(options_.ready_file) << "ready\n";
  Serve(emu, *bus, marks);
  marks.Close();
  marks_ = nullptr;
  bus->Close();
  nlohmann::json stats = StatsJson(emu);
  stats["bus_drops"] = DropCountersJson(*bus);
  if (!options_.stats_file.empty()) std::ofstream(options_.stats_file) << stats.dump(2) << "\n";
  nlohmann::json rejected = nlohmann::json::object();
  for (const auto& [surface, c] : stats.items()) {
    if (c.contains("commands_rejected")) rejected[surface] = c["commands_rejected"];
  }
  // The exit summary: every reject reason per surface and what the bus backend dropped.
  std::cerr << "hgv_servo_emulator: stopped; commands rejected " << rejected.dump()
            << "; bus drops " << stats["bus_drops"].dump() << "\n";
  return 0;
}

bool ServoEmulatorApp::ApplyOverrides() {
  CanMappingConfig& mapping = setup_.mapping;
  EmulatorConfig& emu = setup_.emulator;
  if (!options_.interface.empty()) mapping.bus.interface = options_.interface;
  if (options_.bitrate >= 0) mapping.bus.bitrate_emulation_bps = options_.bitrate;
  if (!options_.clock.empty()) emu.clock = *ParseEmulatorClock(options_.clock);  // CLI checked
  if (!options_.fault_profile.empty()) {
    emu.initial_profile = FindProfile(emu, options_.fault_profile);
    if (emu.initial_profile < 0) {
      std::cerr << "hgv_servo_emulator: --fault-profile: no profile '" << options_.fault_profile
                << "' in "
                << (options_.plan_file.empty() ? options_.config_file : options_.plan_file) << "\n";
      return false;
    }
  }
  if (options_.peer) mapping.bus = PeerBusConfig(mapping.bus);
  return true;
}

void ServoEmulatorApp::SetUpRealtime() const {
  realtime::RealtimeOptions rt = options_.rt;
  if (!options_.realtime && rt.fifo_priority <= 0 && rt.cpu_affinity.empty()) return;
  rt.lock_memory = options_.realtime;
  const realtime::RealtimeReport report = realtime::ApplyRealtimeOptions(rt);
  std::cerr << "hgv_servo_emulator: real-time set-up: " << report.Summary() << "\n";
  if (!options_.rt_stats.empty()) {
    std::ofstream(options_.rt_stats)
        << nlohmann::json{{"participant", "servo_emulator"},
                          {"setup", latency::RealtimeReportJson(report)}}
               .dump(2)
        << "\n";
  }
}

// Outermost: the feedback mark just before the frame goes to the (bit-rate emulated) bus.
std::unique_ptr<CanBus> ServoEmulatorApp::MakeBus() {
  return std::make_unique<WriteHookBus>(
      MakeCanBus(setup_.mapping.bus, /*with_bitrate_emulation=*/true, options_.candump_log,
                 options_.candump_name),
      [this](const CanFrame& f) {
        if (marks_) marks_->BeforeWrite(f, setup_.mapping);
      });
}

void ServoEmulatorApp::PrintStart(const CanBus& bus) const {
  const EmulatorConfig& emu = setup_.emulator;
  const int64_t bps = setup_.mapping.bus.bitrate_emulation_bps;
  std::cerr << "hgv_servo_emulator: " << options_.surfaces << " on " << bus.name() << ", clock "
            << EmulatorClockName(emu.clock) << ", fault profile "
            << emu.profiles[emu.initial_profile].name << ", bit-rate emulation "
            << (bps > 0 ? std::to_string(bps) + " bit/s" : std::string("off")) << "\n";
}

void ServoEmulatorApp::Serve(ServoEmulator& emu, CanBus& bus, EmulatorLatencyMarks& marks) const {
  const int64_t start = bus.NowNs();
  const int64_t end =
      options_.duration_s > 0 ? start + static_cast<int64_t>(options_.duration_s * 1e9) : INT64_MAX;
  while (!realtime::StopSignalled()) {
    const int64_t now = bus.NowNs();
    if (now >= end) break;
    const int64_t next = std::min(emu.Service(), end);
    const int64_t wait = std::clamp<int64_t>(next - bus.NowNs(), 0, 50'000'000);
    const ReadResult r = bus.Read(std::chrono::nanoseconds(wait));
    if (r.status == ReadStatus::kIoError) {
      std::cerr << "hgv_servo_emulator: read error " << r.error_number << "\n";
      break;
    }
    emu.OnRead(r);
    marks.AfterRead(r);
  }
}

nlohmann::json ServoEmulatorApp::StatsJson(const ServoEmulator& emu) const {
  nlohmann::json j;
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (!emu.emulates(i)) continue;
    const EmulatorCounters& c = emu.counters(i);
    const EmulatedServoStatus& s = emu.status(i);
    j[SurfaceName(i)] = {{"commands_accepted", c.commands_accepted},
                         {"commands_rejected", RejectedJson(c.commands_rejected)},
                         {"stale_commands", c.stale_commands},
                         {"fault_commands", c.fault_commands},
                         {"feedback_sent", c.feedback_sent},
                         {"heartbeats_sent", c.heartbeats_sent},
                         {"tx_would_block", c.tx_would_block},
                         {"command_timeouts", c.command_timeouts},
                         {"step_resyncs", c.step_resyncs},
                         {"run_starts", c.run_starts},
                         {"counter_resyncs", c.counter_resyncs},
                         {"state", static_cast<int>(s.state)},
                         {"time_s", s.time_s},
                         {"last_step", s.last_step},
                         {"position_deg", s.position_rad * kRadToDeg},
                         {"gain", s.applied.gain},
                         {"bias_deg", s.applied.bias_rad * kRadToDeg}};
  }
  return j;
}

}  // namespace hgv::can
