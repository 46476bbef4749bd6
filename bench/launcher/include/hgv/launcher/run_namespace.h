#pragma once
// The split placement's network containment: the launcher moves itself into a new network
// namespace (unshare(CLONE_NEWNET)) before any DDS participant exists, so that it and every
// process it starts (participants, the user-mode-Linux guest) live there. In it: lo, and a tap
// with the host side's address (hgv/config/can_placement.h) that the guest takes as its eth0.
// The namespace has no other interface and no route out, so the guest's address is reachable only
// from inside it; it has no name and no mount holding it, so the kernel removes it, tap and all,
// when the run's last process exits, whichever way the run ends (done, Ctrl-C, a participant
// killed; children also get SIGTERM should the launcher itself die: child_process.cc).

#include <string>

namespace hgv::launcher {

inline constexpr const char* kSplitTapName = "hgvtap0";

// Enters the new namespace and sets up lo and the tap. Throws std::runtime_error saying what
// failed (not root, no /dev/net/tun, ip failed) and that nothing was started.
void EnterRunNetworkNamespace();

// This process's network namespace, as the kernel names it ("net:[4026532297]").
std::string CurrentNetworkNamespace();

}  // namespace hgv::launcher
