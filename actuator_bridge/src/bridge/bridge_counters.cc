#include "hgv/can/bridge_counters.h"

namespace hgv::can {

uint64_t SurfaceCounters::RejectedTotal() const {
  uint64_t n = 0;
  for (uint64_t r : rejected) n += r;
  return n;
}

uint64_t BridgeCounters::Rejected(RejectReason reason) const {
  uint64_t n = 0;
  for (const SurfaceCounters& s : surfaces) n += s.rejected[static_cast<int>(reason)];
  return n;
}

uint64_t BridgeCounters::RejectedTotal() const {
  uint64_t n = 0;
  for (const SurfaceCounters& s : surfaces) n += s.RejectedTotal();
  return n;
}

}  // namespace hgv::can
