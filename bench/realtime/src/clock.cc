#include "hgv/realtime/clock.h"

#include <time.h>

#include <cerrno>

namespace hgv::realtime {

int64_t MonotonicNowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

void BusyFor(const Clock& clock, int64_t ns) {
  const int64_t end = clock.NowNs() + ns;
  while (clock.NowNs() < end) {
  }
}

int64_t MonotonicClock::NowNs() const {
  return MonotonicNowNs();
}

void MonotonicClock::SleepUntilNs(int64_t deadline_ns) {
  if (deadline_ns <= 0) return;
  timespec ts{static_cast<time_t>(deadline_ns / 1000000000LL),
              static_cast<long>(deadline_ns % 1000000000LL)};
  // An absolute deadline survives EINTR unchanged: just sleep again.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace hgv::realtime
