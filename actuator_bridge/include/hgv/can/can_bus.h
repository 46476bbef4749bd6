#pragma once
// The CAN bus as the bridge and the servo emulator see it. Writes never block: a full transmit
// queue (ENOBUFS/EAGAIN) is reported as kWouldBlock and the caller decides what to retry. Reads
// wait at most the given timeout. Error frames arrive as ReadStatus::kBusError.

#include <time.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hgv/can/can_frame.h"

namespace hgv::can {

// clock_gettime(id) in ns: the clocks every backend stamps frames with (CLOCK_MONOTONIC for
// NowNs, CLOCK_REALTIME where the kernel or a log speaks wall time).
int64_t ClockNs(clockid_t id);

class CanBusError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Receive filter as SocketCAN applies it: accept if (frame.id & mask) == (id & mask).
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0x7FF;
  bool extended = false;
};

enum class WriteStatus { kOk, kWouldBlock, kError };
enum class ReadStatus { kFrame, kBusError, kTimeout, kIoError };

struct ReadResult {
  ReadStatus status = ReadStatus::kTimeout;
  CanFrame frame;        // kFrame
  BusErrorReport error;  // kBusError
  int error_number = 0;  // kIoError: errno
};

struct BusStats {
  uint64_t frames_written = 0;
  uint64_t write_would_block = 0;  // ENOBUFS / EAGAIN: queue full, frame not sent
  uint64_t write_errors = 0;
  uint64_t frames_read = 0;
  uint64_t error_frames = 0;
  uint64_t bus_off_events = 0;
  bool bus_off = false;  // set by a bus-off error frame, cleared by a restart report
};

// The CAN controller's own state, as the interface reports it (SocketCAN: netlink
// IFLA_CAN_STATE and the error counters), not as an error frame claims it: any node (or a
// cansend on vcan) can put an error frame on the bus.
enum class ControllerState {
  kUnknown,
  kErrorActive,
  kErrorWarning,
  kErrorPassive,
  kBusOff,
  kStopped
};
const char* ControllerStateName(ControllerState state);
struct ControllerStatus {
  ControllerState state =
      ControllerState::kUnknown;  // kUnknown: the interface has none (vcan, UDP)
  int tx_errors = -1;             // transmit / receive error counters; -1 where not reported
  int rx_errors = -1;
};

// What a backend drops before anything above sees it (cannelloni: malformed and foreign
// datagrams, CAN FD frames), by name, for the programs' reports.
struct DropCounter {
  const char* name;
  uint64_t count;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // Opens and configures the interface. Throws CanBusError that names the interface.
  virtual void Open() = 0;
  virtual void Close() = 0;
  // Replaces the receive filters; an empty list receives every frame.
  virtual void SetFilters(const std::vector<CanFilter>& filters) = 0;
  virtual WriteStatus Write(const CanFrame& frame) = 0;
  // Returns the next frame or error report, or kTimeout after at most `timeout` (0: just poll).
  virtual ReadResult Read(std::chrono::nanoseconds timeout) = 0;
  // The clock of the frames' timestamps (monotonic ns).
  virtual int64_t NowNs() const = 0;
  virtual std::string name() const = 0;
  const BusStats& stats() const { return stats_; }
  // Asks the interface for its controller state; may make a system call (not per frame).
  virtual ControllerStatus QueryController() { return {}; }
  virtual std::vector<DropCounter> DropCounters() const { return {}; }

 protected:
  void NoteErrorFrame(const BusErrorReport& report);
  BusStats stats_;
};

// Decodes an error frame's identifier and data (linux/can/error.h layout).
BusErrorReport DecodeErrorFrame(uint32_t can_id_without_flags, const uint8_t* data, uint8_t dlc);

}  // namespace hgv::can
