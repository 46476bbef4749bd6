#include "hgv/can/bridge_counters.h"

namespace hgv::can {

const char* RejectReasonName(RejectReason reason) {
  switch (reason) {
    case RejectReason::kDlc:
      return "dlc";
    case RejectReason::kDataId:
      return "data_id";
    case RejectReason::kCrc:
      return "crc";
    case RejectReason::kCounterInvalid:
      return "counter_invalid";
    case RejectReason::kCounterRepeated:
      return "counter_repeated";
    case RejectReason::kCounterSkipped:
      return "counter_skipped";
    case RejectReason::kRange:
      return "range";
    case RejectReason::kStep:
      return "step";
    case RejectReason::kCount:
      break;
  }
  return "unknown";
}

uint64_t SurfaceCounters::RejectedTotal() const {
  uint64_t n = 0;
  for (uint64_t r : rejected) n += r;
  return n;
}

uint64_t BridgeCounters::Rejected(RejectReason reason) const {
  uint64_t n = 0;
  for (const SurfaceCounters& s : surfaces) n += s.rejected[static_cast<int>(reason)];
  return n;
}

uint64_t BridgeCounters::RejectedTotal() const {
  uint64_t n = 0;
  for (const SurfaceCounters& s : surfaces) n += s.RejectedTotal();
  return n;
}

RejectReason RejectReasonOf(E2eStatus status) {
  switch (status) {
    case E2eStatus::kWrongDlc:
      return RejectReason::kDlc;
    case E2eStatus::kWrongDataId:
      return RejectReason::kDataId;
    case E2eStatus::kInvalidCounter:
      return RejectReason::kCounterInvalid;
    case E2eStatus::kRepeatedCounter:
      return RejectReason::kCounterRepeated;
    case E2eStatus::kSkippedCounter:
      return RejectReason::kCounterSkipped;
    default:
      return RejectReason::kCrc;
  }
}

}  // namespace hgv::can
