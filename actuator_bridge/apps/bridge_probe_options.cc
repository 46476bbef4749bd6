#include "bridge_probe_options.h"

#include <sstream>

#include "hgv/actuator/fault_profile.h"
#include "hgv/name_table.h"
#include "hgv/units.h"

namespace hgv::can {
namespace {

// The --fault actions; gain_bias and profile take arguments.
constexpr std::array<NamedValue<FaultAction>, 5> kFaultActionNames{{
    {FaultAction::kClear, "clear"},
    {FaultAction::kGainBias, "gain_bias"},
    {FaultAction::kProfile, "profile"},
    {FaultAction::kStuck, "stuck"},
    {FaultAction::kFloating, "floating"},
}};

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, separator)) parts.push_back(part);
  return parts;
}

// The arguments an action takes after STEP:SURFACE:ACTION.
size_t ArgumentCount(FaultAction action) {
  if (action == FaultAction::kGainBias) return 2;
  if (action == FaultAction::kProfile) return 1;
  return 0;
}

}  // namespace

void AddProbeOptions(cmdline::App& app, ProbeOptions& o) {
  app.AddOption("-c,--config", o.config_file, "CAN mapping YAML")
      .Required()
      .Check(cmdline::Check::ExistingFile());
  app.AddOption("-i,--interface", o.interface, "CAN interface, overrides bus.interface");
  app.AddOption("--steps", o.steps, "number of command steps");
  app.AddOption("--start-step", o.start_step, "first step number");
  app.AddOption("--command-deg", o.command_text, "constant command a,e,r in degrees");
  app.AddOption("--sine-amp-deg", o.sine_amp_deg, "add a sine of this amplitude to every surface");
  app.AddOption("--sine-freq-hz", o.sine_freq_hz, "its frequency (time = step x command_period_s)");
  app.AddFlag("--lockstep", o.lockstep, "wait for the feedback of each step before the next");
  app.AddOption("--step-timeout-ms", o.step_timeout_ms, "lockstep: longest wait for one step");
  app.AddOption("--pace-s", o.pace_s,
                "time between steps (free-running default: command_period_s)");
  app.AddOption("--wait-servos-s", o.wait_servos_s, "wait this long for every heartbeat first");
  app.AddOption("--fault", o.fault_specs,
                "STEP:SURFACE|all:clear|gain_bias:G:BIAS_DEG|profile:N|stuck|floating");
  app.AddOption("--stop-after-step", o.stop_after, "send no commands after this step ...");
  app.AddOption("--pause-at-step", o.pause_at, "before this step, poll without sending ...");
  app.AddOption("--pause-s", o.pause_s, "... for this long, then go on");
  app.AddOption("--linger-s", o.linger_s, "keep polling this long after the last step");
  app.AddFlag("--listen-only", o.listen_only, "send nothing; poll for --linger-s");
  app.AddFlag("--trace", o.trace, "include every step's feedback");
  app.AddOption("--ready-file", o.ready_file, "touch this file when the steps begin");
  app.AddOption("--pause-file", o.pause_file, "touch this file when the pause begins");
  app.AddOption("--resume-file", o.resume_file, "end the pause early when this file appears");
  app.AddOption("--json", o.json_file, "write the report here (default: stdout)");
}

FaultAt ParseFault(const std::string& spec) {
  const std::vector<std::string> parts = Split(spec, ':');
  auto bad = [&spec](const std::string& why) {
    return cmdline::ValidationError("--fault", "'" + spec + "': " + why);
  };
  if (parts.size() < 3) throw bad("expected STEP:SURFACE:ACTION[:ARGS]");
  FaultAt f{std::stoll(parts[0]), 0, {}};
  if (parts[1] == "all") {
    f.surfaces = (1u << kSurfaceCount) - 1;
  } else if (const std::optional<int> surface = actuator::ParseSurface(parts[1])) {
    f.surfaces = 1u << *surface;
  } else {
    throw bad("unknown surface '" + parts[1] + "'");
  }
  const std::optional<FaultAction> action = ParseIn(kFaultActionNames, parts[2]);
  if (!action || parts.size() != 3 + ArgumentCount(*action)) {
    throw bad("unknown action or wrong number of arguments (actions: " +
              WordsOf(kFaultActionNames) + ")");
  }
  f.message.action = *action;
  if (*action == FaultAction::kGainBias) {
    f.message.gain = std::stod(parts[3]);
    f.message.bias_rad = std::stod(parts[4]) / kRadToDeg;
  } else if (*action == FaultAction::kProfile) {
    f.message.profile_index = static_cast<uint8_t>(std::stoi(parts[3]));
  }
  return f;
}

std::array<double, kSurfaceCount> ParseTriple(const std::string& text, const char* option) {
  const std::vector<std::string> parts = Split(text, ',');
  if (parts.size() != kSurfaceCount) {
    throw cmdline::ValidationError(option, "expected three comma-separated numbers");
  }
  std::array<double, kSurfaceCount> v{};
  for (int i = 0; i < kSurfaceCount; ++i) v[i] = std::stod(parts[i]);
  return v;
}

}  // namespace hgv::can
