#pragma once
// The main() of every bench participant (plant, controller, bridge): the common options, the stop
// signals, the config loaded and checked, the node built and run, and every error reported with
// the participant's name and exit code 1. The launcher reads that code. A node's own options and
// construction go through its hooks: AddOptions(CLI::App&) and Run(config, bench, options).

#include <iostream>

#include <CLI/CLI.hpp>

#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"
#include "hgv/node/bench_node.h"

namespace hgv::dds {

// The hooks of a node built from (scenario, bench section, options) alone.
template <typename Node>
struct PlainNodeHooks {
  void AddOptions(CLI::App&) {}
  int Run(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
          const NodeOptions& options) {
    Node node(config, bench, options);
    return node.Run();
  }
};

template <typename Hooks>
int NodeMain(const char* name, const char* description, int argc, char** argv, Hooks hooks) {
  CLI::App app{description};
  NodeOptions options;
  AddNodeOptions(app, options);
  hooks.AddOptions(app);
  CLI11_PARSE(app, argc, argv);
  InstallStopSignals();
  try {
    const bench::ScenarioConfig config = bench::LoadScenarioConfig(options.config_path);
    const bench::BenchConfig bench = bench::ParseBenchConfig(config);
    return hooks.Run(config, bench, options);
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << "\n";
    return 1;
  }
}

template <typename Node>
int NodeMain(const char* name, const char* description, int argc, char** argv) {
  return NodeMain(name, description, argc, argv, PlainNodeHooks<Node>{});
}

}  // namespace hgv::dds
