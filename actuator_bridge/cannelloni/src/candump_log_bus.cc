#include "hgv/can/candump_log_bus.h"

#include <time.h>

#include <cerrno>
#include <cstring>

namespace hgv::can {
namespace {

constexpr uint32_t kEffFlag = 0x80000000u;
constexpr uint32_t kRtrFlag = 0x40000000u;
constexpr uint32_t kErrFlag = 0x20000000u;
constexpr char kHex[] = "0123456789ABCDEF";

}  // namespace

size_t FormatCandumpLine(int64_t realtime_ns, const char* interface, uint32_t raw_id, bool extended,
                         bool rtr, uint8_t dlc, const uint8_t* data, char* out) {
  if (realtime_ns < 0) realtime_ns = 0;
  int n = std::snprintf(out, kCandumpLineMax, "(%010lld.%06lld) %.16s ",
                        static_cast<long long>(realtime_ns / 1000000000LL),
                        static_cast<long long>((realtime_ns % 1000000000LL) / 1000), interface);
  if (n < 0) return 0;
  size_t len = static_cast<size_t>(n);
  // candump prints the id without its flags, 8 digits for extended frames and 3 for standard
  // ones; an error frame keeps CAN_ERR_FLAG (20000040#...).
  const bool wide = extended || (raw_id & kErrFlag);
  const uint32_t shown = (raw_id & kErrFlag) ? (raw_id & (kErrFlag | 0x1FFFFFFFu))
                         : extended          ? (raw_id & 0x1FFFFFFFu)
                                             : (raw_id & 0x7FFu);
  for (int shift = wide ? 28 : 8; shift >= 0; shift -= 4) out[len++] = kHex[(shown >> shift) & 0xF];
  out[len++] = '#';
  if (dlc > 8) dlc = 8;
  if (rtr) {
    out[len++] = 'R';
    if (dlc > 0) out[len++] = kHex[dlc];
  } else {
    for (uint8_t i = 0; i < dlc; ++i) {
      out[len++] = kHex[data[i] >> 4];
      out[len++] = kHex[data[i] & 0xF];
    }
  }
  out[len++] = '\n';
  out[len] = '\0';
  return len;
}

CandumpLogBus::CandumpLogBus(std::unique_ptr<CanBus> inner, std::string log_path,
                             std::string interface)
    : inner_(std::move(inner)), path_(std::move(log_path)), interface_(std::move(interface)) {
  if (!inner_) throw CanBusError("candump log '" + path_ + "': no bus to wrap");
  if (interface_.empty() || interface_.size() > 16 ||
      interface_.find_first_of(" \t\n()#") != std::string::npos) {
    throw CanBusError("candump log '" + path_ + "': interface label '" + interface_ +
                      "' must be 1..16 characters without blanks, '(', ')' or '#'");
  }
}

CandumpLogBus::~CandumpLogBus() {
  Close();
}

void CandumpLogBus::Open() {
  inner_->Open();
  if (file_) std::fclose(file_);
  file_ = std::fopen(path_.c_str(), "w");
  if (!file_) {
    throw CanBusError("candump log '" + path_ + "': cannot create: " + std::strerror(errno));
  }
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  realtime_minus_monotonic_ns_ = ClockNs(CLOCK_REALTIME) - ClockNs(CLOCK_MONOTONIC);
}

void CandumpLogBus::Close() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  inner_->Close();
}

void CandumpLogBus::Log(int64_t monotonic_ns, uint32_t raw_id, bool extended, bool rtr, uint8_t dlc,
                        const uint8_t* data) {
  if (!file_) return;
  char line[kCandumpLineMax];
  const size_t n = FormatCandumpLine(monotonic_ns + realtime_minus_monotonic_ns_,
                                     interface_.c_str(), raw_id, extended, rtr, dlc, data, line);
  std::fwrite(line, 1, n, file_);
  ++lines_;
}

WriteStatus CandumpLogBus::Write(const CanFrame& frame) {
  const WriteStatus s = inner_->Write(frame);
  if (s == WriteStatus::kOk) {
    const uint32_t raw = frame.id | (frame.extended ? kEffFlag : 0) | (frame.rtr ? kRtrFlag : 0);
    Log(inner_->NowNs(), raw, frame.extended, frame.rtr, frame.dlc, frame.data.data());
  }
  stats_ = inner_->stats();
  return s;
}

ReadResult CandumpLogBus::Read(std::chrono::nanoseconds timeout) {
  const ReadResult r = inner_->Read(timeout);
  if (r.status == ReadStatus::kFrame) {
    const CanFrame& f = r.frame;
    const uint32_t raw = f.id | (f.extended ? kEffFlag : 0) | (f.rtr ? kRtrFlag : 0);
    Log(f.timestamp_ns ? f.timestamp_ns : inner_->NowNs(), raw, f.extended, f.rtr, f.dlc,
        f.data.data());
  } else if (r.status == ReadStatus::kBusError) {
    Log(r.error.timestamp_ns ? r.error.timestamp_ns : inner_->NowNs(),
        kErrFlag | r.error.error_class, true, false, 8, r.error.data.data());
  }
  stats_ = inner_->stats();
  return r;
}

}  // namespace hgv::can
