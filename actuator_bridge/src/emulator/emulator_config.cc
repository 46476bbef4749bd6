#include "hgv/can/emulator_config.h"

namespace hgv::can {
int FindProfile(const EmulatorConfig& config, const std::string& name) {
  for (size_t i = 0; i < config.profiles.size(); ++i) {
    if (config.profiles[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace hgv::can
