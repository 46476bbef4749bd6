// How each participant of a run is started: its command line (Run::NodeArgs: the run plan and
// the run id, all else is in the plan) and the process set of one run (Run::Start: candump, servo
// emulator, bridge, controller, plant; in split placement the guest with the CAN side first;
// external ones get the command to start them by hand).
#include <filesystem>
#include <fstream>
#include <iostream>

#include "executables.h"
#include "hgv/can/bus_factory.h"
#include "hgv/launcher/can_guest.h"
#include "hgv/launcher/host_network.h"
#include "run.h"

namespace hgv::launcher {

namespace fs = std::filesystem;

std::vector<std::string> Run::NodeArgs(const char* exe, std::uint32_t run_id) const {
  return {exe, "--plan", plan_.path, "--run-id", std::to_string(run_id)};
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

// Where the bridge's CAN half and the servo emulator leave their counters at exit (summary.json
// takes them in: controllers.<c>.bench.can).
std::string CanReportPath(const std::string& out_dir, const std::string& name,
                          const std::string& tag) {
  return out_dir + "/logs/can_" + name + "_" + tag + ".json";
}

// Where a DDS node leaves what its readers dropped and whose start/stop/faults it obeyed.
std::string IntegrityReportPath(const std::string& out_dir, const std::string& name,
                                const std::string& tag) {
  return out_dir + "/logs/integrity_" + name + "_" + tag + ".json";
}

nlohmann::json Run::ReadIntegrityReports(const std::string& tag) const {
  nlohmann::json j;
  for (const Participant& p : parts_) {
    if (!p.dds) continue;
    std::ifstream in(IntegrityReportPath(options_.out_dir, p.name, tag));
    // Absent where the participant is external without the option, or was killed.
    j[p.name] = in ? nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false) : nullptr;
  }
  return j;
}

// The servo emulator runs the plan's can_mapping (lockstep clock, the scenario's faults); it
// takes the other end of the link (cannelloni: local and remote swapped) and, where candump
// cannot watch the bus, records it itself.
std::vector<std::string> Run::EmulatorArgv(const std::string& tag, bool watchable) const {
  std::vector<std::string> emu{kServoEmulatorExe, "--plan", plan_.path, "--stats-json",
                               CanReportPath(options_.out_dir, "servo_emulator", tag)};
  if (!watchable) {
    emu.push_back("--peer");
    if (bench_.can.candump) {
      emu.insert(emu.end(), {"--candump-log", options_.out_dir + "/candump_" + tag + ".log"});
    }
  }
  if (bench_.realtime_mode()) {
    const auto& s = bench_.realtime.servo_emulator;
    emu.insert(emu.end(), {"--latency-log", LatencyLogPath(options_.out_dir, "servo", tag),
                           "--rt-stats", RtStatsPath(options_.out_dir, "servo_emulator", tag)});
    if (bench_.realtime.lock_memory) emu.push_back("--realtime");
    if (s.fifo_priority > 0) emu.insert(emu.end(), {"--rt-fifo", std::to_string(s.fifo_priority)});
    if (!s.cpus.empty()) {
      emu.push_back("--rt-cpus");
      for (int c : s.cpus) emu.push_back(std::to_string(c));
    }
  }
  return emu;
}

void Run::Start(std::uint32_t run_id, const std::string& tag) {
  const std::string logs = options_.out_dir + "/logs/";
  fs::create_directories(logs);
  const bool can = bench_.actuator_path == bench::ActuatorPath::kCan;
  const bool rt = bench_.realtime_mode();
  if (rt) fs::create_directories(options_.out_dir + "/latency");
  // Every DDS node: its integrity report; real time: its latency hops and figures.
  const auto rt_args = [&](const std::string& name, std::vector<std::string> argv) {
    argv.insert(argv.end(),
                {"--integrity-report", IntegrityReportPath(options_.out_dir, name, tag)});
    if (!rt) return argv;
    argv.insert(argv.end(), {"--latency-log", LatencyLogPath(options_.out_dir, name, tag),
                             "--rt-stats", RtStatsPath(options_.out_dir, name, tag)});
    return argv;
  };
  const auto add = [&](const std::string& name, bool dds, bench::Launch launch,
                       std::vector<std::string> argv, std::string out = "") {
    Participant p{name, dds, nullptr};
    // bench.hosts: a remote host's participants are started there by hand; a netns host's here,
    // inside its namespace.
    const bench::HostConfig* host = bench_.hosts.HostOf(PlacementName(name));
    const bool remote = host != nullptr && host->kind == bench::HostKind::kRemote;
    if (launch == bench::Launch::kLaunch && !remote) {
      const std::string log = logs + name + "_" + tag + ".log";
      const auto ns = host ? options_.host_netns.find(host->name) : options_.host_netns.end();
      p.process =
          std::make_unique<ChildProcess>(name, std::move(argv), out.empty() ? log : out, log,
                                         ns == options_.host_netns.end() ? "" : ns->second);
    } else {
      PrintExternalStart(tag, name, dds, argv);
    }
    parts_.push_back(std::move(p));
  };
  if (can && bench_.can.environment == bench::CanEnvironment::kSplit) {
    // The CAN side in its guest first: the bridge's heartbeat wait needs the servos up.
    guest_ = std::make_unique<CanGuest>(plan_, options_.out_dir, tag, EmulatorArgv(tag, true));
    add("can_guest", false, bench::Launch::kLaunch, guest_->KernelArgv(), guest_->console_log());
    WaitGuestReady();
  } else if (can) {
    const can::BusConfig& bus = plan_.mapping.bus;
    const bool watchable = can::CandumpCanWatch(bus);
    if (bench_.can.candump && watchable) {
      add("candump", false, bench::Launch::kLaunch, {"/usr/bin/candump", "-L", bus.interface},
          options_.out_dir + "/candump_" + tag + ".log");
    }
    if (bench_.can.actuator_command.empty()) {
      add("servo_emulator", false, bench_.participants.servo_emulator,
          EmulatorArgv(tag, watchable));
    } else {
      add("actuator", false, bench::Launch::kLaunch,
          {"/bin/sh", "-c", ActuatorCommandLine(plan_, options_.out_dir)});
    }
  }
  if (can) {
    std::vector<std::string> bridge = rt_args("bridge", NodeArgs(kDdsBridgeExe, run_id));
    bridge.insert(bridge.end(), {"--can-report", CanReportPath(options_.out_dir, "bridge", tag)});
    add("bridge", true, bench_.participants.bridge, bridge);
  }
  add("controller", true, bench_.participants.controller,
      rt_args("controller", NodeArgs(kControllerNodeExe, run_id)));
  add("plant", true, bench_.participants.plant, rt_args("plant", NodeArgs(kPlantNodeExe, run_id)));
}

nlohmann::json Run::ReadCanReports(const std::string& tag) const {
  nlohmann::json j;
  for (const char* name : {"bridge", "servo_emulator"}) {
    std::ifstream in(CanReportPath(options_.out_dir, name, tag));
    // Absent where the participant is external or was killed before its exit report.
    j[name] = in ? nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false) : nullptr;
  }
  return j;
}

// Started by hand, or replaced by something that speaks the same topics (or CAN frames).
void Run::PrintExternalStart(const std::string& tag, const std::string& name, bool dds,
                             const std::vector<std::string>& argv) const {
  std::string line;
  for (const std::string& a : argv) line += (line.empty() ? "'" : " '") + a + "'";
  const bench::HostConfig* host = bench_.hosts.HostOf(PlacementName(name));
  const std::string where = host != nullptr && host->kind == bench::HostKind::kRemote
                                ? " on remote host " + host->name + " (" + host->address +
                                      "; with a copy of " + options_.out_dir + "'s plan.yaml" +
                                      (bench_.hosts.cross_host() ? " and dds/" : "") +
                                      " at the same path there)"
                                : std::string();
  std::cout << tag << ": participant '" << name << "' is external" << where << "; waiting for it"
            << (dds ? " (its heartbeat)" : "") << ". Start it with: " << line
            << (name == "servo_emulator" ? " (or servos of your own: their CAN mapping is " +
                                               ExternalCanMappingPath(options_.out_dir) + ")"
                                         : "")
            << "\n"
            << std::flush;
}

}  // namespace hgv::launcher
