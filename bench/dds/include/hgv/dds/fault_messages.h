#pragma once
// Faults on the wire: the FaultSpec of idl/hgv_bench.idl to and from the actuator model's
// SurfaceFault (eq. (14) and its profiles), losslessly (doubles both sides, radians both sides).

#include <string>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/actuator/fault_profile.h"
#include "hgv/msg/hgv_bench.h"

namespace hgv::dds {

msg::FaultSpec ToMessage(const actuator::SurfaceFault& fault);

// Throws std::invalid_argument naming the field for a mode outside 0..3.
actuator::SurfaceFault FromMessage(const msg::FaultSpec& spec);

// The bridge's answer to a fault command: applies it to `injector` if it can and says what now
// acts on that surface, or why nothing changed. Beyond the injector's own checks a gain/bias
// fault must meet the scenario's bounds (lambda in (0, 1], |rho| <= pi rad), so that no command
// from the wire turns a finite surface command into a non-finite one. The ack's stamp is left to
// the caller.
msg::FaultAck ApplyFaultCommand(const msg::FaultCommand& command,
                                actuator::CommandFaultInjector& injector,
                                const std::string& injector_name);

// actuator::FaultModeName (the one table of fault-mode words): kept for the fault commander until
// it calls that directly.
const char* FaultModeName(actuator::FaultMode mode);

}  // namespace hgv::dds
