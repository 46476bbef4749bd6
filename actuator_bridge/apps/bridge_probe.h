#pragma once
// hgv_can_bridge_probe's app: drives the bridge's CAN half (CanServoBridge) through the command
// sequence of ProbeOptions and reports as JSON what came back: per-step feedback, counters by
// reason, fail-safe history and the CAN round trip.

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "bridge_probe_options.h"
#include "hgv/can/servo_bridge.h"

namespace hgv::can {

class BridgeProbe {
 public:
  // Loads the mapping and parses the command and the faults: throws naming what is wrong.
  explicit BridgeProbe(ProbeOptions options);
  // Sends the steps, writes the report; returns the exit code. Throws CanBusError for the bus.
  int Run();

 private:
  double ElapsedS() { return (bridge_.bus().NowNs() - t0_ns_) * 1e-9; }
  void NoteState();  // appends to the state history when the state or the causes changed
  void PollFor(double seconds);
  void PollUntil(int64_t bus_time_ns);
  bool WaitForServos();
  void RunSteps();
  void PauseBefore(int64_t step);
  void SendFaults(int64_t step);
  void SendCommand(int64_t step, double t_s);
  void AwaitStep(int64_t step);
  void RecordStep(int64_t step, double t_s);
  nlohmann::json Report(bool servos_seen);

  ProbeOptions options_;
  CanMappingConfig config_;
  std::array<double, kSurfaceCount> base_deg_;
  std::vector<FaultAt> faults_;
  CanServoBridge bridge_;
  int64_t t0_ns_ = 0;
  int64_t next_send_ns_ = 0;

  nlohmann::json history_ = nlohmann::json::array();
  BridgeState last_state_ = BridgeState::kUnconfigured;
  uint32_t last_causes_ = 0;
  int64_t current_step_ = -1;

  nlohmann::json trace_rows_ = nlohmann::json::array();
  std::vector<double> rtt_us_;
  std::array<std::vector<double>, kSurfaceCount> rtt_surface_us_;
  std::array<int64_t, kSurfaceCount> rtt_step_{-1, -1, -1};  // last step sampled per surface
  int64_t answered_ = 0, sent_ = 0;
};

}  // namespace hgv::can
