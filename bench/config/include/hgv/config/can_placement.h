#pragma once
// Where a run's CAN side is (bench.can.environment, decided into the plan), and what follows from
// it for the processes that read the plan.
//
// Split placement: the servos, candump and hgv_can_gateway run in user-mode Linux on a real vcan
// (bench.can.interface); the bridge, on the host, reaches the gateway over UDP in the cannelloni
// format. The link is a tap between the host side and the guest's eth0, inside a network namespace
// the launcher makes for the run: 10.231.0.1 (the host side, on that namespace's lo, routed to the
// guest through the tap) and 10.231.0.2/30 (the guest's eth0).
// These addresses exist only in that namespace, which has no other interface than lo and the tap
// and no route out of it, so nothing sent to them can reach any network, and the namespace (with
// the tap) disappears when the run's processes exit.

#include <string>

#include "hgv/can/can_mapping.h"
#include "hgv/config/run_plan.h"

namespace hgv::config {

inline constexpr const char* kSplitHostAddress = "10.231.0.1";
inline constexpr const char* kSplitGuestAddress = "10.231.0.2";
inline constexpr int kSplitPrefixLength = 30;
inline constexpr int kSplitHostPort = 20000;   // the bridge's end
inline constexpr int kSplitGuestPort = 20001;  // the gateway's end

// The bridge's end of the split link, as a cannelloni spec (the plan's can_mapping bus.interface).
std::string SplitBridgeLink();

// The bus the servos, candump and the gateway's CAN side are on: in split placement SocketCAN on
// bench.can.interface (inside the guest), else the plan's can_mapping bus (shared with the bridge).
can::BusConfig CanSideBus(const RunPlan& plan);

}  // namespace hgv::config
