// hil_cli: the bench's command-line front end (./bench/hil wraps it with set-up and build).
#include <iostream>

#include "hgv/cmdline/app.h"
#include "hgv/config/scenario_config.h"
#include "hgv/report/exit_code.h"
#include "sim_command.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{"HGV fault-tolerant flight control HIL bench"};
  app.RequireSubcommand(1);
  std::function<int()> action;
  hgv::bench::cli::AddSimCommand(app, action);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    return action ? action() : 1;
  } catch (const hgv::bench::ConfigError& e) {
    std::cerr << "config error: " << e.what() << "\n";
    return hgv::report::kExitConfigError;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return hgv::report::kExitRunFailed;
  }
}
