#pragma once
// The bridge's CAN half: sends the surface commands to the three servos and takes their feedback
// and heartbeats, with E2E checks, timeouts and the configured fail-safe. Shaped like a
// ros2_control hardware interface (Configure / Activate / Read / Write / Deactivate) so that the
// same code drives the emulated servos on vcan0 and real ones on can0: only the config differs.
//
// Typical lockstep use, one call per control step k:
//   bridge.SendCommand(k, u_rad);            // write()
//   bridge.WaitForStep(k, 20ms);             // read() until feedback of step k (or timeout)
//   const auto& fb = bridge.Feedback();      // positions, echoed step, round trip, health
// Free-running use: SendCommand at the control rate, Poll(0) (or Poll(timeout)) in between.
// Single-threaded: call everything from one thread.

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "hgv/can/bridge_counters.h"
#include "hgv/can/can_bus.h"
#include "hgv/can/can_mapping.h"
#include "hgv/can/e2e.h"
#include "hgv/can/e2e_tx_slot.h"
#include "hgv/can/servo_codec.h"

namespace hgv::can {

enum class BridgeState {
  kUnconfigured,      // constructed
  kInactive,          // Configure()d: bus open, filters set, nothing sent
  kWaitingForServos,  // Activate()d: waiting for a heartbeat from every servo
  kOperational,       // commands forwarded as given
  kFailSafe,          // commands replaced by hold-last or neutral; see failsafe_causes()
};
const char* BridgeStateName(BridgeState state);

namespace failsafe_cause {
constexpr uint32_t kCommandsStopped = 0x1;  // no SendCommand for command_timeout_s
constexpr uint32_t kServoSilent = 0x2;      // a servo's heartbeat timed out
constexpr uint32_t kFeedbackStopped = 0x4;  // a servo stopped answering commands
constexpr uint32_t kBusOff = 0x8;           // the interface reported bus-off for bus_off_confirm_s
}  // namespace failsafe_cause

struct SurfaceFeedback {
  bool valid =
      false;  // an accepted feedback exists and the servo is neither silent nor unanswering
  double position_rad = 0.0;
  double rate_radps = 0.0;
  uint32_t step = 0;           // the bridge step the servo echoed (16-bit echo, unwrapped)
  int64_t rx_time_ns = 0;      // kernel receive time (bus clock, monotonic)
  int64_t round_trip_ns = -1;  // rx_time_ns - when the command of `step` was handed to the bus
  bool silent = false;         // heartbeat timed out
  bool feedback_stopped = false;
  bool heartbeat_seen = false;
  HeartbeatMessage heartbeat;  // last accepted heartbeat
  int64_t heartbeat_rx_ns = 0;
};

class CanServoBridge {
 public:
  CanServoBridge(CanMappingConfig config, std::unique_ptr<CanBus> bus);

  // Lifecycle. Configure opens the bus (throws CanBusError) and sets the receive filters.
  void Configure();
  void Activate();
  void Deactivate();

  // write(): one command frame per surface for `step` (deflections in rad, [aileron, elevator,
  // rudder]). In fail-safe the hold-last or neutral values are sent instead, flagged in the frame.
  // Returns false unless active. Never blocks: a frame the bus refuses is retried by Poll.
  // `mode` kRunStart: the run-start commands of run_start.h (a fail-safe still replaces them).
  bool SendCommand(uint32_t step, const std::array<double, kSurfaceCount>& deflections_rad,
                   CommandMode mode = CommandMode::kNormal);
  // A new step sequence begins (after the run-start commands): feedback of step 0 is awaited
  // again; the last positions stay (they are the positions at step 0).
  void RestartSteps();
  // read(): waits up to `timeout` for the first frame, handles every frame then available, checks
  // the timeouts, retries refused frames. Returns the number of frames handled.
  int Poll(std::chrono::nanoseconds timeout);
  // Polls until every surface that is not silent has fed back `step`, or `timeout`.
  bool WaitForStep(uint32_t step, std::chrono::nanoseconds timeout);
  // Fault injection into a servo (the emulator's fault command frame).
  bool SendFaultCommand(int surface, const FaultCommandMessage& command);
  // Leaves a latched fail-safe once its causes are gone.
  void ResetFailSafe();

  const std::array<SurfaceFeedback, kSurfaceCount>& Feedback() const { return feedback_; }
  const BridgeCounters& Counters() const { return counters_; }
  BridgeState state() const { return state_; }
  uint32_t failsafe_causes() const { return causes_; }
  const ControllerStatus& controller_status() const { return controller_; }  // last queried
  // The deflections last put on the bus (after fail-safe substitution and saturation), rad.
  const std::array<double, kSurfaceCount>& sent_deflections_rad() const { return sent_rad_; }
  const CanMappingConfig& config() const { return config_; }
  CanBus& bus() { return *bus_; }
  const CanBus& bus() const { return *bus_; }

 private:
  struct Channel {
    ServoCodec codec;
    E2eTxSlot command_tx;
    E2eTxSlot fault_tx;
    E2eChecker feedback_rx;
    E2eChecker heartbeat_rx;
    // Write time of step s at [s % kSentRing], for the round trip of late answers too.
    static constexpr uint32_t kSentRing = 256;
    std::array<int64_t, kSentRing> sent_ns{};
    std::array<uint32_t, kSentRing> sent_step{};
    uint32_t pending_step = 0;  // step of the command in command_tx
    uint32_t last_written_step = 0;
    bool any_sent = false;
    bool any_feedback = false;
    int64_t unanswered_since_ns = -1;  // first command written since the last feedback
    int64_t last_heartbeat_ns = 0;     // or activation time
  };

  void HandleRead(const ReadResult& r);
  void HandleFeedback(int surface, const CanFrame& f);
  void HandleHeartbeat(int surface, const CanFrame& f);
  bool Reject(int surface, E2eStatus status);
  void CheckTimeouts(int64_t now_ns);
  void HandleBusError(const BusErrorReport& report);
  // Bus-off from the interface's own state, confirmed over bus_off_confirm_s.
  void CheckController(int64_t now_ns);
  void FlushCommands();
  void FlushChannel(int surface);
  void WriteCommand(int surface, uint32_t step, double deflection_rad, CommandMode mode);
  void SetCause(uint32_t cause, bool on);
  void UpdateState();
  double FailSafeValueRad(int surface) const;

  CanMappingConfig config_;
  std::unique_ptr<CanBus> bus_;
  std::vector<Channel> channels_;  // one per surface
  std::array<SurfaceFeedback, kSurfaceCount> feedback_{};
  BridgeCounters counters_{};
  BridgeState state_ = BridgeState::kUnconfigured;
  uint32_t causes_ = 0;
  int64_t controller_query_ns_ = -1;  // next interface state query; -1: none pending
  int64_t bus_off_since_ns_ = -1;     // the interface has said bus-off since then
  bool bus_off_claimed_ = false;      // an error frame said bus-off: to be confirmed
  ControllerStatus controller_{};
  bool latched_ = false;
  bool any_command_ = false;
  uint32_t last_step_ = 0;
  int64_t last_command_ns_ = 0;
  int64_t last_keepalive_ns_ = 0;
  std::array<double, kSurfaceCount> upstream_rad_{};  // last commanded by the caller
  std::array<double, kSurfaceCount> hold_rad_{};      // captured when the fail-safe began
  std::array<double, kSurfaceCount> sent_rad_{};
};

}  // namespace hgv::can
