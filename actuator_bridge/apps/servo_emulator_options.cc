#include "servo_emulator_options.h"

#include <sstream>

#include "hgv/actuator/fault_profile.h"

namespace hgv::can {

void AddEmulatorOptions(CLI::App& app, EmulatorOptions& o) {
  // Exactly one of the two.
  CLI::Option_group* source = app.add_option_group("config", "where the mapping comes from");
  source->add_option("--plan", o.plan_file, "the launcher's run plan (<run>/plan.yaml)")
      ->check(CLI::ExistingFile);
  source->add_option("-c,--config", o.config_file, "CAN mapping YAML (with an emulator: section)")
      ->check(CLI::ExistingFile);
  source->require_option(1);
  app.add_option("-i,--interface", o.interface, "CAN interface, overrides bus.interface");
  app.add_option("--surfaces", o.surfaces, "comma-separated surfaces to emulate");
  app.add_option("--fault-profile", o.fault_profile, "initial fault profile, overrides the config");
  app.add_option("--clock", o.clock, "lockstep or realtime, overrides the config")
      ->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--bitrate", o.bitrate, "bit-rate emulation in bit/s (0: off), overrides config");
  app.add_option("--duration-s", o.duration_s, "stop after this long (0: until SIGINT/SIGTERM)");
  app.add_option("--stats-json", o.stats_file, "write counters here on exit");
  app.add_option("--ready-file", o.ready_file, "touch this file once listening");
  app.add_flag("--peer", o.peer,
               "be the other end of the mapping's link (cannelloni: local and remote swapped)");
  app.add_option("--candump-log", o.candump_log,
                 "record the bus as a candump -L log here (for backends candump cannot watch)");
  app.add_option("--candump-name", o.candump_name, "interface name in the candump log lines");
  app.add_option("--latency-log", o.latency_log,
                 "write the servo hops of the latency log here (bench/realtime/latency_log.h)");
  app.add_flag("--realtime", o.realtime, "real-time process set-up: lock memory (warn if refused)");
  app.add_option("--rt-fifo", o.rt.fifo_priority,
                 "SCHED_FIFO priority 1..99 (0: default scheduler)");
  app.add_option("--rt-cpus", o.rt.cpu_affinity, "CPU affinity (list of CPUs)");
  app.add_option("--rt-stats", o.rt_stats,
                 "write the real-time set-up as applied (JSON, the launcher's latency.json)");
}

unsigned ParseSurfaceList(const std::string& list) {
  unsigned mask = 0;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const std::optional<int> surface = actuator::ParseSurface(name);
    if (!surface) throw CLI::ValidationError("--surfaces", "unknown surface '" + name + "'");
    mask |= 1u << *surface;
  }
  return mask;
}

}  // namespace hgv::can
