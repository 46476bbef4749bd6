#pragma once
// Loads the CAN mapping (hgv/can/can_mapping.h) from YAML, e.g. config/can/emulated_servos.yaml,
// with the one strict reader: unknown and duplicate keys are errors, and every error is a
// ConfigError naming the file, the line and the key path. The file's layout is in
// actuator_bridge/README.md.

#include <string>

#include "hgv/can/can_mapping.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/yaml_reader.h"

namespace hgv::config {

extern const EnumTable<can::FailSafeMode> kFailSafeModes;  // hold_last, neutral

// Reads `root`'s mapping sections; leaves the key `emulator` to LoadEmulatorConfig (the caller
// finishes root).
can::CanMappingConfig ReadCanMapping(YamlReader& root);
// A whole mapping file (its `emulator:` section allowed, not read).
can::CanMappingConfig LoadCanMappingFile(const std::string& file);
// Checks consistency (unique IDs, data IDs that fit the E2E mode, scaled ranges that fit their
// integer fields); throws ConfigError naming `source` and the key.
void ValidateCanMapping(const can::CanMappingConfig& config, const std::string& source);

}  // namespace hgv::config
