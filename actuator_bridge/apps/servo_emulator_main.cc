// hgv_servo_emulator: the three surface servos on a CAN interface (README.md). Ends on SIGINT or
// SIGTERM, or after --duration-s, and then writes its counters as JSON.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "hgv/can/bus_factory.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/emulator_config_loader.h"
#include "hgv/can/emulator_config.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/can/write_hook_bus.h"
#include "hgv/realtime/process_setup.h"
#include "emulator_latency.h"
#include "run_control.h"

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

unsigned ParseSurfaces(const std::string& list) {
  unsigned mask = 0;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    bool found = false;
    for (int i = 0; i < hgv::can::kSurfaceCount; ++i) {
      if (name == hgv::can::SurfaceName(i)) {
        mask |= 1u << i;
        found = true;
      }
    }
    if (!found) throw CLI::ValidationError("--surfaces", "unknown surface '" + name + "'");
  }
  return mask;
}

nlohmann::json Stats(const hgv::can::ServoEmulator& emu) {
  using hgv::can::RejectReason;
  nlohmann::json j;
  for (int i = 0; i < hgv::can::kSurfaceCount; ++i) {
    if (!emu.emulates(i)) continue;
    const auto& c = emu.counters(i);
    const auto& s = emu.status(i);
    nlohmann::json rejected;
    for (int r = 0; r < hgv::can::kRejectReasonCount; ++r) {
      rejected[hgv::can::RejectReasonName(static_cast<RejectReason>(r))] = c.commands_rejected[r];
    }
    j[hgv::can::SurfaceName(i)] = {{"commands_accepted", c.commands_accepted},
                                   {"commands_rejected", rejected},
                                   {"stale_commands", c.stale_commands},
                                   {"fault_commands", c.fault_commands},
                                   {"feedback_sent", c.feedback_sent},
                                   {"heartbeats_sent", c.heartbeats_sent},
                                   {"tx_would_block", c.tx_would_block},
                                   {"command_timeouts", c.command_timeouts},
                                   {"state", static_cast<int>(s.state)},
                                   {"time_s", s.time_s},
                                   {"last_step", s.last_step},
                                   {"position_deg", s.position_rad * kDegPerRad},
                                   {"gain", s.applied.gain},
                                   {"bias_deg", s.applied.bias_rad * kDegPerRad}};
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Emulated hydraulic surface servos on SocketCAN (see actuator_bridge/README.md)"};
  std::string config_file;
  std::string interface;
  std::string surfaces = "aileron,elevator,rudder";
  std::string fault_profile;
  std::string clock;
  int64_t bitrate = -1;
  double duration_s = 0.0;
  std::string stats_file;
  std::string ready_file;
  bool peer = false;
  std::string candump_log;
  std::string candump_name = "can0";
  std::string latency_log;
  hgv::realtime::RealtimeOptions rt;
  rt.lock_memory = false;
  bool realtime = false;
  app.add_option("-c,--config", config_file, "CAN mapping YAML (with an emulator: section)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-i,--interface", interface, "CAN interface, overrides bus.interface");
  app.add_option("--surfaces", surfaces, "comma-separated surfaces to emulate");
  app.add_option("--fault-profile", fault_profile, "initial fault profile, overrides the config");
  app.add_option("--clock", clock, "lockstep or realtime, overrides the config")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--bitrate", bitrate, "bit-rate emulation in bit/s (0: off), overrides config");
  app.add_option("--duration-s", duration_s, "stop after this long (0: until SIGINT/SIGTERM)");
  app.add_option("--stats-json", stats_file, "write counters here on exit");
  app.add_option("--ready-file", ready_file, "touch this file once listening");
  app.add_flag("--peer", peer,
               "be the other end of the mapping's link (cannelloni: local and remote swapped)");
  app.add_option("--candump-log", candump_log,
                 "record the bus as a candump -L log here (for backends candump cannot watch)");
  app.add_option("--candump-name", candump_name, "interface name in the candump log lines");
  app.add_option("--latency-log", latency_log,
                 "write the servo hops of the latency log here (bench/realtime/latency_log.h)");
  app.add_flag("--realtime", realtime, "real-time process set-up: lock memory (warn if refused)");
  app.add_option("--rt-fifo", rt.fifo_priority, "SCHED_FIFO priority 1..99 (0: default scheduler)");
  app.add_option("--rt-cpus", rt.cpu_affinity, "CPU affinity (list of CPUs)");
  CLI11_PARSE(app, argc, argv);

  try {
    hgv::can::CanMappingConfig mapping = hgv::config::LoadCanMappingFile(config_file);
    hgv::can::EmulatorConfig emu_config = hgv::config::LoadEmulatorConfigFile(config_file);
    if (!interface.empty()) mapping.bus.interface = interface;
    if (bitrate >= 0) mapping.bus.bitrate_emulation_bps = bitrate;
    if (!clock.empty()) {
      emu_config.clock = clock == "lockstep" ? hgv::can::EmulatorClock::kLockstep
                                             : hgv::can::EmulatorClock::kRealtime;
    }
    if (!fault_profile.empty()) {
      emu_config.initial_profile = hgv::can::FindProfile(emu_config, fault_profile);
      if (emu_config.initial_profile < 0) {
        std::cerr << "hgv_servo_emulator: --fault-profile: no profile '" << fault_profile << "' in "
                  << config_file << "\n";
        return 2;
      }
    }
    if (peer) mapping.bus = hgv::can::PeerBusConfig(mapping.bus);
    if (realtime || rt.fifo_priority > 0 || !rt.cpu_affinity.empty()) {
      rt.lock_memory = realtime;
      const hgv::realtime::RealtimeReport report = hgv::realtime::ApplyRealtimeOptions(rt);
      std::cerr << "hgv_servo_emulator: real-time set-up: " << report.Summary() << "\n";
    }
    // Outermost: the feedback mark just before the frame goes to the (bit-rate emulated) bus.
    hgv::can::EmulatorLatencyMarks* marks_ptr = nullptr;
    std::unique_ptr<hgv::can::CanBus> bus = std::make_unique<hgv::can::WriteHookBus>(
        hgv::can::MakeCanBus(mapping.bus, /*with_bitrate_emulation=*/true, candump_log,
                             candump_name),
        [&](const hgv::can::CanFrame& f) {
          if (marks_ptr) marks_ptr->BeforeWrite(f, mapping);
        });
    bus->Open();
    hgv::can::ServoEmulator emu(mapping, emu_config, *bus, ParseSurfaces(surfaces));
    hgv::can::EmulatorLatencyMarks marks(
        emu, *bus,
        latency_log.empty() ? nullptr
                            : std::make_unique<hgv::realtime::LatencyLogWriter>(latency_log, 3));
    marks_ptr = &marks;
    emu.Start();
    hgv::can::InstallStopHandlers();
    std::cerr << "hgv_servo_emulator: " << surfaces << " on " << bus->name() << ", clock "
              << (emu_config.clock == hgv::can::EmulatorClock::kLockstep ? "lockstep" : "realtime")
              << ", fault profile " << emu_config.profiles[emu_config.initial_profile].name
              << ", bit-rate emulation "
              << (mapping.bus.bitrate_emulation_bps > 0
                      ? std::to_string(mapping.bus.bitrate_emulation_bps) + " bit/s"
                      : std::string("off"))
              << "\n";
    if (!ready_file.empty()) std::ofstream(ready_file) << "ready\n";
    const int64_t start = bus->NowNs();
    const int64_t end = duration_s > 0 ? start + static_cast<int64_t>(duration_s * 1e9) : INT64_MAX;
    while (!hgv::can::StopRequested()) {
      const int64_t now = bus->NowNs();
      if (now >= end) break;
      const int64_t next = std::min(emu.Service(), end);
      const int64_t wait = std::clamp<int64_t>(next - bus->NowNs(), 0, 50'000'000);
      const hgv::can::ReadResult r = bus->Read(std::chrono::nanoseconds(wait));
      if (r.status == hgv::can::ReadStatus::kIoError) {
        std::cerr << "hgv_servo_emulator: read error " << r.error_number << "\n";
        break;
      }
      emu.OnRead(r);
      marks.AfterRead(r);
    }
    marks.Close();
    bus->Close();
    const nlohmann::json stats = Stats(emu);
    if (!stats_file.empty()) std::ofstream(stats_file) << stats.dump(2) << "\n";
    std::cerr << "hgv_servo_emulator: stopped\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hgv_servo_emulator: " << e.what() << "\n";
    return 1;
  }
}
