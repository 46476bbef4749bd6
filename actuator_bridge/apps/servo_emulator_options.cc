#include "servo_emulator_options.h"

#include <sstream>

#include "hgv/actuator/fault_profile.h"

namespace hgv::can {

void AddEmulatorOptions(cmdline::App& app, EmulatorOptions& o) {
  // Exactly one of the two.
  cmdline::OptionGroup source = app.AddOptionGroup("config", "where the mapping comes from");
  source.AddOption("--plan", o.plan_file, "the launcher's run plan (<run>/plan.yaml)")
      .Check(cmdline::Check::ExistingFile());
  source.AddOption("-c,--config", o.config_file, "CAN mapping YAML (with an emulator: section)")
      .Check(cmdline::Check::ExistingFile());
  source.RequireOption(1);
  app.AddOption("-i,--interface", o.interface, "CAN interface, overrides bus.interface");
  app.AddOption("--surfaces", o.surfaces, "comma-separated surfaces to emulate");
  app.AddOption("--fault-profile", o.fault_profile, "initial fault profile, overrides the config");
  app.AddOption("--clock", o.clock, "lockstep or realtime, overrides the config")
      .Check(cmdline::Check::IsMember({"lockstep", "realtime"}));
  app.AddOption("--bitrate", o.bitrate, "bit-rate emulation in bit/s (0: off), overrides config");
  app.AddOption("--duration-s", o.duration_s, "stop after this long (0: until SIGINT/SIGTERM)");
  app.AddOption("--stats-json", o.stats_file, "write counters here on exit");
  app.AddOption("--ready-file", o.ready_file, "touch this file once listening");
  app.AddFlag("--peer", o.peer,
              "be the other end of the mapping's link (cannelloni: local and remote swapped)");
  app.AddOption("--candump-log", o.candump_log,
                "record the bus as a candump -L log here (for backends candump cannot watch)");
  app.AddOption("--candump-name", o.candump_name, "interface name in the candump log lines");
  app.AddOption("--latency-log", o.latency_log,
                "write the servo hops of the latency log here (bench/realtime/latency_log.h)");
  app.AddFlag("--realtime", o.realtime, "real-time process set-up: lock memory (warn if refused)");
  app.AddOption("--rt-fifo", o.rt.fifo_priority,
                "SCHED_FIFO priority 1..99 (0: default scheduler)");
  app.AddOption("--rt-cpus", o.rt.cpu_affinity, "CPU affinity (list of CPUs)");
  app.AddOption("--rt-stats", o.rt_stats,
                "write the real-time set-up as applied (JSON, the launcher's latency.json)");
}

unsigned ParseSurfaceList(const std::string& list) {
  unsigned mask = 0;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const std::optional<int> surface = actuator::ParseSurface(name);
    if (!surface) throw cmdline::ValidationError("--surfaces", "unknown surface '" + name + "'");
    mask |= 1u << *surface;
  }
  return mask;
}

}  // namespace hgv::can
