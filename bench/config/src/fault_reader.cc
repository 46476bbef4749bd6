#include "hgv/config/fault_reader.h"

#include "hgv/units.h"

namespace hgv::config {

const EnumTable<actuator::FaultMode> kFaultModes({actuator::FaultMode::kNone,
                                                  actuator::FaultMode::kGainBias,
                                                  actuator::FaultMode::kStuck,
                                                  actuator::FaultMode::kFloating},
                                                 actuator::FaultModeName);

namespace {

actuator::PiecewiseRamp ReadRamp(YamlReader m, double scale) {
  actuator::PiecewiseRamp r;
  r.before = m.Number("before") * scale;
  r.start_value = m.Number("start") * scale;
  r.end_value = m.Number("end") * scale;
  r.t_start_s = m.Number("t_start_s");
  r.t_end_s = m.Number("t_end_s");
  if (r.t_end_s < r.t_start_s) m.Fail("t_end_s", "must be >= t_start_s");
  m.Finish();
  return r;
}

}  // namespace

actuator::SurfaceFault ReadFault(YamlReader m) {
  actuator::SurfaceFault f;
  f.mode = m.Enum("mode", kFaultModes);
  switch (f.mode) {
    case actuator::FaultMode::kNone:
      break;
    case actuator::FaultMode::kGainBias:
      f.gain = ReadRamp(m.Map("gain"), 1.0);
      f.bias_rad = ReadRamp(m.Map("bias_deg"), kDegToRad);
      for (double g : {f.gain.before, f.gain.start_value, f.gain.end_value}) {
        if (!(g > 0.0 && g <= 1.0)) m.Fail("gain", "lambda must lie in (0, 1] (eq. 14)");
      }
      break;
    case actuator::FaultMode::kStuck:
      f.t_start_s = m.Number("t_start_s");
      if (m.Has("position_deg")) {
        f.stuck_at_given_position = true;
        f.stuck_position_rad = m.Number("position_deg") * kDegToRad;
      }
      break;
    case actuator::FaultMode::kFloating:
      f.t_start_s = m.Number("t_start_s");
      f.floating_time_constant_s = m.PositiveNumber("time_constant_s");
      break;
  }
  m.Finish();
  return f;
}

}  // namespace hgv::config
