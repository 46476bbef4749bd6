#pragma once
// Emulated hydraulic servos on the CAN bus, one node per surface, each running the shared
// actuator model (hgv/actuator/servo_model.h) with its fault (eq. (14)). A node takes command
// frames, answers with feedback, sends heartbeats, applies fault command frames at run time and
// goes to its own fail-safe when the commands stop. It speaks only the protocol of README.md:
// the bridge cannot tell it from a real servo.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "hgv/actuator/servo_model.h"
#include "hgv/can/can_bus.h"
#include "hgv/can/e2e.h"
#include "hgv/can/e2e_tx_slot.h"
#include "hgv/can/emulator_config.h"
#include "hgv/can/reject_reason.h"
#include "hgv/can/servo_codec.h"

namespace hgv::can {

// "lockstep", "realtime" (the config's and the command line's words); "unknown" for any other
// value. ParseEmulatorClock is the inverse (std::nullopt for any other word).
const char* EmulatorClockName(EmulatorClock clock);
std::optional<EmulatorClock> ParseEmulatorClock(std::string_view name);

struct EmulatedServoStatus {
  ServoState state = ServoState::kInit;
  double time_s = 0.0;  // servo time (see EmulatorClock)
  double command_rad = 0.0;
  double position_rad = 0.0;
  double rate_radps = 0.0;
  int64_t last_step = -1;  // unwrapped step of the last command applied
  actuator::AppliedFault applied{actuator::FaultMode::kNone, 1.0, 0.0, false};
};

struct EmulatorCounters {
  uint64_t commands_accepted = 0;
  std::array<uint64_t, kRejectReasonCount> commands_rejected{};  // command and fault frames
  uint64_t stale_commands = 0;  // step older than one already applied: ignored
  uint64_t fault_commands = 0;
  uint64_t feedback_sent = 0;
  uint64_t heartbeats_sent = 0;
  uint64_t tx_would_block = 0;
  uint64_t command_timeouts = 0;
  // Lockstep step sequence taken as it is: the first command, after a silence, at a new run.
  uint64_t step_resyncs = 0;
  uint64_t run_starts = 0;       // run-start sequences begun (command mode 3)
  uint64_t counter_resyncs = 0;  // E2E counters taken as they are (silence or run start)
};

class ServoEmulator {
 public:
  // `surfaces`: bit i set emulates surface i (the others may be real servos or other programs).
  ServoEmulator(const CanMappingConfig& mapping, const EmulatorConfig& config, CanBus& bus,
                unsigned surfaces = 0x7);
  // Sets the receive filters and the timers. The bus must be open.
  void Start();
  void OnRead(const ReadResult& r);
  // Runs what is due at the bus's time now; returns the bus time when something is next due.
  int64_t Service();
  void SetFault(int surface, const actuator::SurfaceFault& fault);

  const EmulatedServoStatus& status(int surface) const { return nodes_[surface].status; }
  const EmulatorCounters& counters(int surface) const { return nodes_[surface].counters; }
  bool emulates(int surface) const { return nodes_[surface].enabled; }

 private:
  struct Node {
    bool enabled;
    ServoCodec codec;
    E2eChecker command_rx;
    E2eChecker fault_rx;
    E2eTxSlot feedback_tx;
    E2eTxSlot heartbeat_tx;
    actuator::ActuatorSet model;
    actuator::SurfaceFault fault{};
    EmulatedServoStatus status{};
    EmulatorCounters counters{};
    bool started = false;       // a command was applied
    bool step_synced = false;   // last_step is the reference for the next command's step
    bool in_run_start = false;  // the last command applied was a run-start command
    int64_t last_command_ns = 0;
    int64_t next_heartbeat_ns = 0;
    int64_t next_tick_ns = 0;
    int64_t next_feedback_ns = 0;
    uint8_t flags = 0;  // error flags gathered since the last heartbeat
    double position_limited_s = 0.0;
    double rate_limited_s = 0.0;
  };

  void HandleCommand(int surface, const CanFrame& f, int64_t now_ns);
  E2eCheckResult CheckCommand(Node& node, const CanFrame& f, int64_t now_ns);
  // Lockstep: moves the servo for command m; false if m was not applied (stale or out of window).
  bool ApplyLockstep(int surface, const CommandMessage& m);
  void HandleFault(int surface, const CanFrame& f);
  void Reject(Node& node, E2eStatus status);
  void AdvanceTo(int surface, double target_s);
  void SendFeedback(int surface);
  void SendHeartbeat(int surface);
  double EffectiveCommandRad(const Node& node, int surface) const;
  void Flush(Node& node);

  CanMappingConfig mapping_;
  EmulatorConfig config_;
  CanBus& bus_;
  std::vector<Node> nodes_;
};

}  // namespace hgv::can
