#include "hgv/can/bus_factory.h"

#include <stdexcept>

#include "hgv/can/bitrate_bus.h"
#include "hgv/can/candump_log_bus.h"
#include "hgv/can/cannelloni_bus.h"
#include "hgv/can/cannelloni_spec.h"
#include "hgv/can/socketcan_bus.h"

namespace hgv::can {

namespace {

CannelloniOptions CannelloniOf(const BusConfig& bus) {
  try {
    return ParseCannelloniSpec(bus.interface);
  } catch (const std::invalid_argument& e) {
    throw CanBusError(std::string("bus.interface of backend cannelloni: ") + e.what());
  }
}

}  // namespace

std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation) {
  return MakeCanBus(bus, with_bitrate_emulation, "");
}

std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation,
                                   const std::string& candump_log,
                                   const std::string& log_interface) {
  std::unique_ptr<CanBus> b;
  if (bus.backend == "socketcan") {
    b = std::make_unique<SocketCanBus>(bus.interface);
  } else if (bus.backend == "cannelloni") {
    b = std::make_unique<CannelloniBus>(CannelloniOf(bus));
  } else {
    throw CanBusError("bus.backend '" + bus.backend +
                      "' cannot be made here (socketcan or cannelloni)");
  }
  // Innermost, so that the log holds what went on the wire and when, after any bit-rate delay.
  if (!candump_log.empty()) {
    b = std::make_unique<CandumpLogBus>(std::move(b), candump_log, log_interface);
  }
  if (with_bitrate_emulation && bus.bitrate_emulation_bps > 0) {
    b = std::make_unique<BitrateEmulatingBus>(std::move(b), bus.bitrate_emulation_bps);
  }
  return b;
}

bool CandumpCanWatch(const BusConfig& bus) { return bus.backend == "socketcan"; }

BusConfig PeerBusConfig(const BusConfig& bus) {
  if (bus.backend != "cannelloni") return bus;
  CannelloniOptions o = CannelloniOf(bus);
  std::swap(o.local_address, o.remote_address);
  std::swap(o.local_port, o.remote_port);
  // A wildcard local address cannot be sent to: the peer sends to loopback instead.
  if (o.remote_address == "0.0.0.0") o.remote_address = "127.0.0.1";
  BusConfig peer = bus;
  peer.interface = FormatCannelloniSpec(o);
  return peer;
}

std::string DescribeBus(const BusConfig& bus) { return bus.backend + " " + bus.interface; }

}  // namespace hgv::can
