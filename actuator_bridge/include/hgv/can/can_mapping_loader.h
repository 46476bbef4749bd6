#pragma once
// Loads the CAN mapping (can_mapping.h) from YAML, e.g. config/can/emulated_servos.yaml. Every
// error is a ConfigError naming the file and the key. The file's layout is in README.md.

#include <string>

#include "hgv/can/can_mapping.h"
#include "hgv/can/yaml_reader.h"

namespace hgv::can {

CanMappingConfig LoadCanMapping(const YamlReader& root);
CanMappingConfig LoadCanMappingFile(const std::string& file);
// Checks ranges and consistency (unique IDs, data IDs that fit the E2E mode, scaled ranges that
// fit their integer fields); throws ConfigError naming `source` and the key.
void ValidateCanMapping(const CanMappingConfig& config, const std::string& source);

}  // namespace hgv::can
