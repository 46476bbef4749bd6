// hil_launcher [CONFIG] [--out DIR]: the distributed bench from one config file. Validates the
// whole config (scenario, bench section, QoS profiles) before starting anything, sets up the CAN
// interface (here, or the whole bench inside user-mode Linux), and runs every listed controller in
// lockstep over DDS (and CAN), supervised. ./bench/hil run calls it. The work is LauncherApp's.
#include "hgv/cmdline/app.h"
#include "hgv/launcher/launcher_app.h"
#include "hgv/realtime/stop_signal.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{"HGV bench: distributed lockstep run over DDS and CAN"};
  hgv::launcher::LauncherOptions o;
  app.AddOption("config", o.config_path, "scenario YAML (default config/paper.yaml)");
  app.AddOption("--out", o.out, "output folder (default runs/<scenario>-hil-<time>/)");
  app.AddFlag("--inside-uml", o.inside_uml, "internal: this is the user-mode-linux guest")
      .Group("");
  app.AddOption("--stop-file", o.stop_file, "internal: stop when this file appears").Group("");
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  hgv::realtime::InstallStopSignals();
  return hgv::launcher::LauncherApp(std::move(o)).Run();
}
