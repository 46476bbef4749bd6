#include "hgv/can/socketcan_bus.h"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hgv::can {
namespace {

std::string Errno(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}

}  // namespace

SocketCanBus::SocketCanBus(std::string interface, SocketCanOptions options)
    : interface_(std::move(interface)), options_(options) {}

SocketCanBus::~SocketCanBus() {
  Close();
}

void SocketCanBus::Open() {
  Close();
  auto fail = [this](const std::string& why) {
    const int saved = errno;
    Close();
    errno = saved;
    throw CanBusError("SocketCAN interface '" + interface_ + "': " + why);
  };
  if (interface_.empty() || interface_.size() >= IFNAMSIZ) {
    throw CanBusError("SocketCAN interface name '" + interface_ + "' is empty or too long");
  }
  fd_ = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) {
    fail(Errno("socket(PF_CAN, SOCK_RAW, CAN_RAW)") +
         (errno == EAFNOSUPPORT ? " (this kernel has no AF_CAN; see tests/can/README.md)" : ""));
  }
  const unsigned index = if_nametoindex(interface_.c_str());
  if (index == 0) fail(Errno("if_nametoindex"));
  const int on = 1;
  if (setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) {
    fail(Errno("setsockopt(SO_TIMESTAMPNS)"));
  }
  const can_err_mask_t err_mask = options_.report_errors ? CAN_ERR_MASK : 0;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) < 0) {
    fail(Errno("setsockopt(CAN_RAW_ERR_FILTER)"));
  }
  const int own = options_.receive_own_messages ? 1 : 0;
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, &own, sizeof own) < 0) {
    fail(Errno("setsockopt(CAN_RAW_RECV_OWN_MSGS)"));
  }
  if (options_.receive_buffer_bytes > 0 &&
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &options_.receive_buffer_bytes,
                 sizeof options_.receive_buffer_bytes) < 0) {
    fail(Errno("setsockopt(SO_RCVBUF)"));
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail(Errno("bind"));
}

void SocketCanBus::Close() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

void SocketCanBus::SetFilters(const std::vector<CanFilter>& filters) {
  if (fd_ < 0)
    throw CanBusError("SocketCAN interface '" + interface_ + "': SetFilters before Open");
  std::vector<can_filter> raw;
  if (filters.empty()) raw.push_back({0, 0});  // zero filters would receive nothing
  for (const CanFilter& f : filters) {
    const canid_t flag = f.extended ? CAN_EFF_FLAG : 0;
    raw.push_back({f.id | flag, f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG});
  }
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                 static_cast<socklen_t>(raw.size() * sizeof(can_filter))) < 0) {
    throw CanBusError("SocketCAN interface '" + interface_ + "': " + Errno("CAN_RAW_FILTER"));
  }
}

WriteStatus SocketCanBus::Write(const CanFrame& frame) {
  can_frame raw{};
  raw.can_id = frame.id | (frame.extended ? CAN_EFF_FLAG : 0) | (frame.rtr ? CAN_RTR_FLAG : 0);
  raw.len = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(raw.data, frame.data.data(), 8);
  const ssize_t n = write(fd_, &raw, sizeof raw);
  if (n == static_cast<ssize_t>(sizeof raw)) {
    ++stats_.frames_written;
    return WriteStatus::kOk;
  }
  if (n < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++stats_.write_would_block;
    return WriteStatus::kWouldBlock;
  }
  ++stats_.write_errors;
  return WriteStatus::kError;
}

ReadResult SocketCanBus::Receive() {
  ReadResult result;
  can_frame raw{};
  iovec iov{&raw, sizeof raw};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return result;  // kTimeout
    result.status = ReadStatus::kIoError;
    result.error_number = errno;
    return result;
  }
  if (n < static_cast<ssize_t>(CAN_MTU)) {
    result.status = ReadStatus::kIoError;
    result.error_number = EMSGSIZE;
    return result;
  }
  // The kernel stamps CLOCK_REALTIME; move it onto the monotonic clock used for timeouts.
  int64_t stamp_ns = NowNs();
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      const int64_t realtime_ns = static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
      const int64_t offset = ClockNs(CLOCK_REALTIME) - ClockNs(CLOCK_MONOTONIC);
      stamp_ns = realtime_ns - offset;
    }
  }
  if (raw.can_id & CAN_ERR_FLAG) {
    result.status = ReadStatus::kBusError;
    result.error = DecodeErrorFrame(raw.can_id & CAN_ERR_MASK, raw.data, raw.len);
    result.error.timestamp_ns = stamp_ns;
    NoteErrorFrame(result.error);
    return result;
  }
  result.status = ReadStatus::kFrame;
  CanFrame& f = result.frame;
  f.extended = (raw.can_id & CAN_EFF_FLAG) != 0;
  f.rtr = (raw.can_id & CAN_RTR_FLAG) != 0;
  f.id = raw.can_id & (f.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
  f.dlc = raw.len > 8 ? 8 : raw.len;
  std::memcpy(f.data.data(), raw.data, 8);
  f.timestamp_ns = stamp_ns;
  ++stats_.frames_read;
  return result;
}

ReadResult SocketCanBus::Read(std::chrono::nanoseconds timeout) {
  if (fd_ < 0) {
    ReadResult r;
    r.status = ReadStatus::kIoError;
    r.error_number = EBADF;
    return r;
  }
  ReadResult r = Receive();
  if (r.status != ReadStatus::kTimeout || timeout.count() <= 0) return r;
  pollfd p{fd_, POLLIN, 0};
  const auto ns = timeout.count();
  timespec ts{static_cast<time_t>(ns / 1000000000LL), static_cast<long>(ns % 1000000000LL)};
  const int ready = ppoll(&p, 1, &ts, nullptr);
  if (ready <= 0) return r;  // timeout or EINTR: the caller's loop decides
  if (p.revents & (POLLERR | POLLNVAL)) {
    r.status = ReadStatus::kIoError;
    r.error_number = EIO;
    return r;
  }
  return Receive();
}

int64_t SocketCanBus::NowNs() const {
  return ClockNs(CLOCK_MONOTONIC);
}

}  // namespace hgv::can
