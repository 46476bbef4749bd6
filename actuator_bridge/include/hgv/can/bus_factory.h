#pragma once
// Makes the bus that the config names, so that a real servo on can0 replaces the emulator on
// vcan0 by config alone.

#include <memory>

#include "hgv/can/can_bus.h"
#include "hgv/can/can_mapping.h"

namespace hgv::can {

// backend "socketcan": SocketCanBus on bus.interface. "memory" is for tests and is made there.
// `with_bitrate_emulation` wraps it in BitrateEmulatingBus when bus.bitrate_emulation_bps > 0.
std::unique_ptr<CanBus> MakeCanBus(const BusConfig& bus, bool with_bitrate_emulation);

}  // namespace hgv::can
