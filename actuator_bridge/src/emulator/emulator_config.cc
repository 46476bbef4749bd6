#include "hgv/can/emulator_config.h"

namespace hgv::can {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

actuator::PiecewiseRamp LoadRamp(const YamlReader& r, double scale, double healthy) {
  r.CheckKeys({"before", "start", "end", "t_start_s", "t_end_s"});
  actuator::PiecewiseRamp ramp;
  ramp.before = r.Double("before", healthy) * scale;
  ramp.start_value = r.Double("start") * scale;
  ramp.end_value = r.Double("end", r.Double("start")) * scale;
  ramp.t_start_s = r.Double("t_start_s", 0.0);
  ramp.t_end_s = r.Double("t_end_s", ramp.t_start_s);
  if (ramp.t_end_s < ramp.t_start_s) r.Fail("t_end_s", "must not precede t_start_s");
  return ramp;
}

actuator::SurfaceFault LoadSurfaceFault(const YamlReader& r) {
  r.CheckKeys(
      {"mode", "gain", "bias_deg", "t_start_s", "stuck_position_deg", "floating_time_constant_s"});
  actuator::SurfaceFault f;
  const std::string mode =
      r.Choice("mode", {"none", "gain_bias", "stuck", "floating"}, "gain_bias");
  if (mode == "none") return f;
  if (mode == "gain_bias") {
    f.mode = actuator::FaultMode::kGainBias;
    if (r.Has("gain")) f.gain = LoadRamp(r.Child("gain"), 1.0, 1.0);
    if (r.Has("bias_deg")) f.bias_rad = LoadRamp(r.Child("bias_deg"), kRadPerDeg, 0.0);
    if (f.gain.start_value <= 0.0 || f.gain.end_value <= 0.0) {
      r.Fail("gain", "lambda must be > 0 (eq. (14): 0 < lambda <= 1)");
    }
    return f;
  }
  f.mode = mode == "stuck" ? actuator::FaultMode::kStuck : actuator::FaultMode::kFloating;
  f.t_start_s = r.Double("t_start_s", 0.0);
  if (r.Has("stuck_position_deg")) {
    f.stuck_at_given_position = true;
    f.stuck_position_rad = r.Double("stuck_position_deg") * kRadPerDeg;
  }
  f.floating_time_constant_s = r.PositiveDouble("floating_time_constant_s", 0.5);
  return f;
}

}  // namespace

int FindProfile(const EmulatorConfig& config, const std::string& name) {
  for (size_t i = 0; i < config.profiles.size(); ++i) {
    if (config.profiles[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

EmulatorConfig LoadEmulatorConfig(const YamlReader& root) {
  EmulatorConfig c;
  c.profiles.push_back({"none", {}});
  if (!root.Has("emulator")) return c;
  const YamlReader r = root.Child("emulator");
  r.CheckKeys({"clock", "servo_period_s", "feedback_period_s", "bandwidth_radps",
               "position_limit_deg", "rate_limit_degps", "command_timeout_s",
               "command_timeout_failsafe", "fault_profile", "fault_profiles"});
  c.clock = r.Choice("clock", {"lockstep", "realtime"}, "lockstep") == "lockstep"
                ? EmulatorClock::kLockstep
                : EmulatorClock::kRealtime;
  c.servo_period_s = r.PositiveDouble("servo_period_s", c.servo_period_s);
  c.feedback_period_s = r.PositiveDouble("feedback_period_s", c.feedback_period_s);
  c.params.bandwidth_radps = r.PositiveDouble("bandwidth_radps", c.params.bandwidth_radps);
  c.params.position_limit_rad =
      r.PositiveDouble("position_limit_deg", c.params.position_limit_rad / kRadPerDeg) * kRadPerDeg;
  c.params.rate_limit_radps =
      r.PositiveDouble("rate_limit_degps", c.params.rate_limit_radps / kRadPerDeg) * kRadPerDeg;
  c.command_timeout_s = r.PositiveDouble("command_timeout_s", c.command_timeout_s);
  c.command_timeout_mode =
      r.Choice("command_timeout_failsafe", {"hold_last", "neutral"}, "hold_last") == "neutral"
          ? FailSafeMode::kNeutral
          : FailSafeMode::kHoldLast;
  if (r.Has("fault_profiles")) {
    for (const YamlReader& p : r.Sequence("fault_profiles")) {
      p.CheckKeys({"name", "paper", "surfaces"});
      NamedFaultProfile profile;
      profile.name = p.String("name");
      if (profile.name == "none") p.Fail("name", "'none' is built in (index 0)");
      if (FindProfile(c, profile.name) >= 0)
        p.Fail("name", "duplicate profile '" + profile.name + "'");
      if (p.Bool("paper", false)) {
        if (p.Has("surfaces")) p.Fail("surfaces", "a paper profile takes no surfaces");
        profile.faults = actuator::PaperFaults();
      } else {
        const YamlReader s = p.Child("surfaces");
        s.CheckKeys({"aileron", "elevator", "rudder"});
        for (int i = 0; i < kSurfaceCount; ++i) {
          if (s.Has(SurfaceName(i))) profile.faults[i] = LoadSurfaceFault(s.Child(SurfaceName(i)));
        }
      }
      c.profiles.push_back(profile);
    }
  }
  if (c.profiles.size() > 255) r.Fail("fault_profiles", "at most 255 profiles (uint8 index)");
  const std::string initial = r.String("fault_profile", "none");
  c.initial_profile = FindProfile(c, initial);
  if (c.initial_profile < 0) r.Fail("fault_profile", "no profile named '" + initial + "'");
  return c;
}

}  // namespace hgv::can
