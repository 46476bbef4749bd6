#pragma once
// What every user-mode-Linux guest of the bench starts with (shared/notes/vcan-anywhere.md), for
// both placements (the whole bench in the guest, uml_guest.h; only the CAN side, can_guest.h):
// the kernel's command line (the host's root through hostfs, the console on the launcher's log)
// and the top of the guest's init: proc and sys, lo up, the CAN modules in the order they need
// each other, and the bench's CAN interface up.

#include <ostream>
#include <string>
#include <vector>

#include "hgv/config/bench_config.h"

namespace hgv::launcher {

struct GuestBoot {
  bool shared_memory = false;  // /dev/shm for Fast DDS (DDS participants inside the guest)
  bool netem = false;          // sch_netem, and vcan with echo=1 so that tc netem acts on frames
};

// The init's first lines, up to and including `interface` being up.
void WriteGuestPreamble(std::ostream& init, const std::string& interface, const GuestBoot& boot);

// linux.uml with bench.uml's kernel and memory, PID 1 = `init`, then `extra` (e.g. eth0=...).
std::vector<std::string> GuestKernelArgv(const bench::BenchConfig::Uml& uml,
                                         const std::string& init,
                                         const std::vector<std::string>& extra = {});

}  // namespace hgv::launcher
