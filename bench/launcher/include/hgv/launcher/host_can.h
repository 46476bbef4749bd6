#pragma once
// Whether this machine has the CAN interface the bench needs: the one check every caller uses
// (the launcher's pre-run check, and the choice between the host and the user-mode-Linux guest).

#include <string>

namespace hgv::launcher {

// True if the network interface exists here now (/sys/class/net/<interface>).
bool CanInterfaceExists(const std::string& interface);

// True if `interface` exists on this machine or could be created here (root and a vcan module).
bool HostHasCanInterface(const std::string& interface);

}  // namespace hgv::launcher
