#include "counters_json.h"

namespace hgv::can {

nlohmann::json RejectedJson(const std::array<uint64_t, kRejectReasonCount>& rejected) {
  nlohmann::json j = nlohmann::json::object();
  for (int r = 0; r < kRejectReasonCount; ++r) {
    j[RejectReasonName(static_cast<RejectReason>(r))] = rejected[r];
  }
  return j;
}

}  // namespace hgv::can
