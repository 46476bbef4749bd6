// hgv_cannelloni_ping: CAN ping-pong over cannelloni/UDP (or SocketCAN), round trip timed with the
// latency histogram.
//   self: ping and pong in one process on 127.0.0.1 (two sockets, a pong thread)
//   ping: --remote-port P --local-port Q against a pong (or a cannelloni gateway + echo) elsewhere
//   pong: answer pings
// --backend socketcan --interface vcan0 runs the same over SocketCAN (self mode: two sockets).

#include <atomic>
#include <iostream>
#include <memory>
#include <thread>
#include "hgv/cmdline/app.h"

#include "can_ping.h"
#include "hgv/can/cannelloni_bus.h"
#include "hgv/can/cannelloni_spec.h"
#include "hgv/can/socketcan_bus.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/process_setup.h"
#include "hgv/realtime/stop_signal.h"

namespace {

struct CanPingToolOptions {
  std::string mode = "self";  // self | ping | pong
  std::string backend = "cannelloni";
  std::string interface = "vcan0";
  std::string spec;  // cannelloni spec string; overrides `udp`
  hgv::can::CannelloniOptions udp;
  hgv::realtime::CanPingOptions ping;
  double timeout_ms = 100.0;
  std::string json_path;
  hgv::realtime::RealtimeOptions rt;
  CanPingToolOptions() {
    udp.local_address = "127.0.0.1";
    udp.local_port = 0;
    udp.remote_port = 20001;
    rt.lock_memory = false;
  }
};

class CanPingTool {
 public:
  explicit CanPingTool(CanPingToolOptions o) : o_(std::move(o)) {}

  int Run() {
    o_.ping.timeout_ns = static_cast<int64_t>(o_.timeout_ms * 1e6);
    if (!o_.spec.empty()) o_.udp = hgv::can::ParseCannelloniSpec(o_.spec);
    std::cout << "real-time set-up: " << hgv::realtime::ApplyRealtimeOptions(o_.rt).Summary()
              << "\n";
    if (o_.mode == "pong") return Pong();
    return Ping();
  }

 private:
  std::unique_ptr<hgv::can::CanBus> Make(const hgv::can::CannelloniOptions& udp) const {
    if (o_.backend == "socketcan") return std::make_unique<hgv::can::SocketCanBus>(o_.interface);
    return std::make_unique<hgv::can::CannelloniBus>(udp);
  }

  int Pong() {
    auto bus = Make(o_.udp);
    bus->Open();
    std::cout << "pong on " << bus->name() << "\n";
    const uint64_t n = hgv::realtime::RunCanPong(*bus, o_.ping, hgv::realtime::StopFlag());
    std::cout << n << " pongs\n";
    return 0;
  }

  // Self mode: a second socket answers in a thread, both ends on this host.
  int Ping() {
    std::unique_ptr<hgv::can::CanBus> pinger = Make(o_.udp);
    std::unique_ptr<hgv::can::CanBus> ponger;
    std::thread pong_thread;
    std::atomic<bool> stop_pong{false};
    pinger->Open();
    if (o_.mode == "self") {
      hgv::can::CannelloniOptions other = o_.udp;
      other.local_port = 0;
      ponger = Make(other);
      ponger->Open();
      if (auto* a = dynamic_cast<hgv::can::CannelloniBus*>(pinger.get())) {
        auto* b = dynamic_cast<hgv::can::CannelloniBus*>(ponger.get());
        a->SetRemote(o_.udp.local_address, b->bound_port());
        b->SetRemote(o_.udp.local_address, a->bound_port());
      }
      pong_thread = std::thread([&] { hgv::realtime::RunCanPong(*ponger, o_.ping, stop_pong); });
    }
    std::cout << "ping on " << pinger->name() << ": " << o_.ping.count << " pings at "
              << o_.ping.rate_hz << " Hz\n";
    const hgv::realtime::CanPingResult r = hgv::realtime::RunCanPing(*pinger, o_.ping);
    stop_pong = true;
    if (pong_thread.joinable()) pong_thread.join();
    Report(pinger->name(), r);
    return r.lost == 0 ? 0 : 2;
  }

  void Report(const std::string& backend, const hgv::realtime::CanPingResult& r) const {
    hgv::realtime::PrintSummaryHeader(std::cout);
    hgv::realtime::PrintSummaryRow(std::cout, "CAN round trip (user space)", r.rtt);
    hgv::realtime::PrintSummaryRow(std::cout, "CAN round trip (kernel rx stamp)", r.rtt_kernel);
    std::cout << "sent " << r.sent << ", lost " << r.lost << ", stray " << r.stray
              << ", write failures " << r.write_failures << "\n";
    if (o_.json_path.empty()) return;
    nlohmann::json j;
    j["backend"] = backend;
    j["rate_hz"] = o_.ping.rate_hz;
    j["rtt_us"] = hgv::realtime::SummaryJsonUs(r.rtt);
    j["rtt_kernel_us"] = hgv::realtime::SummaryJsonUs(r.rtt_kernel);
    j["sent"] = r.sent;
    j["lost"] = r.lost;
    j["stray"] = r.stray;
    hgv::realtime::WriteJsonFile(o_.json_path, j);
  }

  CanPingToolOptions o_;
};

}  // namespace

int main(int argc, char** argv) {
  hgv::cmdline::App app{"CAN ping-pong round trip over cannelloni (UDP) or SocketCAN"};
  CanPingToolOptions o;
  app.AddOption("--mode", o.mode, "self | ping | pong")
      .Check(hgv::cmdline::Check::IsMember({"self", "ping", "pong"}));
  app.AddOption("--backend", o.backend, "cannelloni | socketcan")
      .Check(hgv::cmdline::Check::IsMember({"cannelloni", "socketcan"}));
  app.AddOption("--interface", o.interface, "SocketCAN interface");
  app.AddOption("--local-address", o.udp.local_address, "cannelloni: local IPv4");
  app.AddOption("--local-port", o.udp.local_port, "cannelloni: local UDP port (0: any)");
  app.AddOption("--remote-address", o.udp.remote_address, "cannelloni: remote IPv4");
  app.AddOption("--remote-port", o.udp.remote_port, "cannelloni: remote UDP port");
  app.AddOption("--spec", o.spec, "cannelloni: local=IP:PORT,remote=IP:PORT[,batch=N] (overrides)");
  app.AddOption("--count", o.ping.count, "timed pings");
  app.AddOption("--warmup", o.ping.warmup, "untimed pings first");
  app.AddOption("--rate", o.ping.rate_hz, "pings per second on absolute deadlines (0: flat out)");
  app.AddOption("--timeout-ms", o.timeout_ms, "a ping unanswered this long is lost");
  app.AddOption("--ping-id", o.ping.ping_id, "CAN id of the ping");
  app.AddOption("--pong-id", o.ping.pong_id, "CAN id of the answer");
  app.AddOption("--json", o.json_path, "write the figures as JSON here");
  app.AddOption("--fifo", o.rt.fifo_priority, "SCHED_FIFO priority (0: off; threads inherit it)");
  app.AddFlag("--mlock", o.rt.lock_memory, "lock memory");
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  hgv::realtime::InstallStopSignals();
  try {
    return CanPingTool(std::move(o)).Run();
  } catch (const std::exception& e) {
    std::cerr << "hgv_cannelloni_ping: " << e.what() << "\n";
    return 1;
  }
}
