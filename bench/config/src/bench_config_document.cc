// The bench section written back as YAML, every key explicit: the resolved run plan's `bench:`
// (hgv/config/run_plan.h), which ParseBenchConfig reads back to the same BenchConfig.
#include "hgv/config/bench_config.h"
#include "host_reader.h"

namespace hgv::bench {

namespace {

YAML::Node Cpus(const std::vector<int>& cpus) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (int cpu : cpus) list.push_back(cpu);
  return list;
}

// rate: the plant's key; slow: the controller's and the bridge's (as ReadRealtimeParticipant).
YAML::Node RealtimeParticipant(const RealtimeParticipantConfig& p, bool rate, bool slow) {
  YAML::Node n;
  if (rate) n["rate_hz"] = p.rate_hz;
  n["fifo_priority"] = p.fifo_priority;
  n["cpus"] = Cpus(p.cpus);
  if (slow) {
    n["slow_every"] = p.slow_every;
    n["slow_us"] = p.slow_us;
  }
  return n;
}

YAML::Node Realtime(const RealtimeConfig& r) {
  YAML::Node n;
  n["grace_s"] = r.grace_s;
  n["lock_memory"] = r.lock_memory;
  n["timer_slack_ns"] = r.timer_slack_ns;
  n["feedback_timeout_s"] = r.feedback_timeout_s;
  n["schedule"] = ToString(r.schedule);
  n["plant"] = RealtimeParticipant(r.plant, true, false);
  n["controller"] = RealtimeParticipant(r.controller, false, true);
  n["bridge"] = RealtimeParticipant(r.bridge, false, true);
  n["servo_emulator"] = RealtimeParticipant(r.servo_emulator, false, false);
  return n;
}

}  // namespace

YAML::Node BenchConfigDocument(const BenchConfig& b) {
  YAML::Node n;
  n["mode"] = b.mode;
  n["actuator_path"] = ToString(b.actuator_path);
  YAML::Node dds = n["dds"];
  if (b.dds.domain_id >= 0) {
    dds["domain_id"] = b.dds.domain_id;
  } else {
    dds["domain_id"] = "auto";
  }
  dds["qos_profiles"] = b.dds.qos_profiles;
  dds["participant_profile"] = b.dds.participant_profile;
  dds["security"] = OffOn(b.dds.security);
  dds["security_keys"] = b.dds.security_keys;
  dds["discovery_server_port"] = b.dds.discovery_server_port;
  YAML::Node can = n["can"];
  can["backend"] = b.can.backend;
  can["interface"] = b.can.interface;
  can["environment"] = ToString(b.can.environment);
  can["mapping"] = b.can.mapping;
  can["candump"] = b.can.candump;
  can["actuator_command"] = b.can.actuator_command;
  n["faults"]["injection"] = ToString(b.faults.injection);
  YAML::Node parts = n["participants"];
  parts["plant"] = ToString(b.participants.plant);
  parts["controller"] = ToString(b.participants.controller);
  parts["bridge"] = ToString(b.participants.bridge);
  parts["servo_emulator"] = ToString(b.participants.servo_emulator);
  YAML::Node sup = n["supervision"];
  sup["heartbeat_period_s"] = b.supervision.heartbeat_period_s;
  sup["silence_timeout_s"] = b.supervision.silence_timeout_s;
  sup["start_timeout_s"] = b.supervision.start_timeout_s;
  sup["start_attempts"] = b.supervision.start_attempts;
  sup["step_timeout_s"] = b.supervision.step_timeout_s;
  sup["resend_period_s"] = b.supervision.resend_period_s;
  n["record"]["history_period_s"] = b.record.history_period_s;
  n["record"]["batch_steps"] = b.record.batch_steps;
  n["realtime"] = Realtime(b.realtime);
  n["uml"]["kernel"] = b.uml.kernel;
  n["uml"]["memory_mb"] = b.uml.memory_mb;
  n["hosts"] = HostsDocument(b.hosts);
  return n;
}

}  // namespace hgv::bench
