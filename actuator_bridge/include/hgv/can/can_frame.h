#pragma once
// A classical CAN frame as the bus interface passes it, and a decoded error frame.

#include <array>
#include <cstdint>
#include <string>

namespace hgv::can {

struct CanFrame {
  uint32_t id = 0;  // 11-bit (or 29-bit if extended) identifier, no flag bits
  bool extended = false;
  bool rtr = false;
  uint8_t dlc = 0;
  std::array<uint8_t, 8> data{};
  // Receive time on the bus's clock (CanBus::NowNs, monotonic). For SocketCAN it is the kernel's
  // receive timestamp (SO_TIMESTAMPNS) moved onto CLOCK_MONOTONIC. 0 for frames not received.
  int64_t timestamp_ns = 0;
};

// What an error frame (CAN_ERR_FLAG) says, after linux/can/error.h.
struct BusErrorReport {
  uint32_t error_class = 0;  // CAN_ERR_* class bits of the identifier
  bool bus_off = false;
  bool error_passive = false;
  bool error_warning = false;
  bool restarted = false;  // controller restarted after bus-off
  std::array<uint8_t, 8> data{};
  int64_t timestamp_ns = 0;
  std::string Describe() const;
};

std::string FormatFrame(const CanFrame& frame);  // candump style "110#0102..."

}  // namespace hgv::can
