#pragma once
// The conformance checker of `./bench/hil check-actuator` (issue 14): drives whatever actuator is
// on the bus through the README's servo-side contract and judges each part: heartbeats, E2E,
// run start, step response and rate limit against the configured servo model, repeated and
// skipped steps, a new run, silence and the servo's fail-safe, fault command acknowledgement.
// Lockstep servos only for the model comparisons (their time is the step number).

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hgv/actuator/servo_model.h"
#include "hgv/can/servo_bridge.h"

namespace hgv::can {

enum class CheckOutcome { kPass, kFail, kSkipped };

struct CheckResult {
  std::string name;
  CheckOutcome outcome = CheckOutcome::kSkipped;
  std::string detail;
  double duration_s = 0.0;  // bus time the check took
};

struct CheckOptions {
  actuator::ServoParams model;    // what the feedback is compared with
  double servo_period_s = 0.001;  // the model's substep
  double tolerance_deg = 0.05;    // |feedback - model| allowed (5 bits at 0.01 deg/bit)
  double answer_timeout_s = 0.5;  // per lockstep answer
  double servo_timeout_s = 0.5;   // the servo's own command timeout (emulator.command_timeout_s)
  bool fault_commands = true;     // false: the servo ignores FaultCommand (allowed): skipped
};

class ActuatorChecker {
 public:
  using BusMaker = std::function<std::unique_ptr<CanBus>()>;
  // `pump` runs whenever the checker waits (tests: the in-process servo on the memory bus).
  ActuatorChecker(CanMappingConfig mapping, CheckOptions options, BusMaker make_bus,
                  std::function<void()> pump = {});
  std::vector<CheckResult> RunAll();

 private:
  using Deg3 = std::array<double, kSurfaceCount>;
  void NewBridge();
  void Wait(double seconds);
  bool Answer(uint32_t step);  // waits for every surface's feedback of `step`
  // Sends `u_deg` for `step`; `advance`: the model moves (a repeated step does not).
  bool Step(uint32_t step, const Deg3& u_deg, int model_periods);
  std::string CompareWithModel(uint32_t step);  // "" when within tolerance
  void ResetModel();                            // the model starts from the measured positions
  void Accumulate();
  void Observe();  // gathers the heartbeat flags seen since the last ClearFlags
  void ClearFlags() { flags_seen_ = {}; }
  std::string DriveRunStart();  // "" when ready

  CheckResult Heartbeats();
  CheckResult RunStart();
  CheckResult StepResponse();
  CheckResult RateLimit();
  CheckResult RepeatedStep();
  CheckResult SkippedStep();
  CheckResult NewRun();
  CheckResult SilenceAndFailSafe();
  CheckResult FaultAcknowledged();
  CheckResult E2e() const;

  CanMappingConfig mapping_;
  CheckOptions options_;
  BusMaker make_bus_;
  std::function<void()> pump_;
  std::unique_ptr<CanServoBridge> bridge_;
  BridgeCounters total_{};  // of every bridge so far (each new one starts at 0)
  std::array<actuator::ServoState, kSurfaceCount> model_{};
  Deg3 last_u_deg_{};
  uint32_t step_ = 0;
  double worst_error_deg_ = 0.0;
  std::array<uint8_t, kSurfaceCount> flags_seen_{};
  std::array<int64_t, kSurfaceCount> last_heartbeat_ns_{};
  std::array<uint64_t, kSurfaceCount> answers_before_{};
};

const char* CheckOutcomeName(CheckOutcome outcome);  // "pass", "FAIL", "skipped"

}  // namespace hgv::can
