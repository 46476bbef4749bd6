#pragma once
// The main() of a bench participant whose node is built from (scenario, bench section, options):
// the common options, the stop signals, the config loaded and checked, the node run, and every
// error reported with the participant's name and exit code 1. The launcher reads that code.

#include <iostream>

#include <CLI/CLI.hpp>

#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"
#include "hgv/node/bench_node.h"

namespace hgv::dds {

template <typename Node>
int NodeMain(const char* name, const char* description, int argc, char** argv) {
  CLI::App app{description};
  NodeOptions options;
  AddNodeOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  InstallStopSignals();
  try {
    const bench::ScenarioConfig config = bench::LoadScenarioConfig(options.config_path);
    const bench::BenchConfig bench = bench::ParseBenchConfig(config);
    Node node(config, bench, options);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace hgv::dds
