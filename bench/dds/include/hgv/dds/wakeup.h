#pragma once
// What a node's loop sleeps on: every reader and status listener of the node notifies it, so one
// wait covers "a sample arrived, a match changed or a QoS problem appeared". No polling sleeps.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace hgv::dds {

class Wakeup {
 public:
  void Notify() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++generation_;
    }
    cv_.notify_all();
  }
  // Waits until `ready()` holds or `timeout` passes; `ready` is checked first and after every
  // notification. Returns ready().
  template <typename Predicate>
  bool WaitFor(std::chrono::nanoseconds timeout, Predicate ready) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      const std::uint64_t seen = generation_;
      lock.unlock();
      if (ready()) return true;
      lock.lock();
      if (!cv_.wait_until(lock, deadline, [&] { return generation_ != seen; })) {
        lock.unlock();
        return ready();
      }
    }
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t generation_ = 0;
};

}  // namespace hgv::dds
