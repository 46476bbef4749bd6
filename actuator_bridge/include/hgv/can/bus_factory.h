#pragma once
// Makes the bus that the config names, so that a real servo on can0 replaces the emulator on
// vcan0, or a host without SocketCAN runs the whole bench over UDP, by config alone.

#include <memory>
#include <string>

#include "hgv/can/can_bus.h"
#include "hgv/can/can_mapping.h"

namespace hgv::can {

// backend "socketcan": SocketCanBus on bus.interface. "cannelloni": CannelloniBus with the
// endpoints of bus.interface ("local=IP:PORT,remote=IP:PORT[,batch=N]", cannelloni_spec.h).
// "memory" is for tests and is made there. `with_bitrate_emulation` wraps the bus in
// BitrateEmulatingBus when bus.bitrate_emulation_bps > 0. Throws CanBusError naming the backend
// or the bad spec.
std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation);

// As above, and the frames on the wire recorded as a `candump -L` log at candump_log, with
// `log_interface` as the interface name in its lines: for backends candump cannot watch
// (cannelloni). An empty candump_log records nothing.
std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation,
                                   const std::string& candump_log,
                                   const std::string& log_interface = "can0");

// Whether candump can watch this bus on this host (a SocketCAN interface).
bool CandumpCanWatch(const BusConfig& bus);

// The config of the other end of the same link: cannelloni with local and remote swapped (the
// servo emulator's view of the bridge's link); any other backend unchanged (a shared bus).
BusConfig PeerBusConfig(const BusConfig& bus);

// One line for a run's results: "socketcan vcan0", "cannelloni local=...,remote=...".
std::string DescribeBus(const BusConfig& bus);

}  // namespace hgv::can
