#include "hgv/can/memory_bus.h"

#include <algorithm>

namespace hgv::can {

std::unique_ptr<MemoryBus> MemoryBusHub::Attach(std::string name) {
  std::unique_ptr<MemoryBus> bus(new MemoryBus(this, std::move(name)));
  std::lock_guard<std::mutex> lock(mutex_);
  endpoints_.push_back(bus.get());
  return bus;
}

int64_t MemoryBusHub::NowNs() const {
  if (clock_ != nullptr) return clock_->now_ns();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void MemoryBusHub::Deliver(const MemoryBus* sender, const CanFrame& frame) {
  ReadResult r;
  r.status = ReadStatus::kFrame;
  r.frame = frame;
  r.frame.timestamp_ns = NowNs();
  std::lock_guard<std::mutex> lock(mutex_);
  for (MemoryBus* e : endpoints_) {
    if (e != sender && e->open_ && e->Accepts(frame)) e->Push(r);
  }
}

void MemoryBusHub::InjectError(const BusErrorReport& report) {
  ReadResult r;
  r.status = ReadStatus::kBusError;
  r.error = report;
  r.error.timestamp_ns = NowNs();
  std::lock_guard<std::mutex> lock(mutex_);
  for (MemoryBus* e : endpoints_) {
    if (e->open_) e->Push(r);
  }
}

void MemoryBusHub::Detach(MemoryBus* endpoint) {
  std::lock_guard<std::mutex> lock(mutex_);
  endpoints_.erase(std::remove(endpoints_.begin(), endpoints_.end(), endpoint), endpoints_.end());
}

MemoryBus::~MemoryBus() {
  hub_->Detach(this);
}

void MemoryBus::SetFilters(const std::vector<CanFilter>& filters) {
  std::lock_guard<std::mutex> lock(mutex_);
  filters_ = filters;
}

bool MemoryBus::Accepts(const CanFrame& frame) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (filters_.empty()) return true;
  for (const CanFilter& f : filters_) {
    if (f.extended == frame.extended && (frame.id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

void MemoryBus::Push(const ReadResult& r) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(r);
  }
  ready_.notify_one();
}

void MemoryBus::FailNextWrites(int count, WriteStatus status) {
  fail_writes_ = count;
  fail_status_ = status;
}

size_t MemoryBus::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

WriteStatus MemoryBus::Write(const CanFrame& frame) {
  if (!open_) {
    ++stats_.write_errors;
    return WriteStatus::kError;
  }
  if (fail_writes_ > 0) {
    --fail_writes_;
    if (fail_status_ == WriteStatus::kWouldBlock) ++stats_.write_would_block;
    if (fail_status_ == WriteStatus::kError) ++stats_.write_errors;
    return fail_status_;
  }
  hub_->Deliver(this, frame);
  ++stats_.frames_written;
  return WriteStatus::kOk;
}

ReadResult MemoryBus::Read(std::chrono::nanoseconds timeout) {
  ReadResult r;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (queue_.empty()) {
      if (hub_->clock_ != nullptr) {
        hub_->clock_->Advance(timeout);
        return r;
      }
      ready_.wait_for(lock, timeout, [this] { return !queue_.empty(); });
      if (queue_.empty()) return r;
    }
    r = queue_.front();
    queue_.pop_front();
  }
  if (r.status == ReadStatus::kFrame) ++stats_.frames_read;
  if (r.status == ReadStatus::kBusError) NoteErrorFrame(r.error);
  return r;
}

}  // namespace hgv::can
