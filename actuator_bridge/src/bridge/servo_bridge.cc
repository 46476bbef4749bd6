#include "hgv/can/servo_bridge.h"

#include <cmath>

#include "hgv/can/servo_message_map.h"
#include "hgv/name_table.h"
#include "hgv/units.h"

namespace hgv::can {
namespace {

constexpr std::array<NamedValue<BridgeState>, 5> kBridgeStateNames{{
    {BridgeState::kUnconfigured, "unconfigured"},
    {BridgeState::kInactive, "inactive"},
    {BridgeState::kWaitingForServos, "waiting_for_servos"},
    {BridgeState::kOperational, "operational"},
    {BridgeState::kFailSafe, "failsafe"},
}};

int64_t Ns(double seconds) {
  return static_cast<int64_t>(std::llround(seconds * 1e9));
}

}  // namespace

const char* BridgeStateName(BridgeState state) {
  return NameIn(kBridgeStateNames, state);
}

CanServoBridge::CanServoBridge(CanMappingConfig config, std::unique_ptr<CanBus> bus)
    : config_(std::move(config)), bus_(std::move(bus)) {
  if (!bus_) throw CanBusError("CanServoBridge needs a bus");
  for (int i = 0; i < kSurfaceCount; ++i) {
    const ServoChannelConfig& c = config_.servos[i];
    channels_.push_back(Channel{ServoCodec(c), E2eTxSlot(config_.e2e, c.command),
                                E2eTxSlot(config_.e2e, c.fault),
                                E2eChecker(config_.e2e, c.feedback, kServoFrameDlc),
                                E2eChecker(config_.e2e, c.heartbeat, kServoFrameDlc)});
  }
}

void CanServoBridge::Configure() {
  bus_->Open();
  bus_->SetFilters(
      ServoFilters(config_, {ServoMessageKind::kFeedback, ServoMessageKind::kHeartbeat}));
  state_ = BridgeState::kInactive;
}

void CanServoBridge::Activate() {
  if (state_ == BridgeState::kUnconfigured) Configure();
  const int64_t now = bus_->NowNs();
  for (int i = 0; i < kSurfaceCount; ++i) {
    Channel& ch = channels_[i];
    ch.feedback_rx.Resync();
    ch.heartbeat_rx.Resync();
    ch.last_heartbeat_ns = now;
    ch.unanswered_since_ns = -1;
    feedback_[i] = SurfaceFeedback{};
  }
  causes_ = 0;
  latched_ = false;
  any_command_ = false;
  state_ = BridgeState::kWaitingForServos;
}

void CanServoBridge::Deactivate() {
  if (state_ != BridgeState::kUnconfigured) state_ = BridgeState::kInactive;
}

bool CanServoBridge::SendCommand(uint32_t step,
                                 const std::array<double, kSurfaceCount>& deflections_rad,
                                 CommandMode requested) {
  if (state_ == BridgeState::kUnconfigured || state_ == BridgeState::kInactive) return false;
  any_command_ = true;
  last_command_ns_ = bus_->NowNs();
  last_step_ = step;
  upstream_rad_ = deflections_rad;
  SetCause(failsafe_cause::kCommandsStopped, false);
  UpdateState();
  const bool failsafe = state_ == BridgeState::kFailSafe;
  const CommandMode mode = !failsafe ? requested
                           : config_.failsafe.mode == FailSafeMode::kHoldLast
                               ? CommandMode::kFailSafeHold
                               : CommandMode::kFailSafeNeutral;
  for (int i = 0; i < kSurfaceCount; ++i) {
    WriteCommand(i, step, failsafe ? FailSafeValueRad(i) : deflections_rad[i], mode);
  }
  return true;
}

void CanServoBridge::WriteCommand(int surface, uint32_t step, double deflection_rad,
                                  CommandMode mode) {
  Channel& ch = channels_[surface];
  std::array<uint8_t, 8> payload{};
  CommandMessage m{deflection_rad, static_cast<uint16_t>(step & 0xFFFF), mode};
  if (ch.codec.EncodeCommand(m, payload.data()) != EncodeStatus::kOk) {
    ++counters_.surfaces[surface].command_saturations;
  }
  CommandMessage sent;
  ch.codec.DecodeCommand(payload.data(), &sent);
  sent_rad_[surface] = sent.deflection_rad;
  if (ch.command_tx.Set(payload)) ++counters_.tx_superseded;
  ch.pending_step = step;
  FlushChannel(surface);
}

void CanServoBridge::FlushChannel(int surface) {
  Channel& ch = channels_[surface];
  if (!ch.command_tx.pending()) return;
  // Taken before the write: on one CPU the servo may answer before write() returns.
  const int64_t now = bus_->NowNs();
  const WriteStatus s = ch.command_tx.Flush(*bus_);
  if (s == WriteStatus::kWouldBlock) {
    ++counters_.tx_would_block;
    return;
  }
  if (s == WriteStatus::kError) {
    ++counters_.tx_errors;
    return;
  }
  ++counters_.surfaces[surface].commands_sent;
  ch.sent_ns[ch.pending_step % Channel::kSentRing] = now;
  ch.sent_step[ch.pending_step % Channel::kSentRing] = ch.pending_step;
  ch.last_written_step = ch.pending_step;
  ch.any_sent = true;
  if (ch.unanswered_since_ns < 0) ch.unanswered_since_ns = now;
}

void CanServoBridge::FlushCommands() {
  for (int i = 0; i < kSurfaceCount; ++i) FlushChannel(i);
}

bool CanServoBridge::SendFaultCommand(int surface, const FaultCommandMessage& command) {
  if (surface < 0 || surface >= kSurfaceCount || state_ == BridgeState::kUnconfigured) {
    return false;
  }
  Channel& ch = channels_[surface];
  std::array<uint8_t, 8> payload{};
  ch.codec.EncodeFaultCommand(command, payload.data());
  ch.fault_tx.Set(payload);
  const WriteStatus s = ch.fault_tx.Flush(*bus_);
  if (s == WriteStatus::kWouldBlock) ++counters_.tx_would_block;
  if (s == WriteStatus::kError) ++counters_.tx_errors;
  return s != WriteStatus::kError;
}

int CanServoBridge::Poll(std::chrono::nanoseconds timeout) {
  if (state_ == BridgeState::kUnconfigured || state_ == BridgeState::kInactive) return 0;
  FlushCommands();
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (channels_[i].fault_tx.pending()) channels_[i].fault_tx.Flush(*bus_);
  }
  int handled = 0;
  ReadResult r = bus_->Read(timeout);
  // Bounded drain, so that a flooded bus cannot keep the caller here.
  while (r.status != ReadStatus::kTimeout && handled < 1024) {
    if (r.status == ReadStatus::kIoError) break;
    HandleRead(r);
    ++handled;
    r = bus_->Read(std::chrono::nanoseconds(0));
  }
  CheckTimeouts(bus_->NowNs());
  FlushCommands();
  return handled;
}

bool CanServoBridge::WaitForStep(uint32_t step, std::chrono::nanoseconds timeout) {
  const int64_t deadline = bus_->NowNs() + timeout.count();
  for (;;) {
    bool done = true;
    for (int i = 0; i < kSurfaceCount; ++i) {
      const SurfaceFeedback& fb = feedback_[i];
      if (fb.silent) continue;
      if (!fb.valid && fb.feedback_stopped) continue;
      if (!(fb.rx_time_ns > 0 && fb.step == step)) done = false;
    }
    if (done) return true;
    const int64_t left = deadline - bus_->NowNs();
    if (left <= 0) return false;
    Poll(std::chrono::nanoseconds(left));
  }
}

void CanServoBridge::HandleRead(const ReadResult& r) {
  if (r.status == ReadStatus::kBusError) {
    HandleBusError(r.error);
    return;
  }
  if (r.status != ReadStatus::kFrame) return;
  ++counters_.frames_received;
  const auto ref = LookupServoMessage(config_, r.frame.id);
  if (!ref || r.frame.extended || r.frame.rtr) {
    ++counters_.unknown_id;
    return;
  }
  if (ref->kind == ServoMessageKind::kFeedback) {
    HandleFeedback(ref->surface, r.frame);
  } else if (ref->kind == ServoMessageKind::kHeartbeat) {
    HandleHeartbeat(ref->surface, r.frame);
  } else {
    ++counters_.unknown_id;  // another node's commands: not ours to take
  }
}

bool CanServoBridge::Reject(int surface, E2eStatus status) {
  SurfaceCounters& c = counters_.surfaces[surface];
  ++c.rejected[static_cast<int>(RejectReasonOf(status))];
  return false;
}

void CanServoBridge::HandleFeedback(int surface, const CanFrame& f) {
  Channel& ch = channels_[surface];
  SurfaceCounters& c = counters_.surfaces[surface];
  const E2eCheckResult e2e = ch.feedback_rx.CheckAt(f.data.data(), f.dlc, bus_->NowNs(),
                                                    Ns(config_.timing.feedback_timeout_s));
  c.lost_frames += static_cast<uint64_t>(e2e.lost_frames);
  if (!E2eAccepted(e2e.status)) {
    Reject(surface, e2e.status);
    return;
  }
  FeedbackMessage m;
  if (ch.codec.DecodeFeedback(f.data.data(), &m) != DecodeStatus::kOk) {
    ++c.rejected[static_cast<int>(RejectReason::kRange)];
    return;
  }
  if (!ch.any_sent) {
    ++c.rejected[static_cast<int>(RejectReason::kStep)];
    return;
  }
  // The 16-bit echo names the step nearest to the last one written.
  const auto diff = static_cast<int16_t>(m.step - static_cast<uint16_t>(ch.last_written_step));
  SurfaceFeedback& fb = feedback_[surface];
  const uint32_t step = ch.last_written_step + static_cast<uint32_t>(static_cast<int32_t>(diff));
  if (diff > 0 || (ch.any_feedback && static_cast<int32_t>(step - fb.step) < 0)) {
    ++c.rejected[static_cast<int>(RejectReason::kStep)];
    return;
  }
  ++c.feedback_accepted;
  fb.position_rad = m.position_rad;
  fb.rate_radps = m.rate_radps;
  fb.step = step;
  fb.rx_time_ns = f.timestamp_ns > 0 ? f.timestamp_ns : bus_->NowNs();
  fb.round_trip_ns = ch.sent_step[step % Channel::kSentRing] == step
                         ? fb.rx_time_ns - ch.sent_ns[step % Channel::kSentRing]
                         : -1;
  ch.any_feedback = true;
  ch.unanswered_since_ns = -1;
  fb.feedback_stopped = false;
  fb.valid = !fb.silent;
}

void CanServoBridge::HandleHeartbeat(int surface, const CanFrame& f) {
  Channel& ch = channels_[surface];
  SurfaceCounters& c = counters_.surfaces[surface];
  const E2eCheckResult e2e = ch.heartbeat_rx.CheckAt(f.data.data(), f.dlc, bus_->NowNs(),
                                                     Ns(config_.timing.heartbeat_timeout_s));
  c.lost_frames += static_cast<uint64_t>(e2e.lost_frames);
  if (!E2eAccepted(e2e.status)) {
    Reject(surface, e2e.status);
    return;
  }
  HeartbeatMessage m;
  if (ch.codec.DecodeHeartbeat(f.data.data(), &m) != DecodeStatus::kOk) {
    ++c.rejected[static_cast<int>(RejectReason::kRange)];
    return;
  }
  ++c.heartbeats_accepted;
  SurfaceFeedback& fb = feedback_[surface];
  fb.heartbeat = m;
  fb.heartbeat_seen = true;
  fb.heartbeat_rx_ns = f.timestamp_ns > 0 ? f.timestamp_ns : bus_->NowNs();
  ch.last_heartbeat_ns = fb.heartbeat_rx_ns;
  fb.silent = false;
  fb.valid = ch.any_feedback && !fb.feedback_stopped;
}

void CanServoBridge::CheckTimeouts(int64_t now) {
  const TimingConfig& t = config_.timing;
  CheckController(now);
  bool silent = false;
  bool stopped = false;
  for (int i = 0; i < kSurfaceCount; ++i) {
    Channel& ch = channels_[i];
    SurfaceFeedback& fb = feedback_[i];
    SurfaceCounters& c = counters_.surfaces[i];
    if (!fb.silent && now - ch.last_heartbeat_ns > Ns(t.heartbeat_timeout_s)) {
      fb.silent = true;
      ++c.heartbeat_timeouts;
      // Whatever the servo sends after its silence starts a new counter sequence.
      ch.feedback_rx.Resync();
      ch.heartbeat_rx.Resync();
    }
    if (!fb.feedback_stopped && ch.unanswered_since_ns >= 0 &&
        now - ch.unanswered_since_ns > Ns(t.feedback_timeout_s)) {
      fb.feedback_stopped = true;
      ++c.feedback_timeouts;
    }
    fb.valid = ch.any_feedback && !fb.silent && !fb.feedback_stopped;
    silent = silent || fb.silent;
    stopped = stopped || fb.feedback_stopped;
  }
  SetCause(failsafe_cause::kServoSilent, silent);
  SetCause(failsafe_cause::kFeedbackStopped, stopped);
  SetCause(failsafe_cause::kCommandsStopped,
           any_command_ && now - last_command_ns_ > Ns(t.command_timeout_s));
  UpdateState();
  // With the caller gone, keep the servos fed with the fail-safe command so that they hold it
  // (their own command timeout is the last line, for a bridge that is gone too).
  if ((causes_ & failsafe_cause::kCommandsStopped) &&
      now - last_keepalive_ns_ > Ns(t.command_timeout_s / 4.0)) {
    last_keepalive_ns_ = now;
    const CommandMode mode = config_.failsafe.mode == FailSafeMode::kHoldLast
                                 ? CommandMode::kFailSafeHold
                                 : CommandMode::kFailSafeNeutral;
    for (int i = 0; i < kSurfaceCount; ++i) WriteCommand(i, last_step_, FailSafeValueRad(i), mode);
  }
}

void CanServoBridge::SetCause(uint32_t cause, bool on) {
  causes_ = on ? (causes_ | cause) : (causes_ & ~cause);
}

void CanServoBridge::UpdateState() {
  if (state_ == BridgeState::kUnconfigured || state_ == BridgeState::kInactive) return;
  if (causes_ != 0) {
    if (state_ != BridgeState::kFailSafe) {
      ++counters_.failsafe_entries;
      hold_rad_ = sent_rad_;
      state_ = BridgeState::kFailSafe;
      latched_ = config_.failsafe.latch;
    }
    return;
  }
  if (state_ == BridgeState::kFailSafe && latched_) return;
  bool all_seen = true;
  for (const SurfaceFeedback& fb : feedback_) all_seen = all_seen && fb.heartbeat_seen;
  state_ = all_seen ? BridgeState::kOperational : BridgeState::kWaitingForServos;
}

void CanServoBridge::RestartSteps() {
  // Until the new sequence's first command, nothing is "stopped" and no keepalive repeats an
  // old step (it would end the servo's run start with a step ahead of step 0).
  any_command_ = false;
  last_step_ = 0;
  for (int i = 0; i < kSurfaceCount; ++i) {
    channels_[i].any_feedback = false;
    channels_[i].unanswered_since_ns = -1;
    feedback_[i].step = 0;
    feedback_[i].rx_time_ns = 0;
    feedback_[i].valid = false;
  }
}

void CanServoBridge::ResetFailSafe() {
  latched_ = false;
  UpdateState();
}

double CanServoBridge::FailSafeValueRad(int surface) const {
  if (config_.failsafe.mode == FailSafeMode::kHoldLast) return hold_rad_[surface];
  return config_.servos[surface].neutral_deg * kDegToRad;
}

}  // namespace hgv::can
