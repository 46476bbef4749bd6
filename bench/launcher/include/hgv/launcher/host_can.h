#pragma once
// Whether this machine has the CAN interface the bench needs: the one check every caller uses
// (the launcher's pre-run check, and the choice of where the CAN side runs), and that choice said
// in plain words.

#include <string>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

// True if the network interface exists here now (/sys/class/net/<interface>).
bool CanInterfaceExists(const std::string& interface);

// True if `interface` exists on this machine or could be created here (root and a vcan module).
bool HostHasCanInterface(const std::string& interface);

// bench.can.environment auto on this machine: host if it has (or can make) the interface, else
// split when running as root (the run's network namespace and tap need it), else all_in_guest.
bench::CanEnvironment ChooseCanEnvironment(const bench::BenchConfig& bench);

// Where CAN and DDS ran, in plain words: "CAN: vcan0 inside user-mode Linux, bridged over UDP
// (cannelloni format); DDS participants on the host".
std::string DescribeCanPath(const config::RunPlan& plan);

}  // namespace hgv::launcher
