// hgv_cannelloni_ping: CAN ping-pong over cannelloni/UDP (or SocketCAN), round trip timed with the
// latency histogram.
//   self: ping and pong in one process on 127.0.0.1 (two sockets, a pong thread)
//   ping: --remote-port P --local-port Q against a pong (or a cannelloni gateway + echo) elsewhere
//   pong: answer pings
// --backend socketcan --interface vcan0 runs the same over SocketCAN (self mode: two sockets).

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>
#include <thread>

#include "hgv/can/cannelloni_bus.h"
#include "hgv/can/cannelloni_spec.h"
#include "hgv/can/socketcan_bus.h"
#include "can_ping.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/process_setup.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) {
  g_stop = true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"CAN ping-pong round trip over cannelloni (UDP) or SocketCAN"};
  std::string mode = "self";
  std::string backend = "cannelloni";
  std::string interface = "vcan0";
  hgv::can::CannelloniOptions udp;
  udp.local_address = "127.0.0.1";
  udp.local_port = 0;
  udp.remote_port = 20001;
  hgv::realtime::CanPingOptions ping;
  double timeout_ms = 100.0;
  std::string json_path;
  hgv::realtime::RealtimeOptions rt;
  rt.lock_memory = false;
  app.add_option("--mode", mode, "self | ping | pong")
      ->check(CLI::IsMember({"self", "ping", "pong"}));
  app.add_option("--backend", backend, "cannelloni | socketcan")
      ->check(CLI::IsMember({"cannelloni", "socketcan"}));
  app.add_option("--interface", interface, "SocketCAN interface");
  app.add_option("--local-address", udp.local_address, "cannelloni: local IPv4");
  app.add_option("--local-port", udp.local_port, "cannelloni: local UDP port (0: any)");
  app.add_option("--remote-address", udp.remote_address, "cannelloni: remote IPv4");
  app.add_option("--remote-port", udp.remote_port, "cannelloni: remote UDP port");
  std::string spec;
  app.add_option("--spec", spec, "cannelloni: local=IP:PORT,remote=IP:PORT[,batch=N] (overrides)");
  app.add_option("--count", ping.count, "timed pings");
  app.add_option("--warmup", ping.warmup, "untimed pings first");
  app.add_option("--rate", ping.rate_hz, "pings per second on absolute deadlines (0: flat out)");
  app.add_option("--timeout-ms", timeout_ms, "a ping unanswered this long is lost");
  app.add_option("--ping-id", ping.ping_id, "CAN id of the ping");
  app.add_option("--pong-id", ping.pong_id, "CAN id of the answer");
  app.add_option("--json", json_path, "write the figures as JSON here");
  app.add_option("--fifo", rt.fifo_priority, "SCHED_FIFO priority (0: off; threads inherit it)");
  app.add_flag("--mlock", rt.lock_memory, "lock memory");
  CLI11_PARSE(app, argc, argv);
  ping.timeout_ns = static_cast<int64_t>(timeout_ms * 1e6);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);

  try {
    if (!spec.empty()) udp = hgv::can::ParseCannelloniSpec(spec);
    std::cout << "real-time set-up: " << hgv::realtime::ApplyRealtimeOptions(rt).Summary() << "\n";
    auto make = [&](const hgv::can::CannelloniOptions& o) -> std::unique_ptr<hgv::can::CanBus> {
      if (backend == "socketcan") return std::make_unique<hgv::can::SocketCanBus>(interface);
      return std::make_unique<hgv::can::CannelloniBus>(o);
    };
    if (mode == "pong") {
      auto bus = make(udp);
      bus->Open();
      std::cout << "pong on " << bus->name() << "\n";
      const uint64_t n = hgv::realtime::RunCanPong(*bus, ping, g_stop);
      std::cout << n << " pongs\n";
      return 0;
    }
    std::unique_ptr<hgv::can::CanBus> pinger = make(udp);
    std::unique_ptr<hgv::can::CanBus> ponger;
    std::thread pong_thread;
    std::atomic<bool> stop_pong{false};
    pinger->Open();
    if (mode == "self") {
      hgv::can::CannelloniOptions other = udp;
      other.local_port = 0;
      ponger = make(other);
      ponger->Open();
      if (auto* a = dynamic_cast<hgv::can::CannelloniBus*>(pinger.get())) {
        auto* b = dynamic_cast<hgv::can::CannelloniBus*>(ponger.get());
        a->SetRemote(udp.local_address, b->bound_port());
        b->SetRemote(udp.local_address, a->bound_port());
      }
      pong_thread = std::thread([&] { hgv::realtime::RunCanPong(*ponger, ping, stop_pong); });
    }
    std::cout << "ping on " << pinger->name() << ": " << ping.count << " pings at " << ping.rate_hz
              << " Hz\n";
    const hgv::realtime::CanPingResult r = hgv::realtime::RunCanPing(*pinger, ping);
    stop_pong = true;
    if (pong_thread.joinable()) pong_thread.join();
    hgv::realtime::PrintSummaryHeader(std::cout);
    hgv::realtime::PrintSummaryRow(std::cout, "CAN round trip (user space)", r.rtt);
    hgv::realtime::PrintSummaryRow(std::cout, "CAN round trip (kernel rx stamp)", r.rtt_kernel);
    std::cout << "sent " << r.sent << ", lost " << r.lost << ", stray " << r.stray
              << ", write failures " << r.write_failures << "\n";
    if (!json_path.empty()) {
      nlohmann::json j;
      j["backend"] = pinger->name();
      j["rate_hz"] = ping.rate_hz;
      j["rtt_us"] = hgv::realtime::SummaryJsonUs(r.rtt);
      j["rtt_kernel_us"] = hgv::realtime::SummaryJsonUs(r.rtt_kernel);
      j["sent"] = r.sent;
      j["lost"] = r.lost;
      j["stray"] = r.stray;
      hgv::realtime::WriteJsonFile(json_path, j);
    }
    return r.lost == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "hgv_cannelloni_ping: " << e.what() << "\n";
    return 1;
  }
}
