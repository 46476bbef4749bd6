#include "can_gateway_app.h"

#include <signal.h>

#include <atomic>
#include <fstream>
#include <iostream>
#include <thread>

#include "hgv/can/bus_factory.h"
#include "hgv/can/cannelloni_spec.h"
#include "hgv/config/can_placement.h"
#include "hgv/config/run_plan.h"
#include "hgv/realtime/stop_signal.h"

namespace hgv::can {

namespace {

std::atomic<bool> g_counters_requested{false};

void OnCountersRequest(int) {
  g_counters_requested = true;
}

void InstallCountersRequest() {
  struct sigaction sa {};
  sa.sa_handler = OnCountersRequest;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGUSR1, &sa, nullptr);
}

nlohmann::json DirectionJson(const GatewayDirectionCounters& c) {
  return {{"frames", c.frames},
          {"dropped", c.dropped},
          {"bus_errors", c.bus_errors},
          {"read_errors", c.read_errors}};
}

}  // namespace

GatewayApp::GatewayApp(GatewayOptions options) : options_(std::move(options)) {
  std::string udp = options_.udp;
  if (!options_.plan_file.empty()) {
    const config::RunPlan plan = config::LoadRunPlan(options_.plan_file);
    if (plan.bench.can.environment != bench::CanEnvironment::kSplit) {
      throw std::invalid_argument(options_.plan_file +
                                  ": bench.can.environment is not split: no gateway in this run");
    }
    can_side_ = config::CanSideBus(plan);
    udp = PeerBusConfig(plan.mapping.bus).interface;  // the bridge's link, seen from here
  } else {
    can_side_.backend = "socketcan";
    can_side_.interface = options_.interface;
  }
  udp_side_ = ParseCannelloniSpec(udp);
  if (udp_side_.max_frames_per_datagram != 1) {
    throw std::invalid_argument("--udp '" + udp +
                                "': no batch= here: the gateway sends every frame at once");
  }
}

int GatewayApp::Run() {
  can_ = MakeCanBus(can_side_, /*with_bitrate_emulation=*/false);
  can_->Open();
  udp_ = std::make_unique<CannelloniBus>(udp_side_);
  udp_->Open();
  realtime::InstallStopSignals();
  InstallCountersRequest();
  CanGateway gateway(*can_, *udp_);
  gateway.Start();
  std::cerr << "hgv_can_gateway: " << can_->name() << " <-> " << udp_->name() << "\n";
  if (!options_.ready_file.empty()) std::ofstream(options_.ready_file) << "ready\n";
  const auto end =
      std::chrono::steady_clock::now() +
      std::chrono::duration<double>(options_.duration_s > 0 ? options_.duration_s : 1e9);
  // The main thread only waits: the frames go through the gateway's own two threads.
  while (!realtime::StopSignalled() && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (g_counters_requested.exchange(false)) PrintCounters(gateway, "on request");
  }
  gateway.Stop();
  PrintCounters(gateway, "at exit");
  if (!options_.stats_file.empty()) {
    std::ofstream(options_.stats_file) << CountersJson(gateway).dump(2) << "\n";
  }
  udp_->Close();
  can_->Close();
  return 0;
}

nlohmann::json GatewayApp::CountersJson(const CanGateway& gateway) const {
  const GatewayCounters c = gateway.counters();
  const CannelloniStats& u = udp_->cannelloni_stats();
  return {{"can", can_->name()},
          {"udp", udp_->name()},
          {"can_to_udp", DirectionJson(c.can_to_udp)},
          {"udp_to_can", DirectionJson(c.udp_to_can)},
          {"datagrams",
           {{"received", u.datagrams_received},
            {"sent", u.datagrams_sent},
            {"malformed", u.datagrams_malformed},
            {"foreign", u.datagrams_foreign},
            {"sequence_breaks", u.sequence_breaks}}}};
}

void GatewayApp::PrintCounters(const CanGateway& gateway, const char* when) const {
  const GatewayCounters c = gateway.counters();
  const CannelloniStats& u = udp_->cannelloni_stats();
  std::cerr << "hgv_can_gateway counters " << when << ": CAN->UDP " << c.can_to_udp.frames
            << " frames (" << c.can_to_udp.dropped << " dropped, " << c.can_to_udp.bus_errors
            << " error frames), UDP->CAN " << c.udp_to_can.frames << " frames ("
            << c.udp_to_can.dropped << " dropped), datagrams malformed " << u.datagrams_malformed
            << ", foreign " << u.datagrams_foreign << ", sequence breaks " << u.sequence_breaks
            << "\n"
            << std::flush;
}

}  // namespace hgv::can
