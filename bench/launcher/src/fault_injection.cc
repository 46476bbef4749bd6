// The fault-injection handshake of a run whose faults go through the bridge's command path
// (bench.faults.injection: bridge): the launcher's FaultCommander sends, the bridge acknowledges.
#include <iostream>

#include "run.h"

namespace hgv::launcher {

// bench.faults.injection: bridge. Sends each surface's fault and waits, supervising, until the
// bridge has acknowledged all three: a refusal, a dead participant or no answer within
// start_timeout_s stops the start. Returns "" when every fault is in place.
std::string Run::InjectFaults(std::uint32_t run_id, RunStats& stats) {
  faults_->Send(run_id, config_.faults);
  const auto deadline =
      Clock::now() + std::chrono::duration<double>(bench_.supervision.start_timeout_s);
  std::string error;
  while (error.empty()) {
    recorder_.Poll();
    faults_->Poll();
    if (faults_->complete()) break;
    if (StopRequested()) error = "interrupted before the start";
    if (error.empty()) error = CheckHealth(false);
    if (error.empty() && !faults_->error().empty()) error = "launcher: " + faults_->error();
    if (error.empty() && Clock::now() > deadline) {
      error = "the bridge did not acknowledge the fault commands within " +
              std::to_string(bench_.supervision.start_timeout_s) + " s: " + faults_->Missing();
    }
    recorder_.wakeup().WaitFor(std::chrono::milliseconds(20), [] { return false; });
  }
  stats.fault_injection = faults_->Summary();
  if (error.empty() && !faults_->Rejections().empty()) {
    error = "the bridge refused the scenario's fault: " + faults_->Rejections();
  }
  if (error.empty()) {
    std::cout << "faults acknowledged by the bridge (command path):";
    for (const auto& [surface, s] : stats.fault_injection["surfaces"].items()) {
      std::cout << " " << surface << " " << s["applied"]["mode"].get<std::string>();
    }
    std::cout << "\n" << std::flush;
  }
  return error;
}

}  // namespace hgv::launcher
