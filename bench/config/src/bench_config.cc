#include "hgv/config/bench_config.h"

#include <cmath>
#include <filesystem>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/can/cannelloni_spec.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/yaml_reader.h"
#include "host_reader.h"

namespace hgv::bench {

namespace {

using config::EnumTable;
using config::YamlReader;

const EnumTable<std::string> kModes{{"lockstep", "lockstep"}, {"realtime", "realtime"}};
const EnumTable<ActuatorPath> kActuatorPaths{{ActuatorPath::kCan, "can"},
                                             {ActuatorPath::kPlant, "plant"}};
const EnumTable<std::string> kCanBackends{{"socketcan", "socketcan"}, {"cannelloni", "cannelloni"}};
const EnumTable<CanEnvironment> kCanEnvironments{{CanEnvironment::kAuto, "auto"},
                                                 {CanEnvironment::kHost, "host"},
                                                 {CanEnvironment::kSplit, "split"},
                                                 {CanEnvironment::kAllInGuest, "all_in_guest"}};
const EnumTable<FaultInjection> kFaultInjections{{FaultInjection::kServoEmulator, "servo_emulator"},
                                                 {FaultInjection::kBridge, "bridge"}};
const EnumTable<Schedule> kSchedules{{Schedule::kChain, "chain"},
                                     {Schedule::kPipelined, "pipelined"}};
const EnumTable<bool> kOffOn{{false, "off"}, {true, "on"}};
const EnumTable<Launch> kLaunches{{Launch::kLaunch, "launch"}, {Launch::kExternal, "external"}};

std::string Resolve(const std::string& path, const std::string& config_path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path base = fs::absolute(fs::path(config_path)).parent_path();
  return (base / path).lexically_normal().string();
}

void ReadDds(YamlReader dds, BenchConfig::Dds& d) {
  if (dds.Has("domain_id") && dds.String("domain_id") != "auto") {
    d.domain_id = static_cast<int>(dds.IntegerIn("domain_id", 0, 0, 232));
  }
  d.qos_profiles = Resolve(dds.String("qos_profiles", "qos/hgv_qos.xml"), dds.file());
  if (!std::filesystem::is_regular_file(d.qos_profiles)) {
    dds.Fail("qos_profiles", "file not found: " + d.qos_profiles);
  }
  d.participant_profile = dds.String("participant_profile", "hgv_participant_shm");
  d.security = dds.Enum("security", kOffOn, false);
  d.security_keys = Resolve(dds.String("security_keys", HGV_SECURITY_KEYS_DIR), dds.file());
  if (d.security && !std::filesystem::is_directory(d.security_keys)) {
    dds.Fail("security_keys", "security is on but the keys folder " + d.security_keys +
                                  " does not exist (the build makes it: ninja hgv_security_keys)");
  }
  d.discovery_server_port =
      static_cast<int>(dds.IntegerIn("discovery_server_port", 11811, 1024, 65535));
  dds.Finish();
}

void ReadCan(YamlReader can, ActuatorPath path, BenchConfig::Can& c) {
  c.backend = can.Enum("backend", kCanBackends, std::string("socketcan"));
  if (c.backend == "socketcan") {
    c.interface = can.String("interface", "vcan0");
    if (c.interface.empty() || c.interface.size() > 15) {
      can.Fail("interface", "must be a network interface name (1 to 15 characters)");
    }
  } else {
    c.interface = can.String("interface", "auto");
    if (c.interface != "auto") {
      try {
        can::ParseCannelloniSpec(c.interface);
      } catch (const std::invalid_argument& e) {
        can.Fail("interface", std::string("backend cannelloni: auto or ") + e.what());
      }
    }
  }
  c.environment = can.Enum("environment", kCanEnvironments, CanEnvironment::kAuto);
  const bool in_guest =
      c.environment == CanEnvironment::kSplit || c.environment == CanEnvironment::kAllInGuest;
  if (in_guest && c.backend != "socketcan") {
    can.Fail("environment", std::string(ToString(c.environment)) +
                                " puts a vcan in user-mode Linux: it needs backend socketcan");
  }
  c.mapping = Resolve(can.String("mapping", "can/emulated_servos.yaml"), can.file());
  if (path == ActuatorPath::kCan && !std::filesystem::is_regular_file(c.mapping)) {
    can.Fail("mapping", "file not found: " + c.mapping);
  }
  c.candump = can.Bool("candump", true);
  c.actuator_command = can.String("actuator_command", "");
  can.Finish();
}

void ReadFaults(YamlReader faults, const ScenarioConfig& config, ActuatorPath path,
                BenchConfig::Faults& f) {
  f.injection = faults.Enum("injection", kFaultInjections, FaultInjection::kServoEmulator);
  if (f.injection == FaultInjection::kBridge) {
    if (path != ActuatorPath::kCan) {
      faults.Fail("injection", "bridge needs bench.actuator_path: can (there is no bridge)");
    }
    for (int i = 0; i < 3; ++i) {
      const std::string reason = actuator::CheckCommandPathFault(config.faults[i]);
      if (!reason.empty()) {
        faults.Fail("injection", std::string("bridge cannot inject faults.") +
                                     actuator::SurfaceName(i) + ": " + reason);
      }
    }
  }
  faults.Finish();
}

void ReadParticipants(YamlReader parts, BenchConfig::Participants& p) {
  p.plant = parts.Enum("plant", kLaunches, Launch::kLaunch);
  p.controller = parts.Enum("controller", kLaunches, Launch::kLaunch);
  p.bridge = parts.Enum("bridge", kLaunches, Launch::kLaunch);
  p.servo_emulator = parts.Enum("servo_emulator", kLaunches, Launch::kLaunch);
  parts.Finish();
}

void ReadSupervision(YamlReader sup, BenchConfig::Supervision& s) {
  s.heartbeat_period_s = sup.NumberIn("heartbeat_period_s", 0.5, 0.01, 10.0);
  s.silence_timeout_s = sup.NumberIn("silence_timeout_s", 30.0, 0.1, 600.0);
  s.start_timeout_s = sup.NumberIn("start_timeout_s", 120.0, 1.0, 3600.0);
  s.start_attempts = static_cast<int>(sup.IntegerIn("start_attempts", 2, 1, 5));
  s.step_timeout_s = sup.NumberIn("step_timeout_s", 60.0, 0.1, 3600.0);
  s.resend_period_s = sup.NumberIn("resend_period_s", 1.0, 0.01, 600.0);
  if (s.silence_timeout_s <= 2.0 * s.heartbeat_period_s) {
    sup.Fail("silence_timeout_s", "must exceed two heartbeat periods");
  }
  sup.Finish();
}

void ReadRecord(YamlReader rec, BenchConfig::Record& r) {
  r.history_period_s = rec.NumberIn("history_period_s", 0.01, 1e-6, 10.0);
  r.batch_steps = static_cast<int>(rec.IntegerIn("batch_steps", 50, 1, 100));
  rec.Finish();
}

void ReadRealtimeParticipant(YamlReader s, bool rate, bool slow, RealtimeParticipantConfig& p) {
  if (rate) p.rate_hz = s.NumberIn("rate_hz", 1000.0, 1.0, 100000.0);
  // 0: default scheduler, 1..99: SCHED_FIFO.
  p.fifo_priority = static_cast<int>(s.IntegerIn("fifo_priority", 0, 0, 99));
  if (s.Has("cpus")) {
    for (const YamlReader& cpu : s.List("cpus")) {
      const std::int64_t n = cpu.AsInteger();
      if (n < 0 || n > 1023) cpu.FailHere("CPU numbers must be integers in 0..1023");
      p.cpus.push_back(static_cast<int>(n));
    }
  }
  if (slow) {
    p.slow_every = static_cast<uint64_t>(s.IntegerIn("slow_every", 0, 0, 1000000000));  // 0: off
    p.slow_us = s.NumberIn("slow_us", 0.0, 0.0, 1e7);
  }
  s.Finish();
}

void ReadRealtime(YamlReader rt, const ScenarioConfig& config, bool realtime_mode,
                  RealtimeConfig& r) {
  r.grace_s = rt.NumberIn("grace_s", 0.5, 0.0, 60.0);
  r.lock_memory = rt.Bool("lock_memory", true);
  r.timer_slack_ns = static_cast<long>(rt.IntegerIn("timer_slack_ns", 1, -1, 1000000000));
  r.feedback_timeout_s = rt.NumberIn("feedback_timeout_s", 0.1, 1e-4, 60.0);
  r.schedule = rt.Enum("schedule", kSchedules, Schedule::kChain);
  ReadRealtimeParticipant(rt.OptionalMap("plant"), true, false, r.plant);
  ReadRealtimeParticipant(rt.OptionalMap("controller"), false, true, r.controller);
  ReadRealtimeParticipant(rt.OptionalMap("bridge"), false, true, r.bridge);
  ReadRealtimeParticipant(rt.OptionalMap("servo_emulator"), false, false, r.servo_emulator);
  rt.Finish();
  if (realtime_mode && std::abs(r.plant.rate_hz * config.steps.plant_step_s - 1.0) > 1e-9) {
    rt.Fail("plant", "rate_hz must be 1 / steps.plant_step_s (" +
                         std::to_string(1.0 / config.steps.plant_step_s) +
                         "): the plant integrates one step per cycle");
  }
}

void ReadUml(YamlReader uml, BenchConfig::Uml& u) {
  u.kernel = uml.String("kernel", "linux.uml");
  u.memory_mb = static_cast<int>(uml.IntegerIn("memory_mb", 768, 256, 4096));
  uml.Finish();
}

}  // namespace

BenchConfig ParseBenchConfig(const ScenarioConfig& config) {
  YamlReader root = config.bench;
  BenchConfig b;
  b.mode = root.Enum("mode", kModes, std::string("lockstep"));
  b.actuator_path = root.Enum("actuator_path", kActuatorPaths, ActuatorPath::kCan);
  ReadDds(root.OptionalMap("dds"), b.dds);
  ReadCan(root.OptionalMap("can"), b.actuator_path, b.can);
  ReadFaults(root.OptionalMap("faults"), config, b.actuator_path, b.faults);
  ReadParticipants(root.OptionalMap("participants"), b.participants);
  ReadSupervision(root.OptionalMap("supervision"), b.supervision);
  ReadRecord(root.OptionalMap("record"), b.record);
  ReadRealtime(root.OptionalMap("realtime"), config, b.realtime_mode(), b.realtime);
  ReadUml(root.OptionalMap("uml"), b.uml);
  b.hosts = ReadHosts(root, b);
  root.Finish();

  const double ratio = config.steps.control_period_s / config.steps.plant_step_s;
  if (std::abs(ratio - 1.0) > 1e-9) {
    root.Fail("mode",
              "lockstep runs one servo step per control step: steps.control_period_s must "
              "equal steps.plant_step_s");
  }
  return b;
}

const char* OffOn(bool on) {
  return kOffOn.Name(on);
}
const char* ToString(FaultInjection injection) {
  return kFaultInjections.Name(injection);
}
const char* ToString(Schedule schedule) {
  return kSchedules.Name(schedule);
}
const char* ToString(ActuatorPath path) {
  return kActuatorPaths.Name(path);
}
const char* ToString(Launch launch) {
  return kLaunches.Name(launch);
}
const char* ToString(CanEnvironment e) {
  return kCanEnvironments.Name(e);
}

}  // namespace hgv::bench
