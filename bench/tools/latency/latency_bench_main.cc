// hil_latency_bench (./bench/hil bench latency): on this machine, in one run, the bare Fast DDS
// ping-pong with the bench's QoS, the bare CAN ping-pong on the bench's CAN backend, and the
// bench's closed loop in real time (hil_launcher on the real-time scenario); prints each one's
// p50 and p99 and the ratio of the loop to the sum of its bare hops (bench_figures.h). The pong
// sides run as separate processes (this program, --role dds-pong / can-pong).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "hgv/config/bench_config.h"
#include "bench_figures.h"
#include "hgv/launcher/child_process.h"
#include "dds_ping.h"
#include "hgv/config/scenario_config.h"
#include "hgv/can/bus_factory.h"
#include "can_ping.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/process_setup.h"

namespace fs = std::filesystem;
using hgv::latency::Percentiles;

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

Percentiles Us(const hgv::realtime::LatencyHistogram& h) {
  return {h.ValueAtPercentile(50) / 1e3, h.ValueAtPercentile(99) / 1e3};
}

std::string Stamp() {
  char s[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(s, sizeof s, "%Y%m%d-%H%M%S", std::localtime(&now));
  return s;
}

// The scenario for the loop part: the given real-time scenario, one controller, `seconds` long,
// its bench files as absolute paths (the copy lives in the output folder).
std::string WriteLoopConfig(const hgv::bench::ScenarioConfig& config,
                            const hgv::bench::BenchConfig& bench, double seconds,
                            const std::string& out_dir) {
  YAML::Node root;  // only the differences: the copy extends the given file
  root["extends"] = std::filesystem::absolute(config.source_path).string();
  root["scenario"]["duration_s"] = seconds;
  YAML::Node controllers(YAML::NodeType::Sequence);
  controllers.push_back("proposed");
  root["controllers"] = controllers;
  root["bench"]["dds"]["qos_profiles"] = bench.dds.qos_profiles;
  root["bench"]["can"]["mapping"] = bench.can.mapping;
  const std::string path = out_dir + "/loop_config.yaml";
  YAML::Emitter e;
  e << root;
  std::ofstream(path) << "# hil_latency_bench: " << config.source_path << ", " << seconds
                      << " s, proposed controller only\n"
                      << e.c_str() << "\n";
  return path;
}

int RolePong(const std::string& role, const hgv::latency::DdsPingOptions& dds,
             const std::string& can_spec) {
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  hgv::realtime::RealtimeOptions rt;
  hgv::realtime::ApplyRealtimeOptions(rt);
  if (role == "dds-pong") {
    std::cerr << "dds pong: " << hgv::latency::RunDdsPong(dds, g_stop) << " answers\n";
    return 0;
  }
  hgv::can::BusConfig bus;
  bus.backend = can_spec.rfind("local=", 0) == 0 ? "cannelloni" : "socketcan";
  bus.interface = can_spec;
  auto b = hgv::can::MakeCanBus(bus, false);
  b->Open();
  std::cerr << "can pong on " << b->name() << ": "
            << hgv::realtime::RunCanPong(*b, hgv::realtime::CanPingOptions{}, g_stop)
            << " answers\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"HGV bench latency benchmark: bare DDS, bare CAN, the bench's real-time loop"};
  std::string config_path = "config/paper-realtime.yaml";
  std::string out;
  double loop_seconds = 30.0;
  uint64_t count = 10000;
  bool skip_loop = false;
  std::string role;
  std::string can_spec;
  hgv::latency::DdsPingOptions dds;
  app.add_option("config", config_path, "real-time scenario (default config/paper-realtime.yaml)");
  app.add_option("--out", out, "output folder (default runs/latency-bench-<time>/)");
  app.add_option("--loop-seconds", loop_seconds, "closed loop duration (s)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--count", count, "timed pings of each bare ping-pong (at the plant's rate)")
      ->check(CLI::Range(uint64_t{100}, uint64_t{10'000'000}));
  app.add_flag("--skip-loop", skip_loop, "bare ping-pongs only");
  app.add_option("--role", role, "internal: dds-pong | can-pong")->group("");
  app.add_option("--qos", dds.qos_file, "internal")->group("");
  app.add_option("--participant-profile", dds.participant_profile, "internal")->group("");
  app.add_option("--domain", dds.domain_id, "internal")->group("");
  app.add_option("--can-spec", can_spec, "internal")->group("");
  CLI11_PARSE(app, argc, argv);

  try {
    if (!role.empty()) return RolePong(role, dds, can_spec);

    const hgv::bench::ScenarioConfig config = hgv::bench::LoadScenarioConfig(config_path);
    const hgv::bench::BenchConfig bench = hgv::bench::ParseBenchConfig(config);
    // The bench's CAN backend as the scenario names it; cannelloni "auto": a link on 127.0.0.1
    // with ports from this process's pid (the launcher picks its own for the loop part).
    hgv::can::BusConfig bus;
    bus.backend = bench.can.backend;
    bus.interface = bench.can.interface;
    if (bus.backend == "cannelloni" && bus.interface == "auto") {
      const int base = 30000 + static_cast<int>(getpid() % 5000) * 2;
      bus.interface = "local=127.0.0.1:" + std::to_string(base) +
                      ",remote=127.0.0.1:" + std::to_string(base + 1);
    }
    const double rate_hz = 1.0 / config.steps.plant_step_s;
    if (out.empty()) out = "runs/latency-bench-" + Stamp();
    fs::create_directories(out + "/logs");
    std::signal(SIGINT, OnSignal);

    const hgv::realtime::RealtimeReport rt =
        hgv::realtime::ApplyRealtimeOptions(hgv::realtime::RealtimeOptions{});
    std::cout << "latency benchmark on this host, " << rate_hz << " Hz; real-time set-up: "
              << rt.Summary() << "\n" << std::flush;
    nlohmann::json result;
    result["host"] = "host";
    result["rate_hz"] = rate_hz;
    result["can_backend"] = hgv::can::DescribeBus(bus);
    result["qos_profiles"] = bench.dds.qos_profiles;

    // 1. Bare DDS ping-pong.
    dds.qos_file = bench.dds.qos_profiles;
    dds.participant_profile = bench.dds.participant_profile;
    dds.domain_id = 200 + static_cast<int>(getpid() % 30);
    dds.count = count;
    dds.rate_hz = rate_hz;
    hgv::latency::DdsPingResult dres;
    {
      hgv::launcher::ChildProcess pong(
          "dds_pong",
          {argv[0], "--role", "dds-pong", "--qos", dds.qos_file, "--participant-profile",
           dds.participant_profile, "--domain", std::to_string(dds.domain_id)},
          out + "/logs/dds_pong.log", out + "/logs/dds_pong.log");
      std::cout << "bare DDS ping-pong: " << count << " pings at " << rate_hz << " Hz ("
                << dds.participant_profile << ", profiles measurement/surface_command)\n"
                << std::flush;
      dres = hgv::latency::RunDdsPing(dds);
      pong.Terminate(std::chrono::milliseconds(3000));
    }
    result["dds"] = {{"rtt_us", hgv::realtime::SummaryJsonUs(dres.rtt)},
                     {"forward_us", hgv::realtime::SummaryJsonUs(dres.forward)},
                     {"backward_us", hgv::realtime::SummaryJsonUs(dres.backward)},
                     {"sent", dres.sent}, {"lost", dres.lost}, {"stray", dres.stray}};

    // 2. Bare CAN ping-pong on the bench's backend (bridge end pings, servo end answers).
    hgv::realtime::CanPingResult cres;
    {
      const hgv::can::BusConfig peer = hgv::can::PeerBusConfig(bus);
      hgv::launcher::ChildProcess pong(
          "can_pong", {argv[0], "--role", "can-pong", "--can-spec", peer.interface},
          out + "/logs/can_pong.log", out + "/logs/can_pong.log");
      auto b = hgv::can::MakeCanBus(bus, false);
      b->Open();
      hgv::realtime::CanPingOptions po;
      po.count = count;
      po.rate_hz = rate_hz;
      po.warmup = 200;
      std::cout << "bare CAN ping-pong: " << count << " pings at " << rate_hz << " Hz on "
                << b->name() << "\n" << std::flush;
      // The pong may still be binding its socket: the warm-up pings absorb that (lost, untimed).
      cres = hgv::realtime::RunCanPing(*b, po);
      pong.Terminate(std::chrono::milliseconds(3000));
    }
    result["can"] = {{"rtt_us", hgv::realtime::SummaryJsonUs(cres.rtt)},
                     {"rtt_kernel_us", hgv::realtime::SummaryJsonUs(cres.rtt_kernel)},
                     {"sent", cres.sent}, {"lost", cres.lost}, {"stray", cres.stray}};

    const Percentiles dds_rtt = Us(dres.rtt), can_rtt = Us(cres.rtt);
    const Percentiles bare = hgv::latency::BareLoop(dds_rtt, can_rtt);
    result["bare_loop_us"] = {{"p50", bare.p50_us}, {"p99", bare.p99_us}};

    // 3. The bench's closed loop in real time.
    Percentiles loop{}, ratio{};
    nlohmann::json lat;
    if (!skip_loop && !g_stop) {
      const std::string loop_out = out + "/loop";
      const std::string cfg = WriteLoopConfig(config, bench, loop_seconds, out);
      std::cout << "closed loop: " << loop_seconds << " s real time (" << cfg << ") -> "
                << loop_out << "\n" << std::flush;
      hgv::launcher::ChildProcess launcher("hil_launcher",
                                           {HGV_LAUNCHER_EXE, cfg, "--out", loop_out}, "", "");
      while (launcher.Running()) {
        if (g_stop) launcher.Terminate(std::chrono::milliseconds(20000));
        usleep(100000);
      }
      if (!launcher.exited_cleanly()) {
        throw std::runtime_error("the closed-loop run " + launcher.ExitDescription() +
                                 "; see " + loop_out);
      }
      std::ifstream f(loop_out + "/latency.json");
      if (!f) throw std::runtime_error(loop_out + "/latency.json: not written");
      lat = nlohmann::json::parse(f);
      loop = hgv::latency::FromSummaryJson(lat.at("loop_us"), "latency.json loop_us");
      ratio = hgv::latency::OverheadRatio(loop, bare);
      result["loop"] = {{"loop_us", lat.at("loop_us")},
                        {"hops", lat.at("hops")},
                        {"cycles", lat.at("cycles")},
                        {"deadline_misses", lat.at("deadline_misses")},
                        {"deadline_miss_rate", lat.value("deadline_miss_rate", 0.0)},
                        {"run", loop_out}};
      result["overhead_ratio"] = {{"p50", ratio.p50_us}, {"p99", ratio.p99_us}};
    }
    hgv::realtime::WriteJsonFile(out + "/latency_bench.json", result);

    std::cout << "\nlatency benchmark (this host, " << rate_hz << " Hz, CAN "
              << hgv::can::DescribeBus(bus) << ")\n"
              << "  " << std::string(34, ' ') << "    p50 us     p99 us\n";
    hgv::latency::PrintFiguresRow(std::cout, "bare DDS round trip", dds_rtt,
                                  "(lost " + std::to_string(dres.lost) + ")");
    hgv::latency::PrintFiguresRow(std::cout, "  DDS one way, ping -> pong", Us(dres.forward));
    hgv::latency::PrintFiguresRow(std::cout, "bare CAN round trip", can_rtt,
                                  "(lost " + std::to_string(cres.lost) + ")");
    hgv::latency::PrintFiguresRow(std::cout, "bare loop = 1.5 DDS rtt + CAN rtt", bare);
    if (!lat.is_null()) {
      for (const auto& [name, s] : lat.at("hops").items()) {
        if (s.value("count", 0) > 0) {
          hgv::latency::PrintFiguresRow(std::cout, "  hop " + name, {s.at("p50"), s.at("p99")});
        }
      }
      hgv::latency::PrintFiguresRow(std::cout, "bench loop", loop);
      char line[200];
      std::snprintf(line, sizeof line,
                    "  overhead ratio loop / bare loop: p50 %.2f, p99 %.2f\n"
                    "  deadline misses %llu of %llu cycles (%.4f %%) over %.0f s\n",
                    ratio.p50_us, ratio.p99_us,
                    static_cast<unsigned long long>(lat.at("deadline_misses").get<uint64_t>()),
                    static_cast<unsigned long long>(lat.at("cycles").get<uint64_t>()),
                    100.0 * lat.value("deadline_miss_rate", 0.0), loop_seconds);
      std::cout << line;
    }
    std::cout << "results in " << out << "/latency_bench.json\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "hil_latency_bench: " << e.what() << "\n";
    return 1;
  }
}
