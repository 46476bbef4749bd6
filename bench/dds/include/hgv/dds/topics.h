#pragma once
// The bench's topics: names (also the names of their QoS profiles) and generated types.

#include <array>
#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "hgv/msg/hgv_bench.h"
#include "hgv/msg/hgv_benchPubSubTypes.h"

namespace hgv::dds {

inline constexpr const char* kMeasurementTopic = "measurement";
inline constexpr const char* kTrueStateTopic = "true_state";
inline constexpr const char* kSurfaceCommandTopic = "surface_command";
inline constexpr const char* kActuatorFeedbackTopic = "actuator_feedback";
inline constexpr const char* kObserverEstimateTopic = "observer_estimate";
inline constexpr const char* kFaultCommandTopic = "fault_command";
inline constexpr const char* kFaultAckTopic = "fault_ack";
inline constexpr const char* kBenchControlTopic = "bench_control";
inline constexpr const char* kHeartbeatTopic = "heartbeat";

// BenchControl::command
inline constexpr std::uint8_t kCommandStart = 1;
inline constexpr std::uint8_t kCommandStop = 2;

// Heartbeat::state
enum class NodeState : std::uint8_t {
  kStarting = 0,
  kReady = 1,
  kRunning = 2,
  kDone = 3,
  kFailed = 4
};
const char* ToString(NodeState state);

// CLOCK_REALTIME in ns: the source timestamp of every sample.
std::int64_t NowNs();

// Fills a stamp and advances the writer's sequence counter.
inline void FillStamp(msg::Stamp& stamp, std::uint64_t step, double sim_time_s,
                      std::uint32_t run_id, std::uint64_t& sequence) {
  stamp.step(step);
  stamp.seq(sequence++);
  stamp.source_time_ns(NowNs());
  stamp.sim_time_s(sim_time_s);
  stamp.run_id(run_id);
}

inline void ToArray(const Eigen::Vector3d& v, std::array<double, 3>& out) {
  out = {v[0], v[1], v[2]};
}
inline Eigen::Vector3d ToVector(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

}  // namespace hgv::dds
