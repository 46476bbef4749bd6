#pragma once
// A TAP device for the link emulator: a network interface whose frames this process reads and
// writes. It exists while the returned descriptor is open (not persistent), so it vanishes with
// the emulator however that ends.

#include <string>

namespace hgv::link {

// Opens /dev/net/tun as TAP `name` (no packet info header, non-blocking, close-on-exec). With
// netns (a /proc/<pid>/ns/net path) the device is made in that network namespace: the process
// enters it, opens the device and returns to its own namespace (the descriptor keeps the device
// where it was made). Throws std::runtime_error naming the device and the call that failed.
int OpenTap(const std::string& name, const std::string& netns = "");

}  // namespace hgv::link
