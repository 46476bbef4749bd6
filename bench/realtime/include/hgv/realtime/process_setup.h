#pragma once
// Process set-up for real-time mode: lock memory, SCHED_FIFO priority, CPU affinity. What the
// host does not permit (no CAP_SYS_NICE, RLIMIT_MEMLOCK too small, CPU absent) is a warning in
// the returned report, never a failure: the run goes on and records what it actually got.
// Values that can never be right (priority outside 1..99, negative CPU) are config errors.

#include <cstddef>
#include <string>
#include <vector>

namespace hgv::realtime {

struct RealtimeOptions {
  bool lock_memory = true;        // mlockall(MCL_CURRENT | MCL_FUTURE)
  int fifo_priority = 0;          // 0: keep the default scheduler; 1..99: SCHED_FIFO
  std::vector<int> cpu_affinity;  // empty: any CPU
  // prctl(PR_SET_TIMERSLACK): the kernel may delay a normal thread's timer by up to this much
  // (default 50 us) to batch wake-ups; 1 ns asks for none. -1 keeps the default.
  long timer_slack_ns = 1;
  // Touch this much stack once so the loop's first deep call does not page-fault.
  size_t prefault_stack_bytes = 64 * 1024;
};

struct RealtimeReport {
  bool memory_locked = false;
  bool fifo_applied = false;
  bool affinity_applied = false;
  bool timer_slack_applied = false;
  int fifo_priority = 0;  // as applied
  std::vector<int> cpus;  // as applied
  std::vector<std::string> warnings;
  // One line: "memory locked, SCHED_FIFO 80, CPUs {1}" or what was refused and why.
  std::string Summary() const;
};

// Throws std::invalid_argument naming the bad field. Applies to the calling thread (scheduler,
// affinity) and the whole process (memory lock).
RealtimeReport ApplyRealtimeOptions(const RealtimeOptions& options);

// Checks options without applying them (config validation before anything starts).
void ValidateRealtimeOptions(const RealtimeOptions& options);

}  // namespace hgv::realtime
