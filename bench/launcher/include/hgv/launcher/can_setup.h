#pragma once
// The CAN mapping a session uses: the configured mapping file (default config/can/
// emulated_servos.yaml) with the scenario's own interface, step, servo parameters and faults
// written into it, so that the emulated servos apply exactly what the model-in-the-loop runner
// applies (faults as profile "scenario", lockstep clock, one servo substep per plant step), and
// wall-clock timeouts that a slow lockstep step cannot trip. With emulated servos the command
// range is widened to the int16 field, because the model-in-the-loop runner limits positions only.

#include <string>

#include "hgv/can/can_mapping.h"
#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::launcher {

// Writes CanMappingPath(out_dir) and checks it with the loaders of bench/config (mapping and
// emulator section). Returns its path. Throws ConfigError naming the file and key. The launcher
// calls it once, before the session (which only uses the path).
std::string PrepareCanMapping(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                              const std::string& out_dir);
std::string CanMappingPath(const std::string& out_dir);  // <out_dir>/can_mapping.yaml

// The bus the bridge uses: bench.can.interface, or for cannelloni "auto" a link on 127.0.0.1 with
// ports from this process's pid (so that parallel sessions do not meet; the same in every call).
can::BusConfig BridgeBus(const bench::BenchConfig& bench);

// The emulator's fault profile that carries the scenario's faults.
inline constexpr const char* kScenarioFaultProfile = "scenario";

}  // namespace hgv::launcher
