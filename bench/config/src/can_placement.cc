#include "hgv/config/can_placement.h"

namespace hgv::config {

std::string SplitBridgeLink() {
  return std::string("local=") + kSplitHostAddress + ":" + std::to_string(kSplitHostPort) +
         ",remote=" + kSplitGuestAddress + ":" + std::to_string(kSplitGuestPort);
}

can::BusConfig CanSideBus(const RunPlan& plan) {
  can::BusConfig bus = plan.mapping.bus;
  if (plan.bench.can.environment == bench::CanEnvironment::kSplit) {
    bus.backend = plan.bench.can.backend;  // socketcan (checked by the bench config)
    bus.interface = plan.bench.can.interface;
  }
  return bus;
}

}  // namespace hgv::config
