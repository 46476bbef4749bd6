// SocketCanBus::QueryController: the controller's state from the kernel (rtnetlink RTM_GETLINK,
// IFLA_LINKINFO -> IFLA_INFO_DATA -> IFLA_CAN_STATE / IFLA_CAN_BERR_COUNTER), the source the
// bridge trusts for bus-off instead of error frames anyone can send.
#include <linux/can/netlink.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstring>

#include "hgv/can/socketcan_bus.h"

namespace hgv::can {
namespace {

ControllerState FromKernel(uint32_t state) {
  switch (state) {
    case CAN_STATE_ERROR_ACTIVE:
      return ControllerState::kErrorActive;
    case CAN_STATE_ERROR_WARNING:
      return ControllerState::kErrorWarning;
    case CAN_STATE_ERROR_PASSIVE:
      return ControllerState::kErrorPassive;
    case CAN_STATE_BUS_OFF:
      return ControllerState::kBusOff;
    case CAN_STATE_STOPPED:
      return ControllerState::kStopped;
    default:
      return ControllerState::kUnknown;
  }
}

// Walks the attributes of [data, data + len) and calls f(type, payload, payload length).
template <typename F>
void ForEachAttr(const void* data, int len, F f) {
  for (auto* a = static_cast<const rtattr*>(data); RTA_OK(a, len); a = RTA_NEXT(a, len)) {
    f(a->rta_type & NLA_TYPE_MASK, RTA_DATA(a), static_cast<int>(RTA_PAYLOAD(a)));
  }
}

void ParseCanInfo(const void* data, int len, ControllerStatus* out) {
  ForEachAttr(data, len, [out](int type, const void* p, int n) {
    if (type == IFLA_CAN_STATE && n >= 4) {
      uint32_t s = 0;
      std::memcpy(&s, p, 4);
      out->state = FromKernel(s);
    }
    if (type == IFLA_CAN_BERR_COUNTER && n >= static_cast<int>(sizeof(can_berr_counter))) {
      can_berr_counter c{};
      std::memcpy(&c, p, sizeof c);
      out->tx_errors = c.txerr;
      out->rx_errors = c.rxerr;
    }
  });
}

}  // namespace

ControllerStatus SocketCanBus::QueryController() {
  ControllerStatus out;
  const unsigned index = if_nametoindex(interface_.c_str());
  if (index == 0) return out;
  const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return out;
  struct {
    nlmsghdr h;
    ifinfomsg i;
  } req{};
  req.h.nlmsg_len = NLMSG_LENGTH(sizeof(ifinfomsg));
  req.h.nlmsg_type = RTM_GETLINK;
  req.h.nlmsg_flags = NLM_F_REQUEST;
  req.i.ifi_family = AF_UNSPEC;
  req.i.ifi_index = static_cast<int>(index);
  timeval tv{0, 100000};  // the kernel answers at once; never hang the caller
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  std::array<char, 8192> buf{};
  int n = -1;
  if (send(fd, &req, req.h.nlmsg_len, 0) == static_cast<ssize_t>(req.h.nlmsg_len)) {
    n = static_cast<int>(recv(fd, buf.data(), buf.size(), 0));
  }
  close(fd);
  for (auto* h = reinterpret_cast<const nlmsghdr*>(buf.data()); n > 0 && NLMSG_OK(h, n);
       h = NLMSG_NEXT(h, n)) {
    if (h->nlmsg_type != RTM_NEWLINK) continue;
    const auto* info = static_cast<const ifinfomsg*>(NLMSG_DATA(h));
    ForEachAttr(IFLA_RTA(info), static_cast<int>(IFLA_PAYLOAD(h)),
                [&out](int t, const void* p, int l) {
                  if (t != IFLA_LINKINFO) return;
                  ForEachAttr(p, l, [&out](int t2, const void* p2, int l2) {
                    if (t2 == IFLA_INFO_DATA) ParseCanInfo(p2, l2, &out);
                  });
                });
  }
  return out;
}

}  // namespace hgv::can
