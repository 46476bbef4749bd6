#pragma once
// Loads the servo emulator's configuration (hgv/can/emulator_config.h): the `emulator:` section
// of a CAN mapping file, every key optional. Profiles: `paper: true` is eqs. (41)-(43)
// (actuator::PaperFaults), or `surfaces: {rudder: FAULT}` where FAULT has the syntax and the
// checks of the scenario's faults (hgv/config/fault_reader.h); a surface left out is healthy.

#include <string>

#include "hgv/can/emulator_config.h"
#include "hgv/config/yaml_reader.h"

namespace hgv::config {

// Reads root's key `emulator` (the caller finishes root).
can::EmulatorConfig ReadEmulatorConfig(YamlReader& root);
// The `emulator:` section of a whole mapping file (its other sections allowed, not read).
can::EmulatorConfig LoadEmulatorConfigFile(const std::string& file);

}  // namespace hgv::config
