#pragma once
// The process-wide stop request: SIGINT (Ctrl-C) and SIGTERM set one flag that loops poll, so a
// process ends its run cleanly (records kept, participants stopped) instead of dying mid-write.
// Every bench process installs this one handler.

#include <atomic>

namespace hgv::realtime {

// Installs the SIGINT/SIGTERM handlers (sigaction) that set the flag.
void InstallStopSignals();
// True once SIGINT or SIGTERM arrived.
bool StopSignalled();
// The flag itself, for loops that take a std::atomic<bool> stop.
const std::atomic<bool>& StopFlag();

}  // namespace hgv::realtime
