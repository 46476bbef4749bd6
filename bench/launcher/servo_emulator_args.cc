#include "servo_emulator_args.h"

namespace hgv::launcher {

void AddServoEmulatorArgs(const bench::ScenarioConfig&, const std::string&,
                          std::vector<std::string>&) {}

}  // namespace hgv::launcher
