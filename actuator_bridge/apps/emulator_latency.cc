#include "emulator_latency.h"

namespace hgv::can {

using realtime::LatencyEvent;

EmulatorLatencyMarks::EmulatorLatencyMarks(const ServoEmulator& emulator, CanBus& bus,
                                           std::unique_ptr<realtime::LatencyLogWriter> log)
    : emu_(emulator), bus_(bus), log_(std::move(log)) {
  for (int i = 0; i < kSurfaceCount; ++i) {
    accepted_[i] = emu_.counters(i).commands_accepted;
    feedback_[i] = emu_.counters(i).feedback_sent;
  }
}

void EmulatorLatencyMarks::MarkFeedback(int surface) {
  const uint64_t sent = emu_.counters(surface).feedback_sent;
  if (sent == feedback_[surface]) return;
  feedback_[surface] = sent;
  const int64_t step = emu_.status(surface).last_step;
  if (step >= 0) {
    log_->Mark(static_cast<uint32_t>(step), LatencyEvent::kServoSendsFeedback, bus_.NowNs());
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
    MarkFeedback(i);
  }
}

void EmulatorLatencyMarks::AfterService() {
  if (!log_) return;
  for (int i = 0; i < kSurfaceCount; ++i) {
    if (emu_.emulates(i)) MarkFeedback(i);
  }
}

void EmulatorLatencyMarks::Close() {
  if (log_) log_->Close();
}

}  // namespace hgv::can
