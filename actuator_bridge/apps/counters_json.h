#pragma once
// Rejected-frame counts as JSON, keyed by reject reason ("crc": 2, ...): the same words in the
// bridge probe's and the servo emulator's reports (the vcan tests read both).

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>

#include "hgv/can/reject_reason.h"

namespace hgv::can {

nlohmann::json RejectedJson(const std::array<uint64_t, kRejectReasonCount>& rejected);

}  // namespace hgv::can
