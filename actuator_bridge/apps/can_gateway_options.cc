#include "can_gateway_options.h"

namespace hgv::can {

void AddGatewayOptions(CLI::App& app, GatewayOptions& o) {
  CLI::Option* plan = app.add_option("--plan", o.plan_file,
                                     "the launcher's run plan (split placement: its guest side)")
                          ->check(CLI::ExistingFile);
  CLI::Option* iface = app.add_option("-I,--interface", o.interface, "SocketCAN interface");
  CLI::Option* udp =
      app.add_option("--udp", o.udp, "cannelloni endpoint: local=IP:PORT,remote=IP:PORT");
  plan->excludes(iface)->excludes(udp);
  iface->needs(udp);
  udp->needs(iface);
  app.add_option("--stats-json", o.stats_file, "write the counters here on exit");
  app.add_option("--ready-file", o.ready_file, "write this file once both ends are open");
  app.add_option("--duration-s", o.duration_s, "stop after this long (0: until SIGINT/SIGTERM)");
  app.callback([&o] {
    if (o.plan_file.empty() && o.interface.empty()) {
      throw CLI::RequiredError("--plan, or --interface and --udp");
    }
  });
}

}  // namespace hgv::can
