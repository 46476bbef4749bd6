#pragma once
// The host's load while something is timed: the machine is shared, so every latency figure is
// given with the load average next to it.

#include <array>

#include <nlohmann/json.hpp>

namespace hgv::realtime {

// [1, 5, 15] minute load averages from /proc/loadavg; zeros if it cannot be read.
std::array<double, 3> LoadAverage();
// {"1min": .., "5min": .., "15min": ..}
nlohmann::json LoadAverageJson();

}  // namespace hgv::realtime
