#pragma once
// A cannelloni endpoint pair as one config string, so that a bus config's `interface` can name it
// the way it names vcan0 for SocketCAN:
//   "local=127.0.0.1:20000,remote=127.0.0.1:20001[,batch=4][,any_source=1]"
// Keys in any order; local and remote are required; numeric IPv4 only.

#include <string>

#include "hgv/can/cannelloni_bus.h"

namespace hgv::can {

// Throws std::invalid_argument quoting the spec and naming the bad or missing part.
CannelloniOptions ParseCannelloniSpec(const std::string& spec);
std::string FormatCannelloniSpec(const CannelloniOptions& options);

}  // namespace hgv::can
