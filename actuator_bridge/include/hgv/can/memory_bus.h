#pragma once
// In-memory CAN bus for unit tests: endpoints attached to one hub see each other's frames (not
// their own), with receive filters, injectable write failures and error frames. With a
// ManualClock, a Read that finds nothing advances the clock by its timeout, so timeouts in the
// logic above are tested without sleeping; without one it uses steady_clock and waits.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hgv/can/can_bus.h"

namespace hgv::can {

class ManualClock {
 public:
  int64_t now_ns() const { return now_ns_; }
  void Advance(std::chrono::nanoseconds dt) { now_ns_ += dt.count(); }
  void Set(int64_t now_ns) { now_ns_ = now_ns; }

 private:
  int64_t now_ns_ = 1'000'000'000;
};

class MemoryBus;

class MemoryBusHub {
 public:
  explicit MemoryBusHub(ManualClock* clock = nullptr) : clock_(clock) {}
  // The endpoint must not outlive the hub.
  std::unique_ptr<MemoryBus> Attach(std::string name);
  // Delivers an error frame to every endpoint, as a controller would report a bus state.
  void InjectError(const BusErrorReport& report);
  // What every endpoint's QueryController reports (default kUnknown, as vcan).
  void SetControllerStatus(const ControllerStatus& status) { controller_ = status; }
  const ControllerStatus& controller_status() const { return controller_; }
  int64_t NowNs() const;

 private:
  friend class MemoryBus;
  void Deliver(const MemoryBus* sender, const CanFrame& frame);
  void Detach(MemoryBus* endpoint);
  ManualClock* clock_;
  ControllerStatus controller_;
  std::mutex mutex_;
  std::vector<MemoryBus*> endpoints_;
};

class MemoryBus final : public CanBus {
 public:
  ~MemoryBus() override;
  void Open() override { open_ = true; }
  void Close() override { open_ = false; }
  void SetFilters(const std::vector<CanFilter>& filters) override;
  WriteStatus Write(const CanFrame& frame) override;
  ReadResult Read(std::chrono::nanoseconds timeout) override;
  int64_t NowNs() const override { return hub_->NowNs(); }
  std::string name() const override { return "memory:" + name_; }
  ControllerStatus QueryController() override { return hub_->controller_status(); }

  // The next `count` writes fail with `status` (kWouldBlock emulates ENOBUFS).
  void FailNextWrites(int count, WriteStatus status = WriteStatus::kWouldBlock);
  size_t pending() const;

 private:
  friend class MemoryBusHub;
  MemoryBus(MemoryBusHub* hub, std::string name) : hub_(hub), name_(std::move(name)) {}
  bool Accepts(const CanFrame& frame) const;
  void Push(const ReadResult& r);

  MemoryBusHub* hub_;
  std::string name_;
  bool open_ = false;
  std::vector<CanFilter> filters_;
  int fail_writes_ = 0;
  WriteStatus fail_status_ = WriteStatus::kWouldBlock;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<ReadResult> queue_;
};

}  // namespace hgv::can
