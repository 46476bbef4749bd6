#pragma once
// hgv_servo_emulator's app: the three surface servos (ServoEmulator) on the bus of the mapping,
// until SIGINT/SIGTERM or --duration-s, then their counters as JSON.

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

#include "emulator_latency.h"
#include "hgv/can/can_bus.h"
#include "hgv/can/can_mapping.h"
#include "hgv/can/emulator_config.h"
#include "hgv/can/servo_emulator.h"
#include "servo_emulator_options.h"

namespace hgv::can {

// What the emulator runs with: the CAN mapping and the emulator: section of one document.
struct EmulatorSetup {
  CanMappingConfig mapping;
  EmulatorConfig emulator;
};
// The one place that reads --plan (the run plan's can_mapping) or --config (a mapping file).
// Throws the loaders' errors naming file and key.
EmulatorSetup LoadEmulatorSetup(const EmulatorOptions& options);

class ServoEmulatorApp {
 public:
  explicit ServoEmulatorApp(EmulatorOptions options);
  // Returns the exit code: 0 done, 2 a bad override. Throws for config and bus errors.
  int Run();

 private:
  bool ApplyOverrides();  // false (and says why on stderr) for an unknown --fault-profile
  void SetUpRealtime() const;
  std::unique_ptr<CanBus> MakeBus();
  void PrintStart(const CanBus& bus) const;
  void Serve(ServoEmulator& emulator, CanBus& bus, EmulatorLatencyMarks& marks) const;
  nlohmann::json StatsJson(const ServoEmulator& emulator) const;

  EmulatorOptions options_;
  EmulatorSetup setup_;
  EmulatorLatencyMarks* marks_ = nullptr;  // set once the emulator exists; the write hook uses it
};

}  // namespace hgv::can
