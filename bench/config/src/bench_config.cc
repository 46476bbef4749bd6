#include "hgv/config/bench_config.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/can/cannelloni_spec.h"

namespace hgv::bench {

namespace {

// Strict view of one mapping of the bench section: reads remember their key, Finish() rejects
// every key nobody read.
class Section {
 public:
  Section(const YAML::Node& node, std::string path, std::string file)
      : node_(node), path_(std::move(path)), file_(std::move(file)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) Fail("", "must be a mapping");
  }

  bool Has(const std::string& key) {
    read_.insert(key);
    return Find(key).has_value();
  }
  // The value under key, or an undefined node if absent.
  YAML::Node Get(const std::string& key) {
    read_.insert(key);
    const auto n = Find(key);
    return n ? *n : YAML::Node(YAML::NodeType::Undefined);
  }

  double Number(const std::string& key, double fallback, double min, double max) {
    const YAML::Node n = Get(key);
    if (!n) return fallback;
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "must be a number", n);
    }
    if (!std::isfinite(v) || v < min || v > max) {
      Fail(key, "must be in [" + Str(min) + ", " + Str(max) + "]", n);
    }
    return v;
  }
  bool Bool(const std::string& key, bool fallback) {
    const YAML::Node n = Get(key);
    if (!n) return fallback;
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(key, "must be true or false", n);
    }
  }
  std::string String(const std::string& key, const std::string& fallback) {
    const YAML::Node n = Get(key);
    if (!n) return fallback;
    if (!n.IsScalar()) Fail(key, "must be a string", n);
    return n.Scalar();
  }
  template <typename E>
  E Enum(const std::string& key, E fallback, const std::map<std::string, E>& values) {
    const YAML::Node n = Get(key);
    if (!n) return fallback;
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    auto it = values.find(s);
    if (it == values.end()) {
      std::string allowed;
      for (const auto& [name, value] : values) allowed += (allowed.empty() ? "" : ", ") + name;
      Fail(key, "must be one of: " + allowed + " (got '" + s + "')", n);
    }
    return it->second;
  }
  Section Sub(const std::string& key) { return Section(Get(key), KeyPath(key), file_); }

  void Finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!read_.count(key)) Fail(key, "unknown key", kv.first);
    }
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& message,
                         const YAML::Node& at = YAML::Node()) const {
    const YAML::Node where = at ? at : node_;
    std::string line;
    if (where && where.Mark().line >= 0) line = ":" + std::to_string(where.Mark().line + 1);
    throw ConfigError(file_ + line + ": " + (key.empty() ? path_ : KeyPath(key)) + ": " + message);
  }
  std::string KeyPath(const std::string& key) const { return path_ + "." + key; }

 private:
  // Lookup by iteration: never inserts the key into the document, and a missing key is simply
  // absent (nullopt) rather than a zombie node.
  std::optional<YAML::Node> Find(const std::string& key) const {
    if (!node_ || !node_.IsMap()) return std::nullopt;
    for (const auto& kv : node_) {
      if (kv.first.as<std::string>() == key) return kv.second;
    }
    return std::nullopt;
  }
  static std::string Str(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::set<std::string> read_;
};

std::string Resolve(const std::string& path, const std::string& config_path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path base = fs::absolute(fs::path(config_path)).parent_path();
  return (base / path).lexically_normal().string();
}

const std::map<std::string, Launch> kLaunchValues{{"launch", Launch::kLaunch},
                                                  {"external", Launch::kExternal}};

}  // namespace

BenchConfig ParseBenchConfig(const ScenarioConfig& config) {
  BenchConfig b;
  const std::string& file = config.source_path;
  Section root(config.bench, "bench", file);

  b.mode = root.Enum<std::string>("mode", "lockstep",
                                  {{"lockstep", "lockstep"}, {"realtime", "realtime"}});
  b.actuator_path =
      root.Enum<ActuatorPath>("actuator_path", ActuatorPath::kCan,
                              {{"can", ActuatorPath::kCan}, {"plant", ActuatorPath::kPlant}});

  Section dds = root.Sub("dds");
  const YAML::Node domain = dds.Get("domain_id");
  if (domain && !(domain.IsScalar() && domain.Scalar() == "auto")) {
    b.dds.domain_id = static_cast<int>(dds.Number("domain_id", 0, 0, 232));
    if (b.dds.domain_id != dds.Number("domain_id", 0, 0, 232)) {
      dds.Fail("domain_id", "must be an integer or auto", domain);
    }
  }
  b.dds.qos_profiles = Resolve(dds.String("qos_profiles", "qos/hgv_qos.xml"), file);
  if (!std::filesystem::is_regular_file(b.dds.qos_profiles)) {
    dds.Fail("qos_profiles", "file not found: " + b.dds.qos_profiles);
  }
  b.dds.participant_profile = dds.String("participant_profile", "hgv_participant_shm");
  dds.Finish();

  Section can = root.Sub("can");
  b.can.backend = can.Enum<std::string>("backend", "socketcan",
                                        {{"socketcan", "socketcan"}, {"cannelloni", "cannelloni"}});
  if (b.can.backend == "socketcan") {
    b.can.interface = can.String("interface", "vcan0");
    if (b.can.interface.empty() || b.can.interface.size() > 15) {
      can.Fail("interface", "must be a network interface name (1 to 15 characters)");
    }
  } else {
    b.can.interface = can.String("interface", "auto");
    if (b.can.interface != "auto") {
      try {
        can::ParseCannelloniSpec(b.can.interface);
      } catch (const std::invalid_argument& e) {
        can.Fail("interface", std::string("backend cannelloni: auto or ") + e.what());
      }
    }
  }
  b.can.environment = can.Enum<CanEnvironment>("environment", CanEnvironment::kAuto,
                                               {{"auto", CanEnvironment::kAuto},
                                                {"host", CanEnvironment::kHost},
                                                {"uml", CanEnvironment::kUml}});
  b.can.mapping = Resolve(can.String("mapping", "can/emulated_servos.yaml"), file);
  if (b.actuator_path == ActuatorPath::kCan && !std::filesystem::is_regular_file(b.can.mapping)) {
    can.Fail("mapping", "file not found: " + b.can.mapping);
  }
  b.can.candump = can.Bool("candump", true);
  can.Finish();

  Section faults = root.Sub("faults");
  b.faults.injection = faults.Enum<FaultInjection>(
      "injection", FaultInjection::kServoEmulator,
      {{"servo_emulator", FaultInjection::kServoEmulator}, {"bridge", FaultInjection::kBridge}});
  if (b.faults.injection == FaultInjection::kBridge) {
    if (b.actuator_path != ActuatorPath::kCan) {
      faults.Fail("injection", "bridge needs bench.actuator_path: can (there is no bridge)",
                  faults.Get("injection"));
    }
    for (int i = 0; i < 3; ++i) {
      const std::string reason = actuator::CheckCommandPathFault(config.faults[i]);
      if (!reason.empty()) {
        faults.Fail(
            "injection",
            std::string("bridge cannot inject faults.") + actuator::SurfaceName(i) + ": " + reason,
            faults.Get("injection"));
      }
    }
  }
  faults.Finish();

  Section parts = root.Sub("participants");
  b.participants.plant = parts.Enum("plant", Launch::kLaunch, kLaunchValues);
  b.participants.controller = parts.Enum("controller", Launch::kLaunch, kLaunchValues);
  b.participants.bridge = parts.Enum("bridge", Launch::kLaunch, kLaunchValues);
  b.participants.servo_emulator = parts.Enum("servo_emulator", Launch::kLaunch, kLaunchValues);
  parts.Finish();

  Section sup = root.Sub("supervision");
  b.supervision.heartbeat_period_s = sup.Number("heartbeat_period_s", 0.5, 0.01, 10.0);
  b.supervision.silence_timeout_s = sup.Number("silence_timeout_s", 30.0, 0.1, 600.0);
  b.supervision.start_timeout_s = sup.Number("start_timeout_s", 120.0, 1.0, 3600.0);
  b.supervision.step_timeout_s = sup.Number("step_timeout_s", 60.0, 0.1, 3600.0);
  b.supervision.resend_period_s = sup.Number("resend_period_s", 1.0, 0.01, 600.0);
  if (b.supervision.silence_timeout_s <= 2.0 * b.supervision.heartbeat_period_s) {
    sup.Fail("silence_timeout_s", "must exceed two heartbeat periods");
  }
  sup.Finish();

  Section rec = root.Sub("record");
  b.record.history_period_s = rec.Number("history_period_s", 0.01, 1e-6, 10.0);
  b.record.batch_steps = static_cast<int>(rec.Number("batch_steps", 50, 1, 100));
  if (b.record.batch_steps != rec.Number("batch_steps", 50, 1, 100)) {
    rec.Fail("batch_steps", "must be an integer");
  }
  rec.Finish();

  Section rt = root.Sub("realtime");
  b.realtime.grace_s = rt.Number("grace_s", 0.5, 0.0, 60.0);
  b.realtime.lock_memory = rt.Bool("lock_memory", true);
  b.realtime.timer_slack_ns = static_cast<long>(rt.Number("timer_slack_ns", 1, -1, 1e9));
  b.realtime.feedback_timeout_s = rt.Number("feedback_timeout_s", 0.1, 1e-4, 60.0);
  const auto participant = [&](const std::string& key, RealtimeParticipantConfig& p, bool rate,
                               bool slow) {
    Section s = rt.Sub(key);
    if (rate) p.rate_hz = s.Number("rate_hz", 1000.0, 1.0, 100000.0);
    p.fifo_priority = static_cast<int>(s.Number("fifo_priority", 0, 0, 99));
    if (p.fifo_priority != s.Number("fifo_priority", 0, 0, 99)) {
      s.Fail("fifo_priority", "must be an integer (0: default scheduler, 1..99: SCHED_FIFO)");
    }
    const YAML::Node cpus = s.Get("cpus");
    if (cpus) {
      if (!cpus.IsSequence()) s.Fail("cpus", "must be a list of CPU numbers", cpus);
      for (const auto& c : cpus) {
        int cpu = -1;
        try {
          cpu = c.as<int>();
        } catch (const YAML::Exception&) {
        }
        if (cpu < 0 || cpu > 1023) s.Fail("cpus", "CPU numbers must be integers in 0..1023", c);
        p.cpus.push_back(cpu);
      }
    }
    if (slow) {
      p.slow_every = static_cast<uint64_t>(s.Number("slow_every", 0, 0, 1e9));
      if (static_cast<double>(p.slow_every) != s.Number("slow_every", 0, 0, 1e9)) {
        s.Fail("slow_every", "must be an integer (0: off)");
      }
      p.slow_us = s.Number("slow_us", 0.0, 0.0, 1e7);
    }
    s.Finish();
  };
  participant("plant", b.realtime.plant, true, false);
  participant("controller", b.realtime.controller, false, true);
  participant("bridge", b.realtime.bridge, false, true);
  participant("servo_emulator", b.realtime.servo_emulator, false, false);
  rt.Finish();
  if (b.realtime_mode() &&
      std::abs(b.realtime.plant.rate_hz * config.steps.plant_step_s - 1.0) > 1e-9) {
    rt.Fail("plant", "rate_hz must be 1 / steps.plant_step_s (" +
                         std::to_string(1.0 / config.steps.plant_step_s) + "): the plant "
                         "integrates one step per cycle");
  }

  Section uml = root.Sub("uml");
  b.uml.kernel = uml.String("kernel", "linux.uml");
  b.uml.memory_mb = static_cast<int>(uml.Number("memory_mb", 768, 256, 4096));
  uml.Finish();
  root.Finish();

  const double ratio = config.steps.control_period_s / config.steps.plant_step_s;
  if (std::abs(ratio - 1.0) > 1e-9) {
    root.Fail("mode",
              "lockstep runs one servo step per control step: steps.control_period_s must "
              "equal steps.plant_step_s");
  }
  return b;
}

const char* ToString(FaultInjection injection) {
  return injection == FaultInjection::kBridge ? "bridge" : "servo_emulator";
}

const char* ToString(ActuatorPath path) {
  return path == ActuatorPath::kCan ? "can" : "plant";
}
const char* ToString(Launch launch) {
  return launch == Launch::kLaunch ? "launch" : "external";
}
const char* ToString(CanEnvironment e) {
  switch (e) {
    case CanEnvironment::kAuto:
      return "auto";
    case CanEnvironment::kHost:
      return "host";
    case CanEnvironment::kUml:
      return "uml";
  }
  return "?";
}

}  // namespace hgv::bench
