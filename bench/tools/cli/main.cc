// hil_cli: the bench's command-line front end (./bench/hil wraps it with set-up and build).
#include <iostream>

#include <CLI/CLI.hpp>

#include "sim_command.h"
#include "hgv/config/scenario_config.h"
#include "hgv/report/exit_code.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV fault-tolerant flight control HIL bench"};
  app.require_subcommand(1);
  std::function<int()> action;
  hgv::bench::cli::AddSimCommand(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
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
