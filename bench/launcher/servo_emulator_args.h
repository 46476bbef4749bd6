#pragma once
// The servo emulator's command line for a run: the CAN engineer's executable, driven in lockstep
// with the scenario's own faults, so that the servos apply exactly what the model-in-the-loop
// runner applies.

#include <string>
#include <vector>

#include "hgv/bench/scenario_config.h"

namespace hgv::launcher {

void AddServoEmulatorArgs(const bench::ScenarioConfig& config, const std::string& out_dir,
                          std::vector<std::string>& argv);

}  // namespace hgv::launcher
