#pragma once
// bench.hosts read and written back, for the bench section's loader and writer
// (hgv/config/host_placement.h says what the section means).

#include <yaml-cpp/yaml.h>

#include "hgv/config/bench_config.h"
#include "hgv/config/yaml_reader.h"

namespace hgv::bench {

// Reads root's `hosts` (absent: none) and checks the placement against the rest of b (read
// before). Throws ConfigError naming the key and line.
HostsConfig ReadHosts(config::YamlReader& root, const BenchConfig& b);
YAML::Node HostsDocument(const HostsConfig& hosts);

}  // namespace hgv::bench
