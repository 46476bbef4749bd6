// hil_plant_node: the plant participant of the distributed bench (started by hil_launcher, or by
// hand with the same options).
#include <iostream>

#include <CLI/CLI.hpp>

#include "bench_config.h"
#include "plant_node.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV bench: plant participant"};
  hgv::dds::NodeOptions options;
  hgv::dds::AddNodeOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  hgv::dds::InstallStopSignals();
  try {
    const hgv::bench::ScenarioConfig config = hgv::bench::LoadScenarioConfig(options.config_path);
    const hgv::bench::BenchConfig bench = hgv::bench::ParseBenchConfig(config);
    hgv::participants::PlantNode node(config, bench, options);
    return node.Run();
  } catch (const std::exception& e) {
    std::cerr << "plant: " << e.what() << "\n";
    return 1;
  }
}
