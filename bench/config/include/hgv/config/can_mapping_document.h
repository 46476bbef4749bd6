#pragma once
// The CAN mapping a run uses, as the run plan's `can_mapping:` document (run_plan.h): the
// configured mapping file (default config/can/emulated_servos.yaml) with the scenario's own
// interface, step, servo parameters and faults written into it, so that the emulated servos apply
// exactly what the model-in-the-loop runner applies (faults as profile "scenario", lockstep clock,
// one servo substep per plant step), and wall-clock timeouts that a slow lockstep step cannot
// trip. With emulated servos the command range is widened to the int16 field, because the
// model-in-the-loop runner limits positions only.

#include <yaml-cpp/yaml.h>

#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::config {

// The emulator's fault profile that carries the scenario's faults.
inline constexpr const char* kScenarioFaultProfile = "scenario";

// bench.can.mapping with the scenario's values written in; bench.can.interface must be decided
// (not cannelloni "auto"). Throws ConfigError naming the mapping file.
YAML::Node CanMappingDocument(const bench::ScenarioConfig& config, const bench::BenchConfig& bench);

}  // namespace hgv::config
