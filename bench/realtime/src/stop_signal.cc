#include "hgv/realtime/stop_signal.h"

#include <csignal>

namespace hgv::realtime {

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
void OnStopSignal(int) {
  g_stop = true;
}
}  // namespace

void InstallStopSignals() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool StopSignalled() {
  return g_stop.load();
}

const std::atomic<bool>& StopFlag() {
  return g_stop;
}

}  // namespace hgv::realtime
