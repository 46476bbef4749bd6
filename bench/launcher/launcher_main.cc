// hil_launcher [CONFIG] [--out DIR]: the distributed bench from one config file. Validates the
// whole config (scenario, bench section, QoS profiles) before starting anything, sets up the CAN
// interface (here, or the whole bench inside user-mode Linux), and runs every listed controller in
// lockstep over DDS (and CAN), supervised. ./bench/hil run calls it. The work is LauncherApp's.
#include <CLI/CLI.hpp>

#include "hgv/launcher/launcher_app.h"
#include "hgv/realtime/stop_signal.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV bench: distributed lockstep run over DDS and CAN"};
  hgv::launcher::LauncherOptions o;
  app.add_option("config", o.config_path, "scenario YAML (default config/paper.yaml)");
  app.add_option("--out", o.out, "output folder (default runs/<scenario>-hil-<time>/)");
  app.add_flag("--inside-uml", o.inside_uml, "internal: this is the user-mode-linux guest")
      ->group("");
  app.add_option("--stop-file", o.stop_file, "internal: stop when this file appears")->group("");
  CLI11_PARSE(app, argc, argv);
  hgv::realtime::InstallStopSignals();
  return hgv::launcher::LauncherApp(std::move(o)).Run();
}
