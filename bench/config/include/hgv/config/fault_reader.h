#pragma once
// The one reader of a surface fault (eq. (14)), used by the scenario's `faults:` and by the servo
// emulator's fault profiles, so that both accept the same keys with the same checks:
//   mode: none
//   mode: gain_bias   gain: RAMP      bias_deg: RAMP       (lambda in (0, 1], eq. (14))
//   mode: stuck       t_start_s: T    [position_deg: P]    (absent: stuck where it is)
//   mode: floating    t_start_s: T    time_constant_s: TAU
// RAMP = {before, start, end, t_start_s, t_end_s}, every key required.

#include "hgv/actuator/fault_profile.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/yaml_reader.h"

namespace hgv::config {

extern const EnumTable<actuator::FaultMode> kFaultModes;  // none, gain_bias, stuck, floating

// Reads and finishes the mapping `m`. Throws ConfigError.
actuator::SurfaceFault ReadFault(YamlReader m);

}  // namespace hgv::config
