#include "hgv/can/bitrate_bus.h"

#include <algorithm>

namespace hgv::can {

int WorstCaseFrameBits(uint8_t dlc, bool extended) {
  const int n = std::min<int>(dlc, 8);
  // Bits exposed to stuffing: SOF..CRC; 34 + 8n (standard) or 54 + 8n (extended). One stuff bit
  // per 4 after the first 5, then the 13 fixed-form bits (CRC delimiter, ACK, EOF, IFS).
  const int stuffable = (extended ? 54 : 34) + 8 * n;
  return stuffable + (stuffable - 1) / 4 + 13;
}

int64_t FrameDurationNs(uint8_t dlc, bool extended, int64_t bitrate_bps) {
  return WorstCaseFrameBits(dlc, extended) * 1'000'000'000LL / bitrate_bps;
}

BitrateEmulatingBus::BitrateEmulatingBus(std::unique_ptr<CanBus> inner, int64_t bitrate_bps,
                                         size_t max_queued_frames)
    : inner_(std::move(inner)), bitrate_bps_(bitrate_bps), max_queued_(max_queued_frames) {
  if (bitrate_bps_ <= 0) throw CanBusError("bit-rate emulation needs a positive bit rate");
}

WriteStatus BitrateEmulatingBus::Write(const CanFrame& frame) {
  if (tx_queue_.size() >= max_queued_) {
    ++stats_.write_would_block;
    return WriteStatus::kWouldBlock;
  }
  tx_queue_.push_back({frame, NowNs()});
  ++stats_.frames_written;
  Pump();
  return WriteStatus::kOk;
}

void BitrateEmulatingBus::StartNextTransmission(int64_t now_ns) {
  if (in_flight_ || tx_queue_.empty()) return;
  // Arbitration: of the frames waiting when the bus frees, the lowest identifier goes first.
  const int64_t start = std::max(bus_free_ns_, now_ns);
  auto best = tx_queue_.end();
  for (auto it = tx_queue_.begin(); it != tx_queue_.end(); ++it) {
    if (it->ready_ns <= start && (best == tx_queue_.end() || it->frame.id < best->frame.id))
      best = it;
  }
  if (best == tx_queue_.end()) return;
  flight_ = *best;
  tx_queue_.erase(best);
  flight_.ready_ns =
      start + FrameDurationNs(flight_.frame.dlc, flight_.frame.extended, bitrate_bps_);
  bus_free_ns_ = flight_.ready_ns;
  in_flight_ = true;
}

void BitrateEmulatingBus::Pump() {
  const int64_t now = NowNs();
  StartNextTransmission(now);
  while (in_flight_ && flight_.ready_ns <= now) {
    if (inner_->Write(flight_.frame) == WriteStatus::kWouldBlock) {
      ++stats_.write_would_block;  // the real queue is full too: retry on the next pump
      return;
    }
    in_flight_ = false;
    StartNextTransmission(now);
  }
}

int64_t BitrateEmulatingBus::NextEventNs() const {
  int64_t next = INT64_MAX;
  if (in_flight_) next = flight_.ready_ns;
  if (!rx_delayed_.empty()) next = std::min(next, rx_delayed_.front().frame.timestamp_ns);
  if (!in_flight_ && !tx_queue_.empty()) next = std::min(next, bus_free_ns_);
  return next;
}

ReadResult BitrateEmulatingBus::Read(std::chrono::nanoseconds timeout) {
  const int64_t deadline = NowNs() + timeout.count();
  for (;;) {
    Pump();
    const int64_t now = NowNs();
    if (!rx_delayed_.empty() && rx_delayed_.front().frame.timestamp_ns <= now) {
      ReadResult r = rx_delayed_.front();
      rx_delayed_.pop_front();
      ++stats_.frames_read;
      return r;
    }
    int64_t wait_ns = std::min(deadline, NextEventNs()) - now;
    // A due frame that the real queue refused: back off instead of spinning.
    if (wait_ns <= 0 && in_flight_ && flight_.ready_ns <= now) {
      wait_ns = std::min<int64_t>(100'000, deadline - now);
    }
    ReadResult r = inner_->Read(std::chrono::nanoseconds(std::max<int64_t>(0, wait_ns)));
    if (r.status == ReadStatus::kFrame) {
      // The frame held the bus from when it could start until its last bit.
      const int64_t start = std::max(bus_free_ns_, r.frame.timestamp_ns);
      r.frame.timestamp_ns = start + FrameDurationNs(r.frame.dlc, r.frame.extended, bitrate_bps_);
      bus_free_ns_ = r.frame.timestamp_ns;
      rx_delayed_.push_back(r);
      continue;
    }
    if (r.status == ReadStatus::kBusError) {
      NoteErrorFrame(r.error);
      return r;
    }
    if (r.status == ReadStatus::kIoError) return r;
    if (NowNs() >= deadline &&
        (rx_delayed_.empty() || rx_delayed_.front().frame.timestamp_ns > deadline)) {
      Pump();
      return ReadResult{};
    }
  }
}

}  // namespace hgv::can
