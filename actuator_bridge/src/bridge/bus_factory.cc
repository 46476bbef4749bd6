#include "hgv/can/bus_factory.h"

#include "hgv/can/bitrate_bus.h"
#include "hgv/can/socketcan_bus.h"

namespace hgv::can {

std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation) {
  if (bus.backend != "socketcan") {
    throw CanBusError("bus.backend '" + bus.backend + "' cannot be made here (only socketcan)");
  }
  std::unique_ptr<CanBus> b = std::make_unique<SocketCanBus>(bus.interface);
  if (with_bitrate_emulation && bus.bitrate_emulation_bps > 0) {
    b = std::make_unique<BitrateEmulatingBus>(std::move(b), bus.bitrate_emulation_bps);
  }
  return b;
}

}  // namespace hgv::can
