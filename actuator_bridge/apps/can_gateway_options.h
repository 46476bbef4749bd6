#pragma once
// hgv_can_gateway's command line: the two ends (a run plan's guest side, or a CAN interface and a
// cannelloni UDP endpoint given by hand) and what to write (counters, ready file).

#include "hgv/cmdline/app.h"

#include <string>

namespace hgv::can {

struct GatewayOptions {
  // Either the launcher's run plan (split placement: CAN side bench.can.interface, UDP the
  // gateway's end of the plan's link), or both of interface and udp.
  std::string plan_file;
  std::string interface;  // SocketCAN interface (vcan0, can0)
  std::string udp;        // "local=IP:PORT,remote=IP:PORT" (cannelloni_spec.h), no batching
  std::string stats_file, ready_file;
  double duration_s = 0.0;  // 0: until SIGINT/SIGTERM
};

void AddGatewayOptions(cmdline::App& app, GatewayOptions& options);

}  // namespace hgv::can
