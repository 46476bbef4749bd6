#pragma once
// The resolved run plan: everything a run's processes need, decided once by the launcher and
// written to <run>/plan.yaml, which every participant reads (plant, controller, bridge, servo
// emulator: --plan). Nothing is re-derived or re-defaulted after: one home per value.
//
// plan.yaml is one YAML document:
//   source: the config file the launcher was given (ScenarioConfig::source_path)
//   scenario: that file's document as loaded after `extends:` (the original text of every
//     scenario value, so degrees and decimals read back bit for bit), with `bench:` replaced by
//     the resolved section: every key explicit, the DDS domain decided, can.interface the decided
//     link (cannelloni "auto": ports from the launcher's pid), qos and mapping paths absolute;
//   can_mapping: (CAN path only) the prepared mapping (can_mapping_document.h).
// It is read with the same loaders as the files it comes from; a missing bench key is an error
// (a plan states every one), and every error names plan.yaml, the line and the key path.

#include <functional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "hgv/can/can_mapping.h"
#include "hgv/can/emulator_config.h"
#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::config {

struct RunPlan {
  bench::ScenarioConfig scenario;
  bench::BenchConfig bench;  // resolved: domain_id >= 0, can.interface decided
  // Only when bench.actuator_path is can: the bridge's mapping and the servo emulator's section.
  can::CanMappingConfig mapping;
  can::EmulatorConfig emulator;
  std::string path;  // the plan file it was read from ("" before it is written)
};

// A resolved plan and the document that states it.
struct ResolvedRunPlan {
  RunPlan plan;
  YAML::Node document;
};

// What bench.can.environment "auto" becomes on this machine (the launcher probes the host); it
// is asked only where a guest could matter (actuator_path can, backend socketcan).
using CanEnvironmentChoice = std::function<bench::CanEnvironment(const bench::BenchConfig&)>;

// Loads config_path (its extends, bench section and CAN mapping), checks it with the loaders and
// decides what the config leaves to the launcher: the DDS domain (1 + pid % 200), for
// cannelloni "auto" the link on 127.0.0.1 (ports 40000 + 2 (pid % 10000) and the next), so
// that parallel runs on one machine do not meet, and the CAN environment (choose_auto; host when
// none is given or nothing needs a guest). Throws ConfigError naming the file and key.
ResolvedRunPlan ResolveRunPlan(const std::string& config_path, int launcher_pid,
                               const CanEnvironmentChoice& choose_auto = {});

// Writes resolved.document to path (doubles with 17 significant digits: they read back exactly).
void WriteRunPlan(const ResolvedRunPlan& resolved, const std::string& path);
// Reads a plan written by WriteRunPlan; its path is `path`. Throws ConfigError.
RunPlan LoadRunPlan(const std::string& path);

std::string RunPlanPath(const std::string& out_dir);  // <out_dir>/plan.yaml
// With bench.dds.security on: the security profile of participant `name` of the run whose plan is
// plan_path, <run>/security/<name>.xml (the launcher writes it next to the plan).
std::string SecurityProfilePath(const std::string& plan_path, const std::string& name);

// Writes the plan's can_mapping document alone to path: a plain mapping file for servos started
// by hand (hgv_servo_emulator --config, or real servos' tools).
void WriteCanMappingFile(const ResolvedRunPlan& resolved, const std::string& path);

}  // namespace hgv::config
