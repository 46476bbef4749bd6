// hil_controller_node: the controller participant of the distributed bench (started by
// hil_launcher, or by hand with the same options). Which controller runs comes with the start.
#include <iostream>

#include <CLI/CLI.hpp>

#include "bench_config.h"
#include "controller_node.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV bench: controller participant"};
  hgv::dds::NodeOptions options;
  hgv::dds::AddNodeOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  hgv::dds::InstallStopSignals();
  try {
    const hgv::bench::ScenarioConfig config = hgv::bench::LoadScenarioConfig(options.config_path);
    const hgv::bench::BenchConfig bench = hgv::bench::ParseBenchConfig(config);
    hgv::participants::ControllerNode node(config, bench, options);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << "controller: " << e.what() << "\n";
    return 1;
  }
}
