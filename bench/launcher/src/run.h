#pragma once
// One controller's run of a launcher session: the participants it started (or waits for), and
// the supervision from start to stop. Private to the launcher library.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hgv/config/run_plan.h"
#include "hgv/launcher/bench_summary.h"
#include "hgv/launcher/can_guest.h"
#include "hgv/launcher/child_process.h"
#include "hgv/launcher/fault_commander.h"
#include "hgv/launcher/recorder.h"
#include "hgv/launcher/session.h"

namespace hgv::launcher {

using Clock = std::chrono::steady_clock;

inline double Seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

struct Participant {
  std::string name;
  bool dds = false;                       // publishes a heartbeat
  std::unique_ptr<ChildProcess> process;  // null when external
};

class Run {
 public:
  Run(const config::RunPlan& plan, const SessionOptions& options, Recorder& recorder,
      FaultCommander* faults)
      : plan_(plan),
        config_(plan.scenario),
        bench_(plan.bench),
        options_(options),
        recorder_(recorder),
        faults_(faults) {}

  // Returns "" on success, else what went wrong (naming the participant).
  std::string Execute(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats);
  bool interrupted() const { return interrupted_; }

 private:
  std::vector<std::string> NodeArgs(const char* exe, std::uint32_t run_id) const;
  void Start(std::uint32_t run_id, const std::string& tag);
  std::vector<std::string> EmulatorArgv(const std::string& tag, bool watchable) const;
  void PrintExternalStart(const std::string& tag, const std::string& name, bool dds,
                          const std::vector<std::string>& argv) const;
  void WaitGuestReady();  // split placement: throws what is missing, or that it was interrupted
  std::string CheckHealth(bool running);
  bool StopRequested();
  void StopAll(bool failed);
  // The CAN side's exit reports of run `tag` (bridge, servo emulator), where they were written.
  nlohmann::json ReadCanReports(const std::string& tag) const;
  // Each DDS node's integrity report of run `tag` (dropped samples, start/stop origins, faults).
  nlohmann::json ReadIntegrityReports(const std::string& tag) const;
  std::string InjectFaults(std::uint32_t run_id, RunStats& stats);
  // Supervision (supervisor.cc): each returns "" when all is well, else what went wrong.
  std::string StartAll(std::uint32_t run_id, bench::ControllerKind kind, RunStats& stats);
  void KeepLogsOfStart(const std::string& tag, int attempt) const;
  // "" when everyone is ready; `stalled` says the start timeout passed with nobody failed.
  std::string WaitReady(Clock::time_point t0, bool& stalled);
  bool AllReady() const;
  std::string StartFailure();
  std::string DiedBeforeStart(const Participant& p);
  std::string NameTaken() const;
  std::string NotReadyReport() const;
  std::string Supervise(const std::string& tag, std::uint64_t steps);
  std::string StallReport(std::uint64_t step) const;

  const config::RunPlan& plan_;
  const bench::ScenarioConfig& config_;
  const bench::BenchConfig& bench_;
  const SessionOptions& options_;
  Recorder& recorder_;
  FaultCommander* faults_;  // null: the faults are not injected over DDS
  std::vector<Participant> parts_;
  std::unique_ptr<CanGuest> guest_;  // split placement: this run's CAN side
  bool interrupted_ = false;
};

// The last line a participant wrote to its log, not counting its exit summaries ("" if none).
std::string LastWords(const std::string& log_path);

// A start tried again runs under run id + this stride (per attempt): ids of the first start never
// collide with a later controller's.
inline constexpr std::uint32_t kRetryRunIdStride = 1000;

// The control steps of the scenario: what a run is asked for, and what an incomplete one missed.
std::uint64_t PlannedSteps(const bench::ScenarioConfig& config);

// Real-time mode: where participant `name` of run `tag` leaves its latency hops and figures.
std::string LatencyLogPath(const std::string& out_dir, const std::string& name,
                           const std::string& tag);
std::string RtStatsPath(const std::string& out_dir, const std::string& name,
                        const std::string& tag);
// Participant `name`'s integrity report of run `tag`: logs/integrity_<name>_<tag>.json.
std::string IntegrityReportPath(const std::string& out_dir, const std::string& name,
                                const std::string& tag);
// The CAN side's exit reports of run `tag` (bridge, servo_emulator): logs/can_<name>_<tag>.json.
std::string CanReportPath(const std::string& out_dir, const std::string& name,
                          const std::string& tag);

}  // namespace hgv::launcher
