#include "bridge_probe_report.h"

#include <algorithm>
#include <cmath>

#include "counters_json.h"
#include "hgv/units.h"

namespace hgv::can {

std::string CausesText(uint32_t causes) {
  using namespace failsafe_cause;
  std::string s;
  auto add = [&s](const char* c) { s += (s.empty() ? "" : ",") + std::string(c); };
  if (causes & kCommandsStopped) add("commands_stopped");
  if (causes & kServoSilent) add("servo_silent");
  if (causes & kFeedbackStopped) add("feedback_stopped");
  if (causes & kBusOff) add("bus_off");
  return s;
}

nlohmann::json CountersJson(const BridgeCounters& c) {
  return BridgeCountersJson(c);
}

nlohmann::json Percentiles(std::vector<double> v) {
  if (v.empty()) return {{"count", 0}};
  std::sort(v.begin(), v.end());
  auto at = [&v](double q) { return v[static_cast<size_t>(std::floor(q * (v.size() - 1)))]; };
  return {{"count", v.size()}, {"min", v.front()}, {"median", at(0.5)},
          {"p90", at(0.9)},    {"p99", at(0.99)},  {"max", v.back()}};
}

nlohmann::json HeartbeatJson(const SurfaceFeedback& fb) {
  return {{"seen", fb.heartbeat_seen},
          {"silent", fb.silent},
          {"state", static_cast<int>(fb.heartbeat.state)},
          {"fault", static_cast<int>(fb.heartbeat.fault)},
          {"error_flags", fb.heartbeat.error_flags},
          {"gain", fb.heartbeat.gain},
          {"bias_deg", fb.heartbeat.bias_rad * kRadToDeg}};
}

nlohmann::json BusStatsJson(const BusStats& bs) {
  return {{"frames_written", bs.frames_written},
          {"write_would_block", bs.write_would_block},
          {"frames_read", bs.frames_read},
          {"error_frames", bs.error_frames}};
}

}  // namespace hgv::can
