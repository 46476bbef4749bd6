#include "hgv/can/cannelloni_bus.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hgv::can {
namespace {

using cannelloni::DecodeError;

constexpr size_t kMaxUdpPayload = 65536;

sockaddr_in ParseAddress(const std::string& address, uint16_t port, const char* what,
                         bool port_zero_ok) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    throw std::invalid_argument(std::string("cannelloni ") + what + "_address '" + address +
                                "' is not a numeric IPv4 address");
  }
  if (port == 0 && !port_zero_ok) {
    throw std::invalid_argument(std::string("cannelloni ") + what + "_port must not be 0");
  }
  return a;
}

std::string Format(const sockaddr_in& a) {
  char ip[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a.sin_addr, ip, sizeof ip);
  return std::string(ip) + ":" + std::to_string(ntohs(a.sin_port));
}

}  // namespace

CannelloniBus::CannelloniBus(CannelloniOptions options) : options_(std::move(options)) {
  // local_port 0 lets the kernel choose (tests); the remote must be a real port.
  local_ = ParseAddress(options_.local_address, options_.local_port, "local", true);
  remote_ = ParseAddress(options_.remote_address, options_.remote_port, "remote", false);
  if (options_.max_frames_per_datagram == 0) {
    throw std::invalid_argument("cannelloni max_frames_per_datagram must be >= 1");
  }
  if (options_.max_datagram_bytes < cannelloni::kHeaderBytes + cannelloni::kMaxFrameBytes ||
      options_.max_datagram_bytes > 65507) {
    throw std::invalid_argument(
        "cannelloni max_datagram_bytes = " + std::to_string(options_.max_datagram_bytes) +
        ": must hold one frame (18) and fit UDP (65507)");
  }
}

CannelloniBus::~CannelloniBus() {
  Close();
}

void CannelloniBus::SetRemote(const std::string& address, uint16_t port) {
  remote_ = ParseAddress(address, port, "remote", false);
  options_.remote_address = address;
  options_.remote_port = port;
  have_rx_sequence_ = false;
}

void CannelloniBus::Open() {
  Close();
  auto fail = [this](const std::string& what) {
    const std::string why = std::strerror(errno);
    Close();
    throw CanBusError("cannelloni " + Format(local_) + " -> " + Format(remote_) + ": " + what +
                      ": " + why);
  };
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket(AF_INET, SOCK_DGRAM)");
  // No SO_REUSEADDR: on UDP it would let two buses share a port silently (and UDP has no
  // TIME_WAIT to wait out).
  const int on = 1;
  if (setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) fail("SO_TIMESTAMPNS");
  if (options_.receive_buffer_bytes > 0 &&
      setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &options_.receive_buffer_bytes,
                 sizeof options_.receive_buffer_bytes) < 0) {
    fail("SO_RCVBUF");
  }
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&local_), sizeof local_) < 0) {
    fail("bind " + Format(local_));
  }
  tx_.assign(options_.max_datagram_bytes, 0);
  rx_.assign(kMaxUdpPayload, 0);
  tx_used_ = 0;
  pending_count_ = 0;
  rx_left_ = 0;
  have_rx_sequence_ = false;
}

void CannelloniBus::Close() {
  if (fd_ >= 0 && pending_count_ > 0) Flush();
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  pending_count_ = 0;
  rx_left_ = 0;
}

void CannelloniBus::SetFilters(const std::vector<CanFilter>& filters) {
  filters_ = filters;
}

bool CannelloniBus::Accepts(const CanFrame& frame) const {
  if (filters_.empty()) return true;
  for (const CanFilter& f : filters_) {
    if (f.extended == frame.extended && (frame.id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

WriteStatus CannelloniBus::Write(const CanFrame& frame) {
  if (fd_ < 0 || frame.dlc > 8 ||
      frame.id > (frame.extended ? cannelloni::kEffMask : cannelloni::kSffMask)) {
    ++stats_.write_errors;
    return WriteStatus::kError;
  }
  const size_t size = cannelloni::EncodedSize(frame);
  if (pending_count_ > 0 && tx_used_ + size > tx_.size()) Flush();
  if (pending_count_ == 0) tx_used_ = cannelloni::kHeaderBytes;
  tx_used_ += cannelloni::EncodeFrame(frame, tx_.data() + tx_used_);
  ++pending_count_;
  if (pending_count_ >= options_.max_frames_per_datagram) return Flush();
  return WriteStatus::kOk;
}

WriteStatus CannelloniBus::Flush() {
  if (pending_count_ == 0) return WriteStatus::kOk;
  if (fd_ < 0) {
    stats_.write_errors += pending_count_;
    pending_count_ = 0;
    return WriteStatus::kError;
  }
  cannelloni::EncodeHeader(tx_sequence_, static_cast<uint16_t>(pending_count_), tx_.data());
  const size_t frames = pending_count_;
  // Sent or not, the batch is gone: like a full SocketCAN queue, a refused frame is not retried.
  pending_count_ = 0;
  ssize_t n;
  do {
    n = sendto(fd_, tx_.data(), tx_used_, MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&remote_),
               sizeof remote_);
  } while (n < 0 && errno == EINTR);
  if (n == static_cast<ssize_t>(tx_used_)) {
    ++tx_sequence_;
    ++cstats_.datagrams_sent;
    stats_.frames_written += frames;
    return WriteStatus::kOk;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    stats_.write_would_block += frames;
    return WriteStatus::kWouldBlock;
  }
  stats_.write_errors += frames;
  return WriteStatus::kError;
}

void CannelloniBus::Reject(DecodeError reason, const std::string& detail) {
  ++cstats_.datagrams_malformed;
  ++cstats_.malformed_by_reason[static_cast<int>(reason)];
  last_reject_ = std::string("malformed datagram from ") + Format(remote_) + " (" +
                 cannelloni::DecodeErrorName(reason) + "): " + detail;
}

bool CannelloniBus::ReceiveDatagram() {
  sockaddr_in source{};
  iovec iov{rx_.data(), rx_.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_name = &source;
  msg.msg_namelen = sizeof source;
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    // ECONNREFUSED: an ICMP port-unreachable for an earlier send; the peer is not up yet.
    if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR && errno != ECONNREFUSED) {
      io_errno_ = errno;
    }
    return false;
  }
  if (!options_.accept_any_source &&
      (source.sin_addr.s_addr != remote_.sin_addr.s_addr || source.sin_port != remote_.sin_port)) {
    ++cstats_.datagrams_foreign;
    last_reject_ =
        "datagram from " + Format(source) + ", which is not the remote " + Format(remote_);
    return false;
  }
  ++cstats_.datagrams_received;
  const size_t size = static_cast<size_t>(n);
  const cannelloni::DecodeStatus status =
      cannelloni::WalkDatagram(rx_.data(), size, nullptr, nullptr);
  if (!status.ok()) {
    Reject(status.error, status.detail);
    return false;
  }
  if (have_rx_sequence_ && status.header.sequence != static_cast<uint8_t>(last_rx_sequence_ + 1)) {
    ++cstats_.sequence_breaks;
  }
  have_rx_sequence_ = true;
  last_rx_sequence_ = status.header.sequence;
  // The kernel stamps CLOCK_REALTIME; move it onto the monotonic clock the bench times with.
  int64_t stamp_ns = NowNs();
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      const int64_t realtime_ns = static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
      stamp_ns = realtime_ns - (ClockNs(CLOCK_REALTIME) - ClockNs(CLOCK_MONOTONIC));
    }
  }
  rx_size_ = size;
  rx_off_ = cannelloni::kHeaderBytes;
  rx_left_ = status.header.count;
  rx_stamp_ns_ = stamp_ns;
  return rx_left_ > 0;
}

bool CannelloniBus::NextFromDatagram(ReadResult* out) {
  while (rx_left_ > 0) {
    cannelloni::WireFrame w;
    rx_off_ = cannelloni::ReadValidatedFrame(rx_.data(), rx_off_, &w);
    --rx_left_;
    if (w.canfd) {
      ++cstats_.canfd_frames_dropped;
      continue;
    }
    if (w.raw_id & cannelloni::kErrFlag) {
      static constexpr uint8_t kNoData[8] = {};
      const bool has_data = (w.raw_id & cannelloni::kRtrFlag) == 0;
      out->status = ReadStatus::kBusError;
      out->error = DecodeErrorFrame(w.raw_id & cannelloni::kEffMask, has_data ? w.data : kNoData,
                                    has_data ? w.len : 0);
      out->error.timestamp_ns = rx_stamp_ns_;
      NoteErrorFrame(out->error);
      return true;
    }
    CanFrame f = cannelloni::ToCanFrame(w);
    if (!Accepts(f)) {
      ++cstats_.frames_filtered;
      continue;
    }
    f.timestamp_ns = rx_stamp_ns_;
    out->status = ReadStatus::kFrame;
    out->frame = f;
    ++stats_.frames_read;
    return true;
  }
  return false;
}

ReadResult CannelloniBus::Read(std::chrono::nanoseconds timeout) {
  ReadResult r;
  if (fd_ < 0) {
    r.status = ReadStatus::kIoError;
    r.error_number = EBADF;
    return r;
  }
  const int64_t deadline = NowNs() + timeout.count();
  for (;;) {
    if (NextFromDatagram(&r)) return r;
    if (ReceiveDatagram()) continue;
    if (io_errno_ != 0) {
      r.status = ReadStatus::kIoError;
      r.error_number = io_errno_;
      io_errno_ = 0;
      return r;
    }
    const int64_t left = deadline - NowNs();
    if (left <= 0) {
      r.status = ReadStatus::kTimeout;
      return r;
    }
    pollfd p{fd_, POLLIN, 0};
    timespec ts{static_cast<time_t>(left / 1000000000LL), static_cast<long>(left % 1000000000LL)};
    const int ready = ppoll(&p, 1, &ts, nullptr);
    if (ready < 0 && errno != EINTR) {
      r.status = ReadStatus::kIoError;
      r.error_number = errno;
      return r;
    }
    if (ready > 0 && (p.revents & POLLNVAL)) {
      r.status = ReadStatus::kIoError;
      r.error_number = EBADF;
      return r;
    }
    // POLLERR (a pending ICMP error) is cleared by the next recvmsg, which reports it.
  }
}

int64_t CannelloniBus::NowNs() const {
  return ClockNs(CLOCK_MONOTONIC);
}

std::string CannelloniBus::name() const {
  sockaddr_in local = local_;
  if (fd_ >= 0) local.sin_port = htons(bound_port());  // the real port when 0 was asked for
  return "cannelloni:" + Format(local) + "->" + Format(remote_);
}

uint16_t CannelloniBus::bound_port() const {
  if (fd_ < 0) return 0;
  sockaddr_in a{};
  socklen_t len = sizeof a;
  if (getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) < 0) return 0;
  return ntohs(a.sin_port);
}

}  // namespace hgv::can
