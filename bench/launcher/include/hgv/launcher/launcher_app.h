#pragma once
// hil_launcher's work, as a library: resolve the whole config into the run plan (scenario, bench
// section, CAN mapping, QoS profiles checked; hgv/config/run_plan.h) before starting anything,
// make the run folder, write the plan there (<run>/plan.yaml: every participant reads it), say
// where CAN runs (bench.can.environment as decided: this host; split, only the CAN side in
// user-mode Linux, in the run's own network namespace; or all of the bench in user-mode Linux)
// and run the session there.

#include <string>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

struct LauncherOptions {
  std::string config_path = "config/paper.yaml";  // inside_uml: the host launcher's plan.yaml
  std::string out;                                // "" : runs/<scenario>-hil-<time>/
  bool inside_uml = false;  // this process is the user-mode-Linux guest's launcher
  std::string stop_file;    // the guest's Ctrl-C: stop when this file appears
};

class LauncherApp {
 public:
  explicit LauncherApp(LauncherOptions options) : options_(std::move(options)) {}

  // The exit code (hgv/report/exit_code.h): 0 complete, 1 a run failed, 2 the config is wrong
  // (nothing was started), 3 a run diverged, 130 interrupted.
  int Run();

 private:
  bool LoadConfig();  // prints the config error and returns false
  void MakeRunFolder();
  void WritePlan();
  void WriteSecurityProfiles() const;
  bool NeedsUmlGuest() const;

  LauncherOptions options_;
  config::ResolvedRunPlan resolved_;  // by this launcher (not inside_uml)
  config::RunPlan plan_;
};

}  // namespace hgv::launcher
