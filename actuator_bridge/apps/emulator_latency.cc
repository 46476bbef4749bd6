#include "emulator_latency.h"

#include "hgv/can/servo_message_map.h"
#include "hgv/realtime/clock.h"

namespace hgv::can {

using realtime::LatencyEvent;

EmulatorLatencyMarks::EmulatorLatencyMarks(const ServoEmulator& emulator, CanBus& bus,
                                           std::unique_ptr<realtime::LatencyLogWriter> log)
    : emu_(emulator), bus_(bus), log_(std::move(log)) {
  for (int i = 0; i < kSurfaceCount; ++i) {
    accepted_[i] = emu_.counters(i).commands_accepted;
  }
}

void EmulatorLatencyMarks::BeforeWrite(const CanFrame& frame, const CanMappingConfig& mapping) {
  if (!log_ || frame.extended) return;
  const auto ref = LookupServoMessage(mapping, frame.id);
  if (!ref || ref->kind != ServoMessageKind::kFeedback) return;
  // The emulator has applied the command (its step) before it sends the feedback.
  const int64_t step = emu_.status(ref->surface).last_step;
  if (step >= 0) {
    log_->Mark(static_cast<uint32_t>(step), LatencyEvent::kServoSendsFeedback,
               realtime::MonotonicNowNs());
  }
}

void EmulatorLatencyMarks::AfterRead(const ReadResult& r) {
  if (!log_) return;
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (!emu_.emulates(i)) continue;
    const uint64_t accepted = emu_.counters(i).commands_accepted;
    if (accepted != accepted_[i]) {
      accepted_[i] = accepted;
      const int64_t step = emu_.status(i).last_step;
      const int64_t t = r.frame.timestamp_ns > 0 ? r.frame.timestamp_ns : bus_.NowNs();
      if (step >= 0) {
        log_->Mark(static_cast<uint32_t>(step), LatencyEvent::kServoReceivesCommand, t);
      }
    }
  }
}

void EmulatorLatencyMarks::Close() {
  if (log_) log_->Close();
}

}  // namespace hgv::can
