#include "hgv/can/can_bus.h"

#include <linux/can.h>
#include <linux/can/error.h>

#include <cstdio>

namespace hgv::can {

int64_t ClockNs(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

const char* ControllerStateName(ControllerState state) {
  switch (state) {
    case ControllerState::kErrorActive:
      return "error_active";
    case ControllerState::kErrorWarning:
      return "error_warning";
    case ControllerState::kErrorPassive:
      return "error_passive";
    case ControllerState::kBusOff:
      return "bus_off";
    case ControllerState::kStopped:
      return "stopped";
    default:
      return "unknown";
  }
}

void CanBus::NoteErrorFrame(const BusErrorReport& report) {
  ++stats_.error_frames;
  if (report.bus_off) {
    if (!stats_.bus_off) ++stats_.bus_off_events;
    stats_.bus_off = true;
  }
  if (report.restarted) stats_.bus_off = false;
}

BusErrorReport DecodeErrorFrame(uint32_t can_id_without_flags, const uint8_t* data, uint8_t dlc) {
  BusErrorReport r;
  r.error_class = can_id_without_flags & CAN_ERR_MASK;
  for (int i = 0; i < 8 && i < dlc; ++i) r.data[i] = data[i];
  r.bus_off = (r.error_class & CAN_ERR_BUSOFF) != 0;
  r.restarted = (r.error_class & CAN_ERR_RESTARTED) != 0;
  if (r.error_class & CAN_ERR_CRTL) {
    const uint8_t ctrl = r.data[1];
    r.error_passive = (ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0;
    r.error_warning = (ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0;
  }
  return r;
}

std::string BusErrorReport::Describe() const {
  std::string s;
  auto add = [&s](const char* what) {
    if (!s.empty()) s += ",";
    s += what;
  };
  if (error_class & CAN_ERR_TX_TIMEOUT) add("tx_timeout");
  if (error_class & CAN_ERR_LOSTARB) add("lost_arbitration");
  if (error_class & CAN_ERR_CRTL) add("controller");
  if (error_class & CAN_ERR_PROT) add("protocol");
  if (error_class & CAN_ERR_TRX) add("transceiver");
  if (error_class & CAN_ERR_ACK) add("no_ack");
  if (error_class & CAN_ERR_BUSOFF) add("bus_off");
  if (error_class & CAN_ERR_BUSERROR) add("bus_error");
  if (error_class & CAN_ERR_RESTARTED) add("restarted");
  if (error_passive) add("error_passive");
  if (error_warning) add("error_warning");
  return s.empty() ? "none" : s;
}

std::string FormatFrame(const CanFrame& frame) {
  char buf[40];
  int n = frame.extended ? std::snprintf(buf, sizeof buf, "%08X#", frame.id)
                         : std::snprintf(buf, sizeof buf, "%03X#", frame.id);
  for (int i = 0; i < frame.dlc && i < 8; ++i) {
    n += std::snprintf(buf + n, sizeof buf - n, "%02X", frame.data[i]);
  }
  return buf;
}

}  // namespace hgv::can
