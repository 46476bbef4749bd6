#pragma once
// One outgoing E2E-protected message with a one-frame mailbox. The counter is spent only when the
// bus takes the frame, so a frame refused with ENOBUFS and sent later, or replaced by a newer
// payload meanwhile, still reaches the receiver with consecutive counters.

#include <array>

#include "hgv/can/can_bus.h"
#include "hgv/can/e2e.h"

namespace hgv::can {

class E2eTxSlot {
 public:
  E2eTxSlot(const E2eConfig& e2e, const MessageConfig& message, uint8_t dlc = 8)
      : protector_(e2e, message), can_id_(message.can_id), dlc_(dlc) {}

  // Stores the payload (bytes 2..) to send; returns true if it replaced one not yet sent.
  bool Set(const std::array<uint8_t, 8>& payload) {
    const bool superseded = pending_;
    payload_ = payload;
    pending_ = true;
    return superseded;
  }
  // Sends the pending payload, if any. kWouldBlock keeps it pending for the next Flush.
  WriteStatus Flush(CanBus& bus) {
    if (!pending_) return WriteStatus::kOk;
    CanFrame f;
    f.id = can_id_;
    f.dlc = dlc_;
    f.data = payload_;
    protector_.Protect(f.data.data(), dlc_);
    const WriteStatus s = bus.Write(f);
    if (s == WriteStatus::kOk) {
      protector_.Advance();
      pending_ = false;
    } else if (s == WriteStatus::kError) {
      pending_ = false;  // not retried: the next payload goes out with the same counter
    }
    return s;
  }
  bool pending() const { return pending_; }
  uint32_t can_id() const { return can_id_; }

 private:
  E2eProtector protector_;
  uint32_t can_id_;
  uint8_t dlc_;
  std::array<uint8_t, 8> payload_{};
  bool pending_ = false;
};

}  // namespace hgv::can
