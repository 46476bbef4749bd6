#pragma once
// Bit-rate emulation for a bus that has no timing of its own (vcan): a CanBus decorator that
// lets each frame occupy the bus for its worst-case length at the configured bit rate. Frames
// this node sends are queued, win arbitration by lowest identifier, and reach the wire when their
// last bit would; frames received are delivered when their last bit would have arrived. One node
// on the bus (the servo emulator) applies it, so that the bus time is counted once.

#include <deque>
#include <memory>
#include <vector>

#include "hgv/can/can_bus.h"

namespace hgv::can {

// Worst-case bits of a classical data frame with bit stuffing (Davis et al. 2007): standard
// 11-bit: 55 + 10 n, extended 29-bit: 80 + 10 n, n = data bytes; interframe space included.
int WorstCaseFrameBits(uint8_t dlc, bool extended);
int64_t FrameDurationNs(uint8_t dlc, bool extended, int64_t bitrate_bps);

class BitrateEmulatingBus final : public CanBus {
 public:
  BitrateEmulatingBus(std::unique_ptr<CanBus> inner, int64_t bitrate_bps,
                      size_t max_queued_frames = 64);
  void Open() override { inner_->Open(); }
  void Close() override { inner_->Close(); }
  void SetFilters(const std::vector<CanFilter>& filters) override { inner_->SetFilters(filters); }
  // Queues the frame; kWouldBlock when the queue is full.
  WriteStatus Write(const CanFrame& frame) override;
  ReadResult Read(std::chrono::nanoseconds timeout) override;
  int64_t NowNs() const override { return inner_->NowNs(); }
  ControllerStatus QueryController() override { return inner_->QueryController(); }
  std::vector<DropCounter> DropCounters() const override { return inner_->DropCounters(); }
  std::string name() const override { return inner_->name() + "@bitrate"; }
  // Sends whatever is due now; Read calls it too.
  void Pump();
  size_t queued() const { return tx_queue_.size() + (in_flight_ ? 1 : 0); }
  int64_t bitrate_bps() const { return bitrate_bps_; }

 private:
  struct Pending {
    CanFrame frame;
    int64_t ready_ns;  // enqueued (tx) or completed (rx)
  };
  int64_t NextEventNs() const;
  void StartNextTransmission(int64_t now_ns);

  std::unique_ptr<CanBus> inner_;
  int64_t bitrate_bps_;
  size_t max_queued_;
  int64_t bus_free_ns_ = 0;
  std::deque<Pending> tx_queue_;
  bool in_flight_ = false;
  Pending flight_{};                   // ready_ns = completion time
  std::deque<ReadResult> rx_delayed_;  // frame.timestamp_ns = completion time
};

}  // namespace hgv::can
