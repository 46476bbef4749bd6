#pragma once
// Records a bus's traffic as a `candump -L` log (replayable with canplayer, readable by
// python-can and the DBC tools), for backends that candump cannot watch, such as cannelloni
// over UDP. Wraps another CanBus: frames written (when the write succeeded) and frames and
// error frames read are logged, each with its time on CLOCK_REALTIME as candump stamps it
// (received frames: their receive timestamp, moved from the monotonic clock).
// Line format: "(1700000000.123456) can0 123#DEADBEEF", extended ids with 8 hex digits,
// remote frames "123#R" plus the DLC digit when it is not 0, error frames with CAN_ERR_FLAG set.
// Logging allocates nothing after Open (a fixed line buffer, stdio's block buffer).

#include <cstdio>
#include <memory>
#include <string>

#include "hgv/can/can_bus.h"

namespace hgv::can {

// Formats one log line (with '\n') into `out` (room for kCandumpLineMax); returns its length.
inline constexpr size_t kCandumpLineMax = 96;
size_t FormatCandumpLine(int64_t realtime_ns, const char* interface, uint32_t raw_id, bool extended,
                         bool rtr, uint8_t dlc, const uint8_t* data, char* out);

class CandumpLogBus final : public CanBus {
 public:
  // `interface` is the name written in each line (what canplayer will map, e.g. "can0").
  CandumpLogBus(std::unique_ptr<CanBus> inner, std::string log_path, std::string interface);
  ~CandumpLogBus() override;

  // Opens the inner bus and creates the log; throws CanBusError naming the path.
  void Open() override;
  void Close() override;  // flushes and closes the log
  void SetFilters(const std::vector<CanFilter>& filters) override { inner_->SetFilters(filters); }
  WriteStatus Write(const CanFrame& frame) override;
  ReadResult Read(std::chrono::nanoseconds timeout) override;
  int64_t NowNs() const override { return inner_->NowNs(); }
  ControllerStatus QueryController() override { return inner_->QueryController(); }
  std::vector<DropCounter> DropCounters() const override { return inner_->DropCounters(); }
  std::string name() const override { return inner_->name() + " (candump log " + path_ + ")"; }
  CanBus& inner() { return *inner_; }
  uint64_t lines_written() const { return lines_; }

 private:
  void Log(int64_t monotonic_ns, uint32_t raw_id, bool extended, bool rtr, uint8_t dlc,
           const uint8_t* data);
  std::unique_ptr<CanBus> inner_;
  std::string path_;
  std::string interface_;
  std::FILE* file_ = nullptr;
  int64_t realtime_minus_monotonic_ns_ = 0;
  uint64_t lines_ = 0;
};

}  // namespace hgv::can
