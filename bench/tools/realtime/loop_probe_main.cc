// hgv_rt_loop_probe: runs the periodic scheduler alone (optionally with busy work, or a cycle
// deliberately slowed every N cycles) and reports wake-up lateness, overruns and missed releases:
// what the host's scheduler gives a 1 kHz loop before any DDS or CAN is involved.

#include <iostream>
#include "hgv/cmdline/app.h"

#include "hgv/realtime/clock.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/periodic_scheduler.h"
#include "hgv/realtime/process_setup.h"

namespace {

struct LoopProbeOptions {
  double rate_hz = 1000.0;
  double seconds = 10.0;
  double grace_s = 0.2;
  double work_us = 0.0;
  uint64_t slow_every = 0;  // slow down every Nth cycle (0: never)
  double slow_us = 0.0;
  hgv::realtime::RealtimeOptions rt;
  std::string json_path;
};

class LoopProbe {
 public:
  explicit LoopProbe(LoopProbeOptions o) : o_(std::move(o)) {}

  void Run() {
    const hgv::realtime::RealtimeReport report = hgv::realtime::ApplyRealtimeOptions(o_.rt);
    std::cout << "real-time set-up: " << report.Summary() << "\n";
    hgv::realtime::MonotonicClock clock;
    const int64_t period_ns = static_cast<int64_t>(1e9 / o_.rate_hz);
    hgv::realtime::PeriodicScheduler s(clock, {period_ns, static_cast<int64_t>(o_.grace_s * 1e9)});
    const int64_t end_ns = clock.NowNs() + static_cast<int64_t>((o_.seconds + o_.grace_s) * 1e9);
    s.Start();
    for (;;) {
      const hgv::realtime::Cycle c = s.WaitNextCycle();
      if (c.wake_ns >= end_ns) break;
      int64_t work = static_cast<int64_t>(o_.work_us * 1e3);
      if (o_.slow_every > 0 && c.release_index % o_.slow_every == o_.slow_every - 1) {
        work += static_cast<int64_t>(o_.slow_us * 1e3);
      }
      if (work > 0) hgv::realtime::BusyFor(clock, work);
    }
    s.Finish();
    Report(report, s, period_ns);
  }

 private:
  void Report(const hgv::realtime::RealtimeReport& report,
              const hgv::realtime::PeriodicScheduler& s, int64_t period_ns) const {
    const hgv::realtime::SchedulerStats& st = s.stats();
    hgv::realtime::PrintSummaryHeader(std::cout);
    hgv::realtime::PrintSummaryRow(std::cout, "wake-up lateness", s.lateness());
    std::cout << "cycles " << st.releases << " at " << period_ns / 1000.0
              << " us: " << st.deadline_misses() << " deadline misses (" << st.overruns
              << " overruns, " << st.missed_releases << " missed releases), rate "
              << (st.releases ? 100.0 * static_cast<double>(st.deadline_misses()) /
                                    static_cast<double>(st.releases)
                              : 0.0)
              << " %; grace: " << st.grace_overruns << " overruns, " << st.grace_missed_releases
              << " missed\n";
    if (o_.json_path.empty()) return;
    nlohmann::json j;
    j["realtime_setup"] = report.Summary();
    j["period_us"] = period_ns / 1000.0;
    j["cycles"] = st.releases;
    j["deadline_misses"] = st.deadline_misses();
    j["overruns"] = st.overruns;
    j["missed_releases"] = st.missed_releases;
    j["grace"] = {{"overruns", st.grace_overruns}, {"missed_releases", st.grace_missed_releases}};
    j["wake_lateness_us"] = hgv::realtime::SummaryJsonUs(s.lateness());
    hgv::realtime::WriteJsonFile(o_.json_path, j);
  }

  LoopProbeOptions o_;
};

}  // namespace

int main(int argc, char** argv) {
  hgv::cmdline::App app{"Periodic-loop timing probe"};
  LoopProbeOptions o;
  app.AddOption("--rate", o.rate_hz, "loop rate [Hz]").Check(hgv::cmdline::Check::PositiveNumber());
  app.AddOption("--seconds", o.seconds, "run time [s]")
      .Check(hgv::cmdline::Check::PositiveNumber());
  app.AddOption("--grace", o.grace_s, "start-up grace period [s]")
      .Check(hgv::cmdline::Check::NonNegativeNumber());
  app.AddOption("--work-us", o.work_us, "busy work per cycle [us]");
  app.AddOption("--slow-every", o.slow_every, "slow down every Nth cycle (0: never)");
  app.AddOption("--slow-us", o.slow_us, "extra busy work of a slowed cycle [us]");
  app.AddOption("--fifo", o.rt.fifo_priority, "SCHED_FIFO priority (0: off)");
  app.AddOption("--cpu", o.rt.cpu_affinity, "CPU affinity");
  app.AddFlag("!--no-mlock", o.rt.lock_memory, "do not lock memory");
  app.AddOption("--json", o.json_path, "write the figures as JSON here");
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    LoopProbe(std::move(o)).Run();
  } catch (const std::exception& e) {
    std::cerr << "hgv_rt_loop_probe: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
