#pragma once
// The main() of every bench participant (plant, controller, bridge): the common options, the stop
// signals, the run plan loaded (hgv/config/run_plan.h: the only config a participant reads), the
// node built and run, and every error reported with the participant's name and exit code 1. The
// launcher reads that code. A node's own options and construction go through its hooks:
// AddOptions(hgv::cmdline::App&) and Run(plan, options).

#include <iostream>

#include "hgv/cmdline/app.h"
#include "hgv/config/run_plan.h"
#include "hgv/node/bench_node.h"

namespace hgv::dds {

// --plan, --run-id, --latency-log, --rt-stats, --integrity-report.
inline void AddNodeOptions(cmdline::App& app, NodeOptions& o) {
  app.AddOption("--plan", o.plan_path, "the run plan the launcher wrote (<run>/plan.yaml)")
      .Required()
      .Check(cmdline::Check::ExistingFile());
  app.AddOption("--run-id", o.run_id, "run id whose start/stop commands are obeyed");
  app.AddOption("--latency-log", o.latency_log, "real-time mode: write this node's latency hops");
  app.AddOption("--rt-stats", o.rt_stats, "real-time mode: write its real-time figures (JSON)");
  app.AddOption("--integrity-report", o.integrity_report,
                "write what its readers dropped and whose commands it obeyed (JSON)");
}

// The hooks of a node built from (the plan's scenario and bench section, options) alone.
template <typename Node>
struct PlainNodeHooks {
  void AddOptions(cmdline::App&) {}
  int Run(const config::RunPlan& plan, const NodeOptions& options) {
    Node node(plan.scenario, plan.bench, options);
    return node.Run();
  }
};

template <typename Hooks>
int NodeMain(const char* name, const char* description, int argc, char** argv, Hooks hooks) {
  cmdline::App app{description};
  NodeOptions options;
  AddNodeOptions(app, options);
  hooks.AddOptions(app);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  InstallStopSignals();
  try {
    return hooks.Run(config::LoadRunPlan(options.plan_path), options);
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
