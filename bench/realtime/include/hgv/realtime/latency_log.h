#pragma once
// Per-sample latency log: a 16-byte header, then fixed 16-byte little-endian records
//   u32 step | u8 event (LatencyEvent) | u8 source | u16 reserved (0) | i64 t_ns (CLOCK_MONOTONIC)
// Each process writes its own file; the report merges them (same host, same clock).
// Header: "HGVLAT01" | u16 version = 1 | u16 record_bytes = 16 | u32 reserved.
// Mark() is thread-safe, O(1) and allocation-free: records go to a buffer allocated once and
// reach the file with one write() per full buffer (and at Flush/Close).
// scripts/latency_log.py decodes the same format.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "hgv/realtime/latency_events.h"

namespace hgv::realtime {

inline constexpr char kLatencyLogMagic[8] = {'H', 'G', 'V', 'L', 'A', 'T', '0', '1'};
inline constexpr size_t kLatencyLogHeaderBytes = 16;
inline constexpr size_t kLatencyRecordBytes = 16;

struct LatencyRecord {
  uint32_t step = 0;
  LatencyEvent event = LatencyEvent::kPlantCycleRelease;
  uint8_t source = 0;  // which process wrote it (free numbering, e.g. 0 plant, 1 controller ...)
  int64_t t_ns = 0;
};

void EncodeLatencyRecord(const LatencyRecord& r, uint8_t out[kLatencyRecordBytes]);
LatencyRecord DecodeLatencyRecord(const uint8_t in[kLatencyRecordBytes]);

class LatencyLogWriter {
 public:
  // Creates (truncates) the file; throws std::runtime_error naming the path on failure.
  LatencyLogWriter(const std::string& path, uint8_t source, size_t buffer_records = 4096);
  ~LatencyLogWriter();
  LatencyLogWriter(const LatencyLogWriter&) = delete;
  LatencyLogWriter& operator=(const LatencyLogWriter&) = delete;

  void Mark(uint32_t step, LatencyEvent event, int64_t t_ns);
  void Flush();
  void Close();
  uint64_t records_written() const { return written_; }
  // write() failures after open are counted, not thrown, so the loop keeps running.
  uint64_t write_errors() const { return write_errors_; }
  const std::string& path() const { return path_; }

 private:
  void FlushLocked();
  std::string path_;
  uint8_t source_;
  int fd_ = -1;
  std::vector<uint8_t> buffer_;
  size_t used_ = 0;
  uint64_t written_ = 0;
  uint64_t write_errors_ = 0;
  std::mutex mutex_;
};

// Reads a whole log. Throws std::runtime_error naming the file and what is wrong (missing,
// bad magic, unknown version, a trailing partial record, an event id out of range at record n).
std::vector<LatencyRecord> ReadLatencyLog(const std::string& path);

}  // namespace hgv::realtime
