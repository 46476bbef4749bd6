#include "can_gateway_options.h"

namespace hgv::can {

void AddGatewayOptions(cmdline::App& app, GatewayOptions& o) {
  cmdline::Option plan = app.AddOption("--plan", o.plan_file,
                                       "the launcher's run plan (split placement: its guest side)")
                             .Check(cmdline::Check::ExistingFile());
  cmdline::Option iface = app.AddOption("-I,--interface", o.interface, "SocketCAN interface");
  cmdline::Option udp =
      app.AddOption("--udp", o.udp, "cannelloni endpoint: local=IP:PORT,remote=IP:PORT");
  plan.Excludes(iface).Excludes(udp);
  iface.Needs(udp);
  udp.Needs(iface);
  app.AddOption("--stats-json", o.stats_file, "write the counters here on exit");
  app.AddOption("--ready-file", o.ready_file, "write this file once both ends are open");
  app.AddOption("--duration-s", o.duration_s, "stop after this long (0: until SIGINT/SIGTERM)");
  app.Callback([&o] {
    if (o.plan_file.empty() && o.interface.empty()) {
      throw cmdline::RequiredError("--plan, or --interface and --udp");
    }
  });
}

}  // namespace hgv::can
