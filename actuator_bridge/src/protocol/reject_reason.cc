#include "hgv/can/reject_reason.h"

#include <array>

#include "hgv/name_table.h"

namespace hgv::can {
namespace {

constexpr std::array<NamedValue<RejectReason>, kRejectReasonCount> kRejectReasonNames{{
    {RejectReason::kDlc, "dlc"},
    {RejectReason::kDataId, "data_id"},
    {RejectReason::kCrc, "crc"},
    {RejectReason::kCounterInvalid, "counter_invalid"},
    {RejectReason::kCounterRepeated, "counter_repeated"},
    {RejectReason::kCounterSkipped, "counter_skipped"},
    {RejectReason::kRange, "range"},
    {RejectReason::kStep, "step"},
}};

}  // namespace

const char* RejectReasonName(RejectReason reason) {
  return NameIn(kRejectReasonNames, reason);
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
