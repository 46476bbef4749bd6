#pragma once
// Configuration of the servo emulator: its clock, servo loop rate, the shared actuator model's
// parameters and the fault profiles it can apply (the `emulator:` section of the CAN mapping
// YAML, loaded by hgv/config/emulator_config_loader.h). Nothing outside the emulator reads this.

#include <array>
#include <string>
#include <vector>

#include "hgv/actuator/fault_profile.h"
#include "hgv/actuator/servo_model.h"
#include "hgv/can/can_mapping.h"

namespace hgv::can {

enum class EmulatorClock {
  // Servo time is the command's step x command_period_s: each command k moves the surface from
  // t_k to t_(k+1) in substeps of servo_period_s, then the feedback of step k goes out. The
  // bench can run slower than real time (user-mode Linux) and stay deterministic.
  kLockstep,
  // Servo time is wall time since the first command; the loop ticks every servo_period_s and
  // feedback goes out every feedback_period_s, echoing the last command's step.
  kRealtime,
};

struct NamedFaultProfile {
  std::string name;
  std::array<actuator::SurfaceFault, kSurfaceCount> faults{};
};

struct EmulatorConfig {
  EmulatorClock clock = EmulatorClock::kLockstep;
  double servo_period_s = 0.001;
  double feedback_period_s = 0.002;  // kRealtime only
  actuator::ServoParams params{};
  // What a servo does when the bridge's commands stop for command_timeout_s. The timeout must
  // exceed the bridge's timing.command_timeout_s by its keepalive period (a quarter of it), so
  // that a bridge in fail-safe keeps the servos fed.
  double command_timeout_s = 0.5;
  FailSafeMode command_timeout_mode = FailSafeMode::kHoldLast;
  // Lockstep: a command more than this many steps ahead of the last one applied is rejected
  // (reason "step"), so that no single frame moves servo time by more than step_window periods.
  int step_window = 100;
  // Profiles by index (the fault command frame's profile_index). "none" is always index 0.
  std::vector<NamedFaultProfile> profiles;
  int initial_profile = 0;
};

int FindProfile(const EmulatorConfig& config, const std::string& name);  // -1 if absent

}  // namespace hgv::can
