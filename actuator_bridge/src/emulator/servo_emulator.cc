#include "hgv/can/servo_emulator.h"

#include <algorithm>
#include <cmath>

#include "hgv/can/servo_message_map.h"
#include "hgv/name_table.h"
#include "hgv/units.h"

namespace hgv::can {
namespace {

constexpr std::array<NamedValue<EmulatorClock>, 2> kEmulatorClockNames{{
    {EmulatorClock::kLockstep, "lockstep"},
    {EmulatorClock::kRealtime, "realtime"},
}};

constexpr double kMaxCatchUpS = 10.0;  // a longer gap in servo time is jumped, not integrated

int64_t Ns(double seconds) {
  return static_cast<int64_t>(std::llround(seconds * 1e9));
}

ActiveFault ActiveFaultOf(const actuator::AppliedFault& a) {
  if (!a.active) return ActiveFault::kNone;
  switch (a.mode) {
    case actuator::FaultMode::kGainBias:
      return ActiveFault::kGainBias;
    case actuator::FaultMode::kStuck:
      return ActiveFault::kStuck;
    case actuator::FaultMode::kFloating:
      return ActiveFault::kFloating;
    default:
      return ActiveFault::kNone;
  }
}

}  // namespace

const char* EmulatorClockName(EmulatorClock clock) {
  return NameIn(kEmulatorClockNames, clock);
}

std::optional<EmulatorClock> ParseEmulatorClock(std::string_view name) {
  return ParseIn(kEmulatorClockNames, name);
}

ServoEmulator::ServoEmulator(const CanMappingConfig& mapping, const EmulatorConfig& config,
                             CanBus& bus, unsigned surfaces)
    : mapping_(mapping), config_(config), bus_(bus) {
  const auto& initial = config_.profiles.at(static_cast<size_t>(config_.initial_profile)).faults;
  for (int i = 0; i < kSurfaceCount; ++i) {
    const ServoChannelConfig& c = mapping_.servos[i];
    // Each node owns a whole ActuatorSet (the shared model) and drives only its own surface, so
    // that the nodes stay independent, as separate servos on a rig are.
    std::array<actuator::SurfaceFault, 3> faults{};
    faults[i] = initial[i];
    nodes_.push_back(Node{(surfaces & (1u << i)) != 0, ServoCodec(c),
                          E2eChecker(mapping_.e2e, c.command, kServoFrameDlc),
                          E2eChecker(mapping_.e2e, c.fault, kServoFrameDlc),
                          E2eTxSlot(mapping_.e2e, c.feedback), E2eTxSlot(mapping_.e2e, c.heartbeat),
                          actuator::ActuatorSet(config_.params, faults)});
    nodes_.back().fault = initial[i];
    nodes_.back().status.applied = actuator::Evaluate(initial[i], 0.0);
  }
}

void ServoEmulator::Start() {
  unsigned mask = 0;
  for (int i = 0; i < kSurfaceCount; ++i) mask |= nodes_[i].enabled ? (1u << i) : 0u;
  bus_.SetFilters(
      ServoFilters(mapping_, {ServoMessageKind::kCommand, ServoMessageKind::kFault}, mask));
  const int64_t now = bus_.NowNs();
  for (Node& n : nodes_) n.next_heartbeat_ns = now;
}

void ServoEmulator::SetFault(int surface, const actuator::SurfaceFault& fault) {
  Node& n = nodes_[surface];
  n.fault = fault;
  n.model.SetFault(surface, fault);
  n.status.applied = actuator::Evaluate(fault, n.status.time_s);
}

void ServoEmulator::OnRead(const ReadResult& r) {
  if (r.status != ReadStatus::kFrame || r.frame.extended || r.frame.rtr) return;
  const auto ref = LookupServoMessage(mapping_, r.frame.id);
  if (!ref || !nodes_[ref->surface].enabled) return;
  const int64_t now = r.frame.timestamp_ns > 0 ? r.frame.timestamp_ns : bus_.NowNs();
  if (ref->kind == ServoMessageKind::kCommand) HandleCommand(ref->surface, r.frame, now);
  if (ref->kind == ServoMessageKind::kFault) HandleFault(ref->surface, r.frame);
}

void ServoEmulator::Reject(Node& node, E2eStatus status) {
  ++node.counters.commands_rejected[static_cast<int>(RejectReasonOf(status))];
  node.flags |= error_flags::kCommandRejected;
}

double ServoEmulator::EffectiveCommandRad(const Node& node, int surface) const {
  if (node.status.state == ServoState::kFailSafeNeutral) {
    return mapping_.servos[surface].neutral_deg * kDegToRad;
  }
  return node.status.command_rad;  // operational, or holding the last command
}

void ServoEmulator::AdvanceTo(int surface, double target_s) {
  Node& n = nodes_[surface];
  if (target_s - n.status.time_s > kMaxCatchUpS) n.status.time_s = target_s - kMaxCatchUpS;
  Eigen::Vector3d command = Eigen::Vector3d::Zero();
  command[surface] = EffectiveCommandRad(n, surface);
  const double dt_nominal = config_.servo_period_s;
  while (n.status.time_s < target_s - 1e-9) {
    const double dt = std::min(dt_nominal, target_s - n.status.time_s);
    const double before = n.model.positions_rad()[surface];
    n.model.Step(command, n.status.time_s, dt);
    n.status.time_s += dt;
    n.status.position_rad = n.model.positions_rad()[surface];
    n.status.rate_radps = (n.status.position_rad - before) / dt;
  }
  n.status.applied = n.model.applied_faults()[surface];
  const actuator::SaturationRecord& sat = n.model.saturation()[surface];
  if (sat.position_limited_s > n.position_limited_s) n.flags |= error_flags::kPositionLimited;
  if (sat.rate_limited_s > n.rate_limited_s) n.flags |= error_flags::kRateLimited;
  n.position_limited_s = sat.position_limited_s;
  n.rate_limited_s = sat.rate_limited_s;
}

E2eCheckResult ServoEmulator::CheckCommand(Node& n, const CanFrame& f, int64_t now) {
  const int64_t silence_ns = Ns(config_.command_timeout_s);
  const uint64_t before = n.command_rx.resyncs();
  E2eCheckResult e2e = n.command_rx.CheckAt(f.data.data(), f.dlc, now, silence_ns);
  // A new bridge starts its counters again at 0 while this servo may still hold the old run's
  // counter: a run-start command (CRC and data ID already good) is taken as it is.
  if ((e2e.status == E2eStatus::kRepeatedCounter || e2e.status == E2eStatus::kSkippedCounter) &&
      f.data[6] == static_cast<uint8_t>(CommandMode::kRunStart)) {
    n.command_rx.Resync();
    e2e = n.command_rx.CheckAt(f.data.data(), f.dlc, now, silence_ns);
    ++n.counters.counter_resyncs;
  }
  if (n.command_rx.resyncs() != before) ++n.counters.counter_resyncs;
  return e2e;
}

void ServoEmulator::HandleCommand(int surface, const CanFrame& f, int64_t now) {
  Node& n = nodes_[surface];
  const E2eCheckResult e2e = CheckCommand(n, f, now);
  if (!E2eAccepted(e2e.status)) {
    Reject(n, e2e.status);
    return;
  }
  CommandMessage m;
  if (n.codec.DecodeCommand(f.data.data(), &m) != DecodeStatus::kOk) {
    ++n.counters.commands_rejected[static_cast<int>(RejectReason::kRange)];
    n.flags |= error_flags::kCommandRejected;
    return;
  }
  // Re-synchronisation of the step sequence: after a silence (no command applied for the
  // servo's command timeout), and whenever run-start commands begin or end (a new run).
  const bool run_start = m.mode == CommandMode::kRunStart;
  if (n.started && now - n.last_command_ns > Ns(config_.command_timeout_s)) n.step_synced = false;
  if (run_start != n.in_run_start) {
    n.step_synced = false;
    if (run_start) ++n.counters.run_starts;
  }
  if (config_.clock == EmulatorClock::kLockstep) {
    if (!ApplyLockstep(surface, m)) return;
  } else {
    if (!n.started) {
      n.next_tick_ns = now + Ns(config_.servo_period_s);
      n.next_feedback_ns = now;
    }
    if (!n.step_synced) ++n.counters.step_resyncs;
    n.status.command_rad = m.deflection_rad;
    n.status.last_step =
        !n.step_synced
            ? m.step
            : n.status.last_step +
                  static_cast<int16_t>(m.step - static_cast<uint16_t>(n.status.last_step));
    n.step_synced = true;
  }
  ++n.counters.commands_accepted;
  n.started = true;
  n.in_run_start = run_start;
  n.last_command_ns = now;
  n.status.state = ServoState::kOperational;
  if (config_.clock == EmulatorClock::kLockstep) SendFeedback(surface);
}

bool ServoEmulator::ApplyLockstep(int surface, const CommandMessage& m) {
  Node& n = nodes_[surface];
  const double period = mapping_.timing.command_period_s;
  if (!n.step_synced) {
    // Taken as it is: servo time is re-based on this step, the surface is not moved over the gap.
    ++n.counters.step_resyncs;
    n.step_synced = true;
    n.status.last_step = m.step;
    n.status.time_s = m.step * period;
    n.status.command_rad = m.deflection_rad;
    AdvanceTo(surface, (m.step + 1) * period);
    return true;
  }
  const int64_t step =
      n.status.last_step + static_cast<int16_t>(m.step - static_cast<uint16_t>(n.status.last_step));
  if (step < n.status.last_step) {
    ++n.counters.stale_commands;
    return false;
  }
  if (step - n.status.last_step > config_.step_window) {
    // One frame must not move servo time by more than the window (a wedge otherwise: every
    // normal command after it would be stale). Not applied, so a bridge that really jumped
    // is followed again after the command timeout's silence.
    ++n.counters.commands_rejected[static_cast<int>(RejectReason::kStep)];
    n.flags |= error_flags::kCommandRejected;
    return false;
  }
  if (step > n.status.last_step) {
    AdvanceTo(surface, static_cast<double>(step) * period);  // held command over missed steps
    n.status.command_rad = m.deflection_rad;
    AdvanceTo(surface, static_cast<double>(step + 1) * period);
    n.status.last_step = step;
  } else {
    n.status.command_rad = m.deflection_rad;  // same step again (bridge keepalive): no time passes
  }
  return true;
}

void ServoEmulator::HandleFault(int surface, const CanFrame& f) {
  Node& n = nodes_[surface];
  const E2eCheckResult e2e =
      n.fault_rx.CheckAt(f.data.data(), f.dlc, bus_.NowNs(), Ns(config_.command_timeout_s));
  if (!E2eAccepted(e2e.status)) {
    Reject(n, e2e.status);
    return;
  }
  FaultCommandMessage m;
  if (n.codec.DecodeFaultCommand(f.data.data(), &m) != DecodeStatus::kOk ||
      (m.action == FaultAction::kProfile && m.profile_index >= config_.profiles.size()) ||
      (m.action == FaultAction::kGainBias && m.gain <= 0.0)) {
    ++n.counters.commands_rejected[static_cast<int>(RejectReason::kRange)];
    n.flags |= error_flags::kCommandRejected;
    return;
  }
  ++n.counters.fault_commands;
  const double now_s = n.status.time_s;
  actuator::SurfaceFault fault;
  switch (m.action) {
    case FaultAction::kClear:
      break;
    case FaultAction::kGainBias:
      fault.mode = actuator::FaultMode::kGainBias;
      fault.gain = {m.gain, m.gain, m.gain, now_s, now_s};
      fault.bias_rad = {m.bias_rad, m.bias_rad, m.bias_rad, now_s, now_s};
      break;
    case FaultAction::kProfile:
      fault = config_.profiles[m.profile_index].faults[surface];
      break;
    case FaultAction::kStuck:
      fault.mode = actuator::FaultMode::kStuck;
      fault.t_start_s = now_s;
      break;
    case FaultAction::kFloating:
      fault.mode = actuator::FaultMode::kFloating;
      fault.t_start_s = now_s;
      break;
  }
  SetFault(surface, fault);
}

void ServoEmulator::Flush(Node& n) {
  for (E2eTxSlot* slot : {&n.feedback_tx, &n.heartbeat_tx}) {
    if (slot->pending() && slot->Flush(bus_) == WriteStatus::kWouldBlock) {
      ++n.counters.tx_would_block;
    }
  }
}

void ServoEmulator::SendFeedback(int surface) {
  Node& n = nodes_[surface];
  std::array<uint8_t, 8> payload{};
  FeedbackMessage m{n.status.position_rad, static_cast<uint16_t>(n.status.last_step & 0xFFFF),
                    n.status.rate_radps};
  n.codec.EncodeFeedback(m, payload.data());
  n.feedback_tx.Set(payload);
  ++n.counters.feedback_sent;
  Flush(n);
}

void ServoEmulator::SendHeartbeat(int surface) {
  Node& n = nodes_[surface];
  std::array<uint8_t, 8> payload{};
  HeartbeatMessage m;
  m.state = n.status.state;
  m.fault = ActiveFaultOf(n.status.applied);
  m.error_flags = n.flags;
  m.gain = n.status.applied.gain;
  m.bias_rad = n.status.applied.bias_rad;
  n.codec.EncodeHeartbeat(m, payload.data());
  n.heartbeat_tx.Set(payload);
  ++n.counters.heartbeats_sent;
  // Limit flags report the last period; timeout and rejection persist while they hold.
  n.flags &= error_flags::kCommandTimeout;
  Flush(n);
}

int64_t ServoEmulator::Service() {
  const int64_t now = bus_.NowNs();
  int64_t next = now + Ns(0.1);
  const TimingConfig& t = mapping_.timing;
  for (int i = 0; i < kSurfaceCount; ++i) {
    Node& n = nodes_[i];
    if (!n.enabled) continue;
    Flush(n);
    // Commands stopped: the servo's own fail-safe.
    if (n.started && now - n.last_command_ns > Ns(config_.command_timeout_s)) {
      if (n.status.state == ServoState::kOperational) {
        ++n.counters.command_timeouts;
        n.status.state = config_.command_timeout_mode == FailSafeMode::kHoldLast
                             ? ServoState::kFailSafeHold
                             : ServoState::kFailSafeNeutral;
      }
      n.flags |= error_flags::kCommandTimeout;
    } else if (n.started) {
      n.flags &= static_cast<uint8_t>(~error_flags::kCommandTimeout);
      next = std::min(next, n.last_command_ns + Ns(config_.command_timeout_s) + 1);
    }
    if (config_.clock == EmulatorClock::kRealtime && n.started) {
      const int64_t period = Ns(config_.servo_period_s);
      if (now - n.next_tick_ns > 100 * period)
        n.next_tick_ns = now;  // we were stopped: no catch-up
      while (now >= n.next_tick_ns) {
        AdvanceTo(i, n.status.time_s + config_.servo_period_s);
        n.next_tick_ns += period;
      }
      if (now >= n.next_feedback_ns) {
        SendFeedback(i);
        n.next_feedback_ns = std::max(n.next_feedback_ns + Ns(config_.feedback_period_s), now);
      }
      next = std::min({next, n.next_tick_ns, n.next_feedback_ns});
    }
    if (now >= n.next_heartbeat_ns) {
      SendHeartbeat(i);
      n.next_heartbeat_ns = std::max(n.next_heartbeat_ns + Ns(t.heartbeat_period_s), now);
    }
    next = std::min(next, n.next_heartbeat_ns);
    if (n.feedback_tx.pending() || n.heartbeat_tx.pending())
      next = std::min(next, now + Ns(0.0005));
  }
  return next;
}

}  // namespace hgv::can
