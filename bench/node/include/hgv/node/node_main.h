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

// --config, --qos, --participant-profile, --domain, --run-id, --heartbeat-period, --start-timeout,
// --step-timeout, --resend-period, --latency-log, --rt-stats. Here, not in bench_node.h: CLI11 is
// the heaviest header of the build, so only the mains include it.
inline void AddNodeOptions(CLI::App& app, NodeOptions& o) {
  app.add_option("--config", o.config_path, "scenario YAML")->required()->check(CLI::ExistingFile);
  app.add_option("--qos", o.qos_file, "Fast DDS XML QoS profiles")->required();
  app.add_option("--participant-profile", o.participant_profile,
                 "participant profile in the QoS file");
  app.add_option("--domain", o.domain_id, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--run-id", o.run_id, "run id whose start/stop commands are obeyed");
  app.add_option("--heartbeat-period", o.heartbeat_period_s, "s")->check(CLI::PositiveNumber);
  app.add_option("--start-timeout", o.start_timeout_s, "s")->check(CLI::PositiveNumber);
  app.add_option("--step-timeout", o.step_timeout_s, "s")->check(CLI::PositiveNumber);
  app.add_option("--resend-period", o.resend_period_s, "s")->check(CLI::PositiveNumber);
  app.add_option("--latency-log", o.latency_log, "real-time mode: write this node's latency hops");
  app.add_option("--rt-stats", o.rt_stats, "real-time mode: write its real-time figures (JSON)");
}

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
