// libFuzzer target: any text as each config file the bench reads (scenario, CAN mapping with its
// emulator section). A loader may accept the text or throw ConfigError; anything else escaping
// (another exception, a crash, a hang, a sanitizer report) is a finding. The first byte chooses
// the loader, so one corpus holds all three kinds.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/config_error.h"
#include "hgv/config/emulator_config_loader.h"
#include "hgv/config/scenario_config.h"
#include "hgv/config/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 3) {
      case 0:
        hgv::bench::ParseScenarioConfig(text, "fuzz.yaml");
        break;
      case 1: {
        hgv::config::YamlReader root = hgv::config::YamlReader::Parse(text, "fuzz.yaml");
        hgv::config::ReadCanMapping(root);
        break;
      }
      default: {
        hgv::config::YamlReader root = hgv::config::YamlReader::Parse(text, "fuzz.yaml");
        hgv::config::ReadEmulatorConfig(root);
        break;
      }
    }
  } catch (const hgv::config::ConfigError&) {
    // The expected answer to bad input.
  }
  return 0;
}
