#include "hgv/realtime/latency_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace hgv::realtime {
namespace {

void PutLe(uint8_t* p, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}

uint64_t GetLe(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

bool WriteAll(int fd, const uint8_t* data, size_t n) {
  while (n > 0) {
    const ssize_t w = write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

}  // namespace

void EncodeLatencyRecord(const LatencyRecord& r, uint8_t out[kLatencyRecordBytes]) {
  PutLe(out, r.step, 4);
  out[4] = static_cast<uint8_t>(r.event);
  out[5] = r.source;
  PutLe(out + 6, 0, 2);
  PutLe(out + 8, static_cast<uint64_t>(r.t_ns), 8);
}

LatencyRecord DecodeLatencyRecord(const uint8_t in[kLatencyRecordBytes]) {
  LatencyRecord r;
  r.step = static_cast<uint32_t>(GetLe(in, 4));
  r.event = static_cast<LatencyEvent>(in[4]);
  r.source = in[5];
  r.t_ns = static_cast<int64_t>(GetLe(in + 8, 8));
  return r;
}

LatencyLogWriter::LatencyLogWriter(const std::string& path, uint8_t source, size_t buffer_records)
    : path_(path),
      source_(source),
      buffer_((buffer_records ? buffer_records : 1) * kLatencyRecordBytes) {
  fd_ = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("latency log '" + path + "': cannot create: " + std::strerror(errno));
  }
  uint8_t header[kLatencyLogHeaderBytes] = {};
  std::memcpy(header, kLatencyLogMagic, 8);
  PutLe(header + 8, 1, 2);
  PutLe(header + 10, kLatencyRecordBytes, 2);
  if (!WriteAll(fd_, header, sizeof header)) {
    const int err = errno;
    close(fd_);
    fd_ = -1;
    throw std::runtime_error("latency log '" + path +
                             "': cannot write header: " + std::strerror(err));
  }
}

LatencyLogWriter::~LatencyLogWriter() {
  Close();
}

void LatencyLogWriter::Mark(uint32_t step, LatencyEvent event, int64_t t_ns) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) {
    ++write_errors_;
    return;
  }
  EncodeLatencyRecord({step, event, source_, t_ns}, buffer_.data() + used_);
  used_ += kLatencyRecordBytes;
  ++written_;
  if (used_ == buffer_.size()) FlushLocked();
}

void LatencyLogWriter::FlushLocked() {
  if (used_ == 0 || fd_ < 0) return;
  if (!WriteAll(fd_, buffer_.data(), used_)) ++write_errors_;
  used_ = 0;
}

void LatencyLogWriter::Flush() {
  std::lock_guard<std::mutex> lock(mutex_);
  FlushLocked();
}

void LatencyLogWriter::Close() {
  std::lock_guard<std::mutex> lock(mutex_);
  FlushLocked();
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
}

std::vector<LatencyRecord> ReadLatencyLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("latency log '" + path + "': cannot open");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  const std::string where = "latency log '" + path + "': ";
  if (bytes.size() < kLatencyLogHeaderBytes) {
    throw std::runtime_error(where + "shorter than its " + std::to_string(kLatencyLogHeaderBytes) +
                             "-byte header");
  }
  if (std::memcmp(bytes.data(), kLatencyLogMagic, 8) != 0) {
    throw std::runtime_error(where + "bad magic (not an HGVLAT01 file)");
  }
  const uint64_t version = GetLe(bytes.data() + 8, 2);
  const uint64_t record_bytes = GetLe(bytes.data() + 10, 2);
  if (version != 1 || record_bytes != kLatencyRecordBytes) {
    throw std::runtime_error(where + "version " + std::to_string(version) + " with " +
                             std::to_string(record_bytes) +
                             "-byte records; this reader knows version 1, 16 bytes");
  }
  const size_t body = bytes.size() - kLatencyLogHeaderBytes;
  if (body % kLatencyRecordBytes != 0) {
    throw std::runtime_error(where + "ends in a partial record (" +
                             std::to_string(body % kLatencyRecordBytes) + " stray bytes)");
  }
  std::vector<LatencyRecord> records;
  records.reserve(body / kLatencyRecordBytes);
  for (size_t off = kLatencyLogHeaderBytes; off < bytes.size(); off += kLatencyRecordBytes) {
    const LatencyRecord r = DecodeLatencyRecord(bytes.data() + off);
    if (!EventFromIndex(static_cast<int>(r.event))) {
      throw std::runtime_error(where + "record " + std::to_string(records.size()) +
                               " has event id " + std::to_string(static_cast<int>(r.event)) +
                               ", outside 0.." + std::to_string(kLatencyEventCount - 1));
    }
    records.push_back(r);
  }
  return records;
}

}  // namespace hgv::realtime
