#pragma once
// hil_launcher's work, as a library: validate the whole config (scenario, bench section, QoS
// profiles) before starting anything, make the run folder, prepare the CAN mapping, choose where
// the bench runs (this host, or user-mode Linux when the CAN path needs an interface the host
// cannot have) and run the session there.

#include <string>

#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::launcher {

struct LauncherOptions {
  std::string config_path = "config/paper.yaml";
  std::string out;          // "" : runs/<scenario>-hil-<time>/
  bool inside_uml = false;  // this process is the user-mode-Linux guest's launcher
  std::string stop_file;    // the guest's Ctrl-C: stop when this file appears
};

class LauncherApp {
 public:
  explicit LauncherApp(LauncherOptions options) : options_(std::move(options)) {}

  // The exit code: 0 complete, 1 a run failed, 2 the config is wrong (nothing was started),
  // 130 interrupted.
  int Run();

 private:
  bool LoadConfig();  // prints the config error and returns false
  void MakeRunFolder();
  bool NeedsUmlGuest() const;

  LauncherOptions options_;
  bench::ScenarioConfig config_;
  bench::BenchConfig bench_;
};

}  // namespace hgv::launcher
