#include "hgv/realtime/host_load.h"

#include <fstream>

namespace hgv::realtime {

std::array<double, 3> LoadAverage() {
  std::array<double, 3> a{0.0, 0.0, 0.0};
  std::ifstream in("/proc/loadavg");
  in >> a[0] >> a[1] >> a[2];
  return a;
}

nlohmann::json LoadAverageJson() {
  const auto a = LoadAverage();
  return {{"1min", a[0]}, {"5min", a[1]}, {"15min", a[2]}};
}

}  // namespace hgv::realtime
