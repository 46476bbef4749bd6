// hgv_can_gateway: every CAN frame both ways between a SocketCAN interface and a cannelloni UDP
// endpoint, at once (can_gateway_app.h). The split placement's guest runs it on vcan0 (--plan);
// on a real host `hgv_can_gateway -I can0 --udp local=...,remote=...` serves a bus the way
// `cannelloni -I can0` does.
#include "hgv/cmdline/app.h"

#include <iostream>

#include "can_gateway_app.h"
#include "can_gateway_options.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{
      "CAN <-> UDP gateway in the cannelloni format (see actuator_bridge/README.md)"};
  hgv::can::GatewayOptions options;
  hgv::can::AddGatewayOptions(app, options);
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    hgv::can::GatewayApp gateway(options);
    return gateway.Run();
  } catch (const std::exception& e) {
    std::cerr << "hgv_can_gateway: " << e.what() << "\n";
    return 1;
  }
}
