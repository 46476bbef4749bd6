#pragma once
// hgv_can_bridge_probe's command line: what to send (steps, constant command plus a sine, fault
// frames at given steps), how to pace it (lockstep or free running, pauses), what to report.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hgv/can/can_mapping.h"
#include "hgv/can/servo_codec.h"
#include "hgv/cmdline/app.h"

namespace hgv::can {

struct ProbeOptions {
  std::string config_file;  // CAN mapping YAML
  std::string interface;    // overrides bus.interface when set
  std::string json_file;    // report; stdout when empty
  std::string command_text = "0,0,0";
  std::string ready_file, pause_file, resume_file;
  int64_t steps = 100, start_step = 0, stop_after = -1, pause_at = -1;
  double sine_amp_deg = 0.0, sine_freq_hz = 1.0, step_timeout_ms = 50.0, wait_servos_s = 2.0;
  double linger_s = 0.0, pause_s = 0.0, pace_s = 0.0;
  bool lockstep = false, trace = false, listen_only = false;
  std::vector<std::string> fault_specs;
};

void AddProbeOptions(cmdline::App& app, ProbeOptions& options);

// A fault command frame to send before the command of `step`, to every surface in `surfaces`.
struct FaultAt {
  int64_t step;
  unsigned surfaces;  // bit i: surface i
  FaultCommandMessage message;
};

// "STEP:SURFACE|all:clear|gain_bias:GAIN:BIAS_DEG|profile:INDEX|stuck|floating". Throws
// cmdline::ValidationError naming --fault and the spec.
FaultAt ParseFault(const std::string& spec);

// "a,e,r" in degrees. Throws cmdline::ValidationError naming `option`.
std::array<double, kSurfaceCount> ParseTriple(const std::string& text, const char* option);

}  // namespace hgv::can
