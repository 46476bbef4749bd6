// The bridge's bus-off rule (README "Timeouts and fail-safe", bus-off): from the interface's own
// controller state, confirmed over time; error frames only make the bridge ask.
#include <cmath>

#include "hgv/can/servo_bridge.h"

namespace hgv::can {
namespace {
int64_t ConfirmNs(double seconds) {
  return static_cast<int64_t>(std::llround(seconds * 1e9));
}
}  // namespace

// An error frame is a hint, not a state: any node (or cansend on vcan) can send one. It only makes
// the bridge ask the interface; bus-off is what the interface itself reports, for
// bus_off_confirm_s (CheckController).
void CanServoBridge::HandleBusError(const BusErrorReport& report) {
  ++counters_.bus_errors;
  if (report.bus_off) {
    ++counters_.bus_off_frames;
    bus_off_claimed_ = true;
  }
  if ((report.bus_off || report.restarted) && controller_query_ns_ < 0) {
    controller_query_ns_ = bus_->NowNs();
  }
}

void CanServoBridge::CheckController(int64_t now) {
  if (controller_query_ns_ < 0 || now < controller_query_ns_) return;
  ++counters_.controller_queries;
  controller_ = bus_->QueryController();
  const int64_t confirm = ConfirmNs(config_.timing.bus_off_confirm_s);
  if (controller_.state == ControllerState::kBusOff) {
    if (bus_off_since_ns_ < 0) bus_off_since_ns_ = now;
    if (now - bus_off_since_ns_ >= confirm && (causes_ & failsafe_cause::kBusOff) == 0) {
      ++counters_.bus_off_events;
      SetCause(failsafe_cause::kBusOff, true);
    }
    controller_query_ns_ = now + confirm / 4;  // watch it until it recovers
    return;
  }
  if (bus_off_claimed_ && bus_off_since_ns_ < 0) ++counters_.bus_off_unconfirmed;
  bus_off_claimed_ = false;
  bus_off_since_ns_ = -1;
  controller_query_ns_ = -1;
  SetCause(failsafe_cause::kBusOff, false);
}

}  // namespace hgv::can
