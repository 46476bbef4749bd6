#pragma once
// A CanBus decorator that calls a hook with each frame just before it goes to the inner bus:
// where a latency log marks "frame sent". Marked after the write instead, a receiver on the same
// host could stamp the frame earlier than its sender (loopback UDP and vcan deliver inside the
// send call). The hook must not block; it runs on the writing thread.

#include <functional>
#include <memory>

#include "hgv/can/can_bus.h"

namespace hgv::can {

class WriteHookBus final : public CanBus {
 public:
  using Hook = std::function<void(const CanFrame&)>;
  WriteHookBus(std::unique_ptr<CanBus> inner, Hook before_write)
      : inner_(std::move(inner)), hook_(std::move(before_write)) {}
  void Open() override { inner_->Open(); }
  void Close() override { inner_->Close(); }
  void SetFilters(const std::vector<CanFilter>& filters) override { inner_->SetFilters(filters); }
  WriteStatus Write(const CanFrame& frame) override {
    if (hook_) hook_(frame);
    return inner_->Write(frame);
  }
  ReadResult Read(std::chrono::nanoseconds timeout) override { return inner_->Read(timeout); }
  int64_t NowNs() const override { return inner_->NowNs(); }
  ControllerStatus QueryController() override { return inner_->QueryController(); }
  std::vector<DropCounter> DropCounters() const override { return inner_->DropCounters(); }
  std::string name() const override { return inner_->name(); }
  CanBus& inner() { return *inner_; }

 private:
  std::unique_ptr<CanBus> inner_;
  Hook hook_;
};

}  // namespace hgv::can
