#include "hgv/realtime/process_setup.h"

#include <alloca.h>
#include <pthread.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hgv::realtime {
namespace {

// VmLck of /proc/self/status: what the kernel has locked for this process; -1 if unreadable.
long LockedKilobytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

std::string Why(int err) {
  std::string s = std::strerror(err);
  if (err == EPERM) s += " (needs CAP_SYS_NICE / CAP_IPC_LOCK or a higher rlimit)";
  if (err == ENOMEM) s += " (RLIMIT_MEMLOCK too small)";
  return s;
}

std::string CpuList(const std::vector<int>& cpus) {
  std::string s = "{";
  for (size_t i = 0; i < cpus.size(); ++i) s += (i ? "," : "") + std::to_string(cpus[i]);
  return s + "}";
}

void PrefaultStack(size_t bytes) {
  if (bytes == 0) return;
  // volatile so the touches are not optimised away; the array lives on this frame only.
  volatile unsigned char* probe = static_cast<volatile unsigned char*>(alloca(bytes));
  for (size_t i = 0; i < bytes; i += 4096) probe[i] = 0;
}

}  // namespace

void ValidateRealtimeOptions(const RealtimeOptions& options) {
  if (options.fifo_priority != 0 && (options.fifo_priority < sched_get_priority_min(SCHED_FIFO) ||
                                     options.fifo_priority > sched_get_priority_max(SCHED_FIFO))) {
    throw std::invalid_argument(
        "realtime.fifo_priority = " + std::to_string(options.fifo_priority) +
        ": must be 0 (off) or 1..99");
  }
  for (int cpu : options.cpu_affinity) {
    if (cpu < 0 || cpu >= CPU_SETSIZE) {
      throw std::invalid_argument("realtime.cpu_affinity contains " + std::to_string(cpu) +
                                  ": must be in 0.." + std::to_string(CPU_SETSIZE - 1));
    }
  }
  if (options.timer_slack_ns < -1) {
    throw std::invalid_argument("realtime.timer_slack_ns = " +
                                std::to_string(options.timer_slack_ns) +
                                ": must be -1 (kernel default) or >= 0");
  }
  if (options.prefault_stack_bytes > 8u * 1024u * 1024u) {
    throw std::invalid_argument(
        "realtime.prefault_stack_bytes = " + std::to_string(options.prefault_stack_bytes) +
        ": more than the 8 MiB default stack");
  }
}

RealtimeReport ApplyRealtimeOptions(const RealtimeOptions& options) {
  ValidateRealtimeOptions(options);
  RealtimeReport r;
  if (options.lock_memory) {
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
      r.warnings.push_back("mlockall refused: " + Why(errno));
    } else if (LockedKilobytes() == 0) {
      // AddressSanitizer's mlockall returns 0 and locks nothing: believe the kernel, not the call.
      r.warnings.push_back("mlockall refused: it returned 0 but the kernel shows no locked page "
                           "(VmLck 0 kB; a sanitizer build?)");
    } else {
      r.memory_locked = true;
    }
  }
  PrefaultStack(options.prefault_stack_bytes);
  if (options.timer_slack_ns >= 0) {
    if (prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(options.timer_slack_ns), 0, 0, 0) ==
        0) {
      r.timer_slack_applied = true;
    } else {
      r.warnings.push_back("timer slack " + std::to_string(options.timer_slack_ns) +
                           " ns refused: " + Why(errno));
    }
  }
  if (!options.cpu_affinity.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu : options.cpu_affinity) CPU_SET(cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (err == 0) {
      r.affinity_applied = true;
      r.cpus = options.cpu_affinity;
    } else {
      r.warnings.push_back("CPU affinity " + CpuList(options.cpu_affinity) +
                           " refused: " + Why(err));
    }
  }
  if (options.fifo_priority != 0) {
    sched_param param{};
    param.sched_priority = options.fifo_priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
    if (err == 0) {
      r.fifo_applied = true;
      r.fifo_priority = options.fifo_priority;
    } else {
      r.warnings.push_back("SCHED_FIFO priority " + std::to_string(options.fifo_priority) +
                           " refused: " + Why(err));
    }
  }
  return r;
}

std::string RealtimeReport::Summary() const {
  std::string s = memory_locked ? "memory locked" : "memory not locked";
  s += fifo_applied ? ", SCHED_FIFO " + std::to_string(fifo_priority) : ", default scheduler";
  s += affinity_applied ? ", CPUs " + CpuList(cpus) : ", any CPU";
  if (timer_slack_applied) s += ", timer slack minimal";
  for (const std::string& w : warnings) s += "; warning: " + w;
  return s;
}

}  // namespace hgv::realtime
