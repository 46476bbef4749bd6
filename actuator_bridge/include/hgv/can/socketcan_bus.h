#pragma once
// SocketCAN backend: a raw AF_CAN socket bound to one interface (vcan0, can0, ...), non-blocking,
// with kernel receive timestamps (SO_TIMESTAMPNS) and all error classes reported. The bit rate
// of a real interface is set outside (ip link set can0 type can bitrate 500000).

#include <string>

#include "hgv/can/can_bus.h"

namespace hgv::can {

struct SocketCanOptions {
  bool receive_own_messages = false;  // CAN_RAW_RECV_OWN_MSGS
  bool report_errors = true;          // CAN_RAW_ERR_FILTER = CAN_ERR_MASK
  int receive_buffer_bytes = 0;       // SO_RCVBUF; 0 keeps the kernel default
};

class SocketCanBus final : public CanBus {
 public:
  explicit SocketCanBus(std::string interface, SocketCanOptions options = {});
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  void Open() override;
  void Close() override;
  void SetFilters(const std::vector<CanFilter>& filters) override;
  WriteStatus Write(const CanFrame& frame) override;
  ReadResult Read(std::chrono::nanoseconds timeout) override;
  int64_t NowNs() const override;
  std::string name() const override { return "socketcan:" + interface_; }
  int fd() const { return fd_; }
  // netlink RTM_GETLINK of the interface: IFLA_CAN_STATE and IFLA_CAN_BERR_COUNTER (kUnknown for
  // interfaces without them, such as vcan).
  ControllerStatus QueryController() override;

 private:
  ReadResult Receive();  // one non-blocking recvmsg
  std::string interface_;
  SocketCanOptions options_;
  int fd_ = -1;
};

}  // namespace hgv::can
