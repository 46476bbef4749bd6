#pragma once
// Why a received frame was rejected: the one list that the bridge (bridge_counters.h) and the
// servo emulator (servo_emulator.h) both count by, so that their reports use the same words.

#include "hgv/can/e2e.h"

namespace hgv::can {

enum class RejectReason : int {
  kDlc = 0,          // wrong data length
  kDataId,           // data ID nibble of another message (P11 nibble mode)
  kCrc,              // CRC mismatch
  kCounterInvalid,   // P11 counter 15
  kCounterRepeated,  // same alive counter as the last accepted frame
  kCounterSkipped,   // alive counter jumped by more than max_delta_counter
  kRange,            // a field outside its configured range or enumeration
  kStep,             // feedback for a step not sent yet, or older than feedback already taken
  kCount
};
constexpr int kRejectReasonCount = static_cast<int>(RejectReason::kCount);

// "dlc", "data_id", "crc", "counter_invalid", "counter_repeated", "counter_skipped", "range",
// "step" (the keys of the bridge's and the emulator's JSON counters); "unknown" for any other.
const char* RejectReasonName(RejectReason reason);

// The reject reason of a failed E2E check.
RejectReason RejectReasonOf(E2eStatus status);

}  // namespace hgv::can
