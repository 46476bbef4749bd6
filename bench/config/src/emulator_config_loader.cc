#include "hgv/config/emulator_config_loader.h"

#include "hgv/can/servo_emulator.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/fault_reader.h"
#include "hgv/units.h"

namespace hgv::config {
namespace {

const EnumTable<can::EmulatorClock> kEmulatorClocks({can::EmulatorClock::kLockstep,
                                                     can::EmulatorClock::kRealtime},
                                                    can::EmulatorClockName);

can::NamedFaultProfile ReadProfile(YamlReader p, const can::EmulatorConfig& c) {
  can::NamedFaultProfile profile;
  profile.name = p.String("name");
  if (profile.name == "none") p.Fail("name", "'none' is built in (index 0)");
  if (can::FindProfile(c, profile.name) >= 0) {
    p.Fail("name", "duplicate profile '" + profile.name + "'");
  }
  if (p.Bool("paper", false)) {
    if (p.Has("surfaces")) p.Fail("surfaces", "a paper profile takes no surfaces");
    profile.faults = actuator::PaperFaults();
  } else {
    YamlReader surfaces = p.Map("surfaces");
    for (int i = 0; i < can::kSurfaceCount; ++i) {
      if (surfaces.Has(can::SurfaceName(i))) {
        profile.faults[i] = ReadFault(surfaces.Map(can::SurfaceName(i)));
      }
    }
    surfaces.Finish();
  }
  p.Finish();
  return profile;
}

// Absent keys keep the defaults as they are (no round trip through degrees).
void ReadServoParams(YamlReader& r, actuator::ServoParams& params) {
  params.bandwidth_radps = r.PositiveNumber("bandwidth_radps", params.bandwidth_radps);
  if (r.Has("position_limit_deg")) {
    params.position_limit_rad = r.PositiveNumber("position_limit_deg") * kDegToRad;
  }
  if (r.Has("rate_limit_degps")) {
    params.rate_limit_radps = r.PositiveNumber("rate_limit_degps") * kDegToRad;
  }
}

}  // namespace

can::EmulatorConfig ReadEmulatorConfig(YamlReader& root) {
  can::EmulatorConfig c;
  c.profiles.push_back({"none", {}});
  if (!root.Has("emulator")) return c;
  YamlReader r = root.Map("emulator");
  c.clock = r.Enum("clock", kEmulatorClocks, can::EmulatorClock::kLockstep);
  c.servo_period_s = r.PositiveNumber("servo_period_s", c.servo_period_s);
  c.feedback_period_s = r.PositiveNumber("feedback_period_s", c.feedback_period_s);
  ReadServoParams(r, c.params);
  c.command_timeout_s = r.PositiveNumber("command_timeout_s", c.command_timeout_s);
  c.command_timeout_mode =
      r.Enum("command_timeout_failsafe", kFailSafeModes, can::FailSafeMode::kHoldLast);
  // Below half the 16-bit step echo, so that a step ahead is never read as one behind.
  c.step_window = static_cast<int>(r.IntegerIn("step_window", c.step_window, 1, 16383));
  if (r.Has("fault_profiles")) {
    for (const YamlReader& p : r.List("fault_profiles")) c.profiles.push_back(ReadProfile(p, c));
  }
  if (c.profiles.size() > 255) r.Fail("fault_profiles", "at most 255 profiles (uint8 index)");
  const std::string initial = r.String("fault_profile", "none");
  c.initial_profile = can::FindProfile(c, initial);
  if (c.initial_profile < 0) r.Fail("fault_profile", "no profile named '" + initial + "'");
  r.Finish();
  return c;
}

can::EmulatorConfig LoadEmulatorConfigFile(const std::string& file) {
  YamlReader root = YamlReader::LoadFile(file);
  const can::EmulatorConfig c = ReadEmulatorConfig(root);
  for (const char* other :
       {"bus", "e2e", "timing", "failsafe", "run_start", "model_check", "defaults", "servos"}) {
    root.Has(other);  // the mapping's sections (LoadCanMappingFile)
  }
  root.Finish();
  return c;
}

}  // namespace hgv::config
