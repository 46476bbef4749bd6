// Real-time set-up reports what it got, and the kernel agrees with the report; refusals are
// warnings, impossible values are errors naming the field.

#include "hgv/realtime/process_setup.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace hgv::realtime {
namespace process_setup_test {

std::string InvalidArgumentOf(const RealtimeOptions& o) {
  try {
    ValidateRealtimeOptions(o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ProcessSetup, ImpossibleValuesNameTheField) {
  RealtimeOptions o;
  o.fifo_priority = 120;
  EXPECT_NE(InvalidArgumentOf(o).find("fifo_priority = 120"), std::string::npos);
  o.fifo_priority = -1;
  EXPECT_NE(InvalidArgumentOf(o).find("fifo_priority"), std::string::npos);
  o = RealtimeOptions{};
  o.cpu_affinity = {0, -3};
  EXPECT_NE(InvalidArgumentOf(o).find("cpu_affinity contains -3"), std::string::npos);
  o = RealtimeOptions{};
  EXPECT_EQ(InvalidArgumentOf(o), "");
}

TEST(ProcessSetup, SchedulerAndAffinityMatchTheReport) {
  // Runs in its own thread so the test process keeps its normal scheduling.
  std::thread t([] {
    RealtimeOptions o;
    o.lock_memory = false;
    o.fifo_priority = 10;
    o.cpu_affinity = {0};
    const RealtimeReport r = ApplyRealtimeOptions(o);
    int policy = -1;
    sched_param param{};
    pthread_getschedparam(pthread_self(), &policy, &param);
    if (r.fifo_applied) {
      EXPECT_EQ(policy, SCHED_FIFO);
      EXPECT_EQ(param.sched_priority, 10);
    } else {
      EXPECT_NE(policy, SCHED_FIFO);
      EXPECT_NE(r.Summary().find("SCHED_FIFO priority 10 refused"), std::string::npos);
    }
    cpu_set_t set;
    CPU_ZERO(&set);
    pthread_getaffinity_np(pthread_self(), sizeof set, &set);
    if (r.affinity_applied) {
      EXPECT_EQ(CPU_COUNT(&set), 1);
      EXPECT_TRUE(CPU_ISSET(0, &set));
    } else {
      EXPECT_FALSE(r.warnings.empty());
    }
  });
  t.join();
}

TEST(ProcessSetup, TimerSlackIsWhatTheKernelReports) {
  std::thread t([] {
    RealtimeOptions o;
    o.lock_memory = false;
    o.timer_slack_ns = 1;
    const RealtimeReport r = ApplyRealtimeOptions(o);
    ASSERT_TRUE(r.timer_slack_applied);  // unprivileged: any thread may lower its own slack
    EXPECT_EQ(prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0), 1);
  });
  t.join();
  RealtimeOptions bad;
  bad.timer_slack_ns = -2;
  EXPECT_NE(InvalidArgumentOf(bad).find("timer_slack_ns = -2"), std::string::npos);
}

TEST(ProcessSetup, MemoryLockIsReportedAsTheKernelSeesIt) {
  RealtimeOptions o;
  o.lock_memory = true;
  const RealtimeReport r = ApplyRealtimeOptions(o);
  // VmLck in /proc/self/status is > 0 kB exactly when pages are locked.
  std::ifstream status("/proc/self/status");
  std::string line;
  long locked_kb = -1;
  while (std::getline(status, line)) {
    if (line.rfind("VmLck:", 0) == 0) locked_kb = std::stol(line.substr(6));
  }
  ASSERT_GE(locked_kb, 0);
  if (r.memory_locked) {
    EXPECT_GT(locked_kb, 0);
    munlockall();
  } else {
    EXPECT_EQ(locked_kb, 0);
    EXPECT_NE(r.Summary().find("mlockall refused"), std::string::npos);
  }
}

}  // namespace process_setup_test
}  // namespace hgv::realtime
