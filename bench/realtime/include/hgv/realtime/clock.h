#pragma once
// The clock a periodic loop reads and sleeps on. Injected so that the scheduler's counting of
// overruns and missed releases is tested with a fake clock, deterministically and without sleeping.

#include <cstdint>

namespace hgv::realtime {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual int64_t NowNs() const = 0;
  // Returns once NowNs() >= deadline_ns (at once if it already is).
  virtual void SleepUntilNs(int64_t deadline_ns) = 0;
};

// CLOCK_MONOTONIC; sleeps with clock_nanosleep(TIMER_ABSTIME), so a signal or a late wake-up never
// shifts the next deadline.
class MonotonicClock final : public Clock {
 public:
  int64_t NowNs() const override;
  void SleepUntilNs(int64_t deadline_ns) override;
};

// Time moves only when told: Advance() stands for work, SleepUntilNs() jumps to the deadline.
class FakeClock final : public Clock {
 public:
  explicit FakeClock(int64_t start_ns = 0) : now_ns_(start_ns) {}
  int64_t NowNs() const override { return now_ns_; }
  void SleepUntilNs(int64_t deadline_ns) override {
    ++sleeps_;
    if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
  }
  void Advance(int64_t dt_ns) { now_ns_ += dt_ns; }
  int sleeps() const { return sleeps_; }

 private:
  int64_t now_ns_;
  int sleeps_ = 0;
};

// CLOCK_MONOTONIC now, in ns: the one time base of every latency timestamp on a host.
int64_t MonotonicNowNs();

// Busy for ns on `clock` (one that moves by itself, not a FakeClock), not asleep: the stand-in
// for a computation of that length.
void BusyFor(const Clock& clock, int64_t ns);

}  // namespace hgv::realtime
