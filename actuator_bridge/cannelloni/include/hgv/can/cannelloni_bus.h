#pragma once
// CAN over UDP in the cannelloni wire format (see cannelloni_codec.h): the CAN backend for hosts
// without SocketCAN, and the way to reach a real bus through a cannelloni gateway
// (`cannelloni -I can0 -R <this host> -r <local_port> -l <remote_port> -t 100`: -t is the
// gateway's batching timeout in us, and its default of 100000 us would dominate every latency
// figure). Unlike cannelloni, which checks only the peer's address, the source port is checked
// too, so that several buses on one host cannot take each other's datagrams.
//
// One UDP socket, bound to local_address:local_port, sending to remote_address:remote_port.
// Non-blocking: Write never waits (a full socket buffer is kWouldBlock); Read waits in poll()
// at most its timeout. With max_frames_per_datagram > 1 written frames are batched until the
// datagram is full or Flush() (or Close) is called; then Write's kOk means "queued", and a send
// that fails drops the whole batch and counts its frames (write_would_block / write_errors).
// With 1 (default) each Write sends at once and returns the send's outcome.
// Datagrams from another source than the remote, and malformed ones, are counted and dropped
// with the reason kept in last_reject(); nothing the network sends can crash or hang the reader.
// Write/Read/Flush allocate nothing (buffers are sized at Open). As with SocketCanBus, one thread
// may read while another writes (their state is disjoint); SetRemote/SetFilters are for set-up.

#include <netinet/in.h>

#include <cstdint>
#include <string>
#include <vector>

#include "hgv/can/can_bus.h"
#include "hgv/can/cannelloni_codec.h"

namespace hgv::can {

struct CannelloniOptions {
  std::string local_address = "0.0.0.0";  // numeric IPv4
  uint16_t local_port = 20000;
  std::string remote_address = "127.0.0.1";
  uint16_t remote_port = 20001;
  size_t max_frames_per_datagram = 1;  // 1: no batching
  size_t max_datagram_bytes = cannelloni::kDefaultMaxDatagramBytes;
  bool accept_any_source = false;  // true: take datagrams from anyone (and reply to the remote)
  int receive_buffer_bytes = 0;    // SO_RCVBUF; 0 keeps the kernel default
};

struct CannelloniStats {
  uint64_t datagrams_sent = 0;
  uint64_t datagrams_received = 0;
  uint64_t datagrams_malformed = 0;
  uint64_t datagrams_foreign = 0;  // from an address other than the remote
  uint64_t canfd_frames_dropped = 0;
  uint64_t frames_filtered = 0;  // did not pass SetFilters
  uint64_t sequence_breaks = 0;  // a datagram whose sequence number did not follow (loss, reorder)
  uint64_t malformed_by_reason[8] = {};  // indexed by cannelloni::DecodeError
};

class CannelloniBus final : public CanBus {
 public:
  // Throws std::invalid_argument naming the option if an address is not numeric IPv4, a port
  // is 0, or the batching limits cannot hold one frame.
  explicit CannelloniBus(CannelloniOptions options);
  ~CannelloniBus() override;
  CannelloniBus(const CannelloniBus&) = delete;
  CannelloniBus& operator=(const CannelloniBus&) = delete;

  void Open() override;  // throws CanBusError naming the address on socket/bind failure
  void Close() override;
  void SetFilters(const std::vector<CanFilter>& filters) override;
  WriteStatus Write(const CanFrame& frame) override;
  // Frames carry the kernel's receive timestamp of their datagram (SO_TIMESTAMPNS, moved onto
  // CLOCK_MONOTONIC). An error frame (CAN_ERR_FLAG) from a gateway arrives as kBusError.
  ReadResult Read(std::chrono::nanoseconds timeout) override;
  int64_t NowNs() const override;
  std::string name() const override;

  // Points the bus at another peer (e.g. one bound to an ephemeral port); throws like the
  // constructor. The receive sequence check restarts.
  void SetRemote(const std::string& address, uint16_t port);
  // Sends the batched frames now. kOk also when nothing was pending.
  WriteStatus Flush();
  size_t pending_frames() const { return pending_count_; }
  const CannelloniStats& cannelloni_stats() const { return cstats_; }
  std::vector<DropCounter> DropCounters() const override {
    return {{"cannelloni_malformed", cstats_.datagrams_malformed},
            {"cannelloni_foreign", cstats_.datagrams_foreign},
            {"cannelloni_canfd_dropped", cstats_.canfd_frames_dropped},
            {"cannelloni_sequence_breaks", cstats_.sequence_breaks}};
  }
  // Why the last datagram was rejected ("" if none was).
  const std::string& last_reject() const { return last_reject_; }
  uint16_t bound_port() const;  // the local port actually bound (useful with local_port 0)
  int fd() const { return fd_; }

 private:
  bool ReceiveDatagram();  // one non-blocking recvmsg; true if it holds frames to hand out
  bool NextFromDatagram(ReadResult* out);
  bool Accepts(const CanFrame& frame) const;
  void Reject(cannelloni::DecodeError reason, const std::string& detail);

  CannelloniOptions options_;
  sockaddr_in local_{};
  sockaddr_in remote_{};
  int fd_ = -1;
  std::vector<CanFilter> filters_;
  // Transmit: header room + frames.
  std::vector<uint8_t> tx_;
  size_t tx_used_ = 0;
  size_t pending_count_ = 0;
  uint8_t tx_sequence_ = 0;
  // Receive: the last valid datagram, its frames handed out one per Read.
  std::vector<uint8_t> rx_;
  size_t rx_size_ = 0;
  size_t rx_off_ = 0;
  uint16_t rx_left_ = 0;
  int64_t rx_stamp_ns_ = 0;
  int io_errno_ = 0;
  bool have_rx_sequence_ = false;
  uint8_t last_rx_sequence_ = 0;
  CannelloniStats cstats_;
  std::string last_reject_;
};

}  // namespace hgv::can
