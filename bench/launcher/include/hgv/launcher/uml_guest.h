#pragma once
// Running the whole bench inside Debian's user-mode-linux kernel, for hosts whose kernel has no
// SocketCAN (shared/notes/vcan-anywhere.md): the guest mounts the host's root through hostfs, gets
// /dev/shm (Fast DDS shared memory) and lo (DDS over UDP), loads can/can-raw/can-dev/vcan, creates
// the interface, and runs this launcher again inside with --inside-uml. The guest's exit status is
// not the run's: the inner launcher's exit code is written to a file on the host's disk.

#include <string>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

// Boots the guest and runs `hil_launcher <plan.path> --out <out_dir> --inside-uml` in it (the
// inner launcher runs the host's plan as it is). Ctrl-C on the host asks the guest to stop
// through a stop file. The inner launcher's output is copied to this one's; the guest's console
// (the kernel's boot chatter) goes to <out_dir>/logs/. Returns the inner launcher's exit code.
int RunInsideUml(const config::RunPlan& plan, const std::string& out_dir);

}  // namespace hgv::launcher
