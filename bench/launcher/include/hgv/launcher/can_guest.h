#pragma once
// The split placement's user-mode-Linux guest for one controller's run: only the CAN side. Its
// init (PID 1) loads can/can-raw/can-dev/vcan (and sch_netem), makes bench.can.interface, takes
// the guest's address on eth0 (the run namespace's tap: run_namespace.h), and starts candump
// (into the run folder), the servo emulator (or bench.can.actuator_command in its place) and
// hgv_can_gateway on that interface, each reading the run plan. Emulator and gateway write ready
// files on the host's disk (hostfs); the launcher waits for them (a user's actuator is waited for
// by the bridge, through its heartbeats).
// The guest stops when the launcher writes the stop file (or when one of them exits), after
// stopping them so that their logs and counters are complete. Its console (the kernel's boot
// chatter included) goes to the run folder's log, never to the user's terminal.

#include <string>
#include <vector>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

// bench.can.actuator_command as one shell line, with $HGV_CAN_INTERFACE and $HGV_RUN_DIR set;
// the command is exec'd (one command, not a list), so that the stop signal reaches it.
std::string ActuatorCommandLine(const config::RunPlan& plan, const std::string& out_dir);

class CanGuest {
 public:
  // Writes the guest's init for run `tag` into <out_dir>/uml/. `emulator_argv` is the servo
  // emulator's command line as on the host (plan, latency log).
  CanGuest(const config::RunPlan& plan, const std::string& out_dir, const std::string& tag,
           const std::vector<std::string>& emulator_argv);

  // The linux.uml command line (its eth0 on the run namespace's tap).
  std::vector<std::string> KernelArgv() const;
  std::string console_log() const { return console_log_; }

  bool Ready() const;           // servo emulator and gateway both listening
  std::string Missing() const;  // which of them is not, for the error
  void RequestStop() const;

 private:
  void WriteInit(const config::RunPlan& plan, const std::string& out_dir, const std::string& tag,
                 const std::vector<std::string>& emulator_argv) const;

  bool own_emulator_ = true;
  bench::BenchConfig::Uml uml_;
  std::string init_, stop_, emulator_ready_, gateway_ready_, console_log_;
};

}  // namespace hgv::launcher
