#pragma once
// hgv_can_gateway's app: a SocketCAN bus and a cannelloni UDP endpoint joined by CanGateway until
// SIGINT/SIGTERM (or --duration-s); the counters (frames each way, drops, malformed datagrams)
// go to stderr at exit and on SIGUSR1, and to --stats-json at exit. Like `cannelloni -I can0`
// with no batching timeout, so it serves a real bus on a real host as well as the guest's vcan0.

#include <nlohmann/json.hpp>

#include <memory>

#include "can_gateway.h"
#include "can_gateway_options.h"
#include "hgv/can/can_mapping.h"
#include "hgv/can/cannelloni_bus.h"

namespace hgv::can {

class GatewayApp {
 public:
  // Throws for a bad plan or endpoint (naming it).
  explicit GatewayApp(GatewayOptions options);
  // Returns the exit code (0). Throws CanBusError naming the side that cannot be opened.
  int Run();

 private:
  nlohmann::json CountersJson(const CanGateway& gateway) const;
  void PrintCounters(const CanGateway& gateway, const char* when) const;

  GatewayOptions options_;
  BusConfig can_side_;
  CannelloniOptions udp_side_;
  std::unique_ptr<CanBus> can_;
  std::unique_ptr<CannelloniBus> udp_;
};

}  // namespace hgv::can
