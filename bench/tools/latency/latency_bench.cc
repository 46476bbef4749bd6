#include "latency_bench.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "hgv/can/bus_factory.h"
#include "hgv/launcher/child_process.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/process_setup.h"
#include "hgv/realtime/stop_signal.h"
#include "hgv/report/run_folder.h"

namespace hgv::latency {

namespace fs = std::filesystem;

namespace {

Percentiles Us(const realtime::LatencyHistogram& h) {
  return {h.ValueAtPercentile(50) / 1e3, h.ValueAtPercentile(99) / 1e3};
}

// The scenario for the loop part: the given real-time scenario, one controller, `seconds` long,
// its bench files as absolute paths (the copy lives in the output folder).
std::string WriteLoopConfig(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                            double seconds, const std::string& out_dir) {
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

}  // namespace

int RunPongRole(const LatencyBenchOptions& options) {
  realtime::RealtimeOptions rt;
  realtime::ApplyRealtimeOptions(rt);
  if (options.role == "dds-pong") {
    std::cerr << "dds pong: " << RunDdsPong(options.dds, realtime::StopFlag()) << " answers\n";
    return 0;
  }
  can::BusConfig bus;
  bus.backend = options.can_spec.rfind("local=", 0) == 0 ? "cannelloni" : "socketcan";
  bus.interface = options.can_spec;
  auto b = can::MakeCanBus(bus, false);
  b->Open();
  std::cerr << "can pong on " << b->name() << ": "
            << realtime::RunCanPong(*b, realtime::CanPingOptions{}, realtime::StopFlag())
            << " answers\n";
  return 0;
}

int LatencyBench::Run() {
  Setup();
  MeasureDds();
  MeasureCan();
  bare_ = BareLoop(Us(dds_.rtt), Us(can_.rtt));
  result_["bare_loop_us"] = {{"p50", bare_.p50_us}, {"p99", bare_.p99_us}};
  if (!options_.skip_loop && !realtime::StopSignalled()) MeasureLoop();
  realtime::WriteJsonFile(options_.out + "/latency_bench.json", result_);
  PrintFigures();
  std::cout << "results in " << options_.out << "/latency_bench.json\n";
  return 0;
}

void LatencyBench::Setup() {
  config_ = bench::LoadScenarioConfig(options_.config_path);
  bench_ = bench::ParseBenchConfig(config_);
  // The bench's CAN backend as the scenario names it; cannelloni "auto": a link on 127.0.0.1
  // with ports from this process's pid (the launcher picks its own for the loop part).
  bus_.backend = bench_.can.backend;
  bus_.interface = bench_.can.interface;
  if (bus_.backend == "cannelloni" && bus_.interface == "auto") {
    const int base = 30000 + static_cast<int>(getpid() % 5000) * 2;
    bus_.interface =
        "local=127.0.0.1:" + std::to_string(base) + ",remote=127.0.0.1:" + std::to_string(base + 1);
  }
  rate_hz_ = 1.0 / config_.steps.plant_step_s;
  options_.out = report::MakeRunFolder(options_.out, "latency-bench");
  fs::create_directories(options_.out + "/logs");

  const realtime::RealtimeReport rt = realtime::ApplyRealtimeOptions(realtime::RealtimeOptions{});
  std::cout << "latency benchmark on this host, " << rate_hz_
            << " Hz; real-time set-up: " << rt.Summary() << "\n"
            << std::flush;
  result_["host"] = "host";
  result_["rate_hz"] = rate_hz_;
  result_["can_backend"] = can::DescribeBus(bus_);
  result_["qos_profiles"] = bench_.dds.qos_profiles;
}

// 1. Bare DDS ping-pong.
void LatencyBench::MeasureDds() {
  DdsPingOptions dds = options_.dds;
  dds.qos_file = bench_.dds.qos_profiles;
  dds.participant_profile = bench_.dds.participant_profile;
  dds.domain_id = 200 + static_cast<int>(getpid() % 30);
  dds.count = options_.count;
  dds.rate_hz = rate_hz_;
  const std::string log = options_.out + "/logs/dds_pong.log";
  launcher::ChildProcess pong(
      "dds_pong",
      {options_.self_exe, "--role", "dds-pong", "--qos", dds.qos_file, "--participant-profile",
       dds.participant_profile, "--domain", std::to_string(dds.domain_id)},
      log, log);
  std::cout << "bare DDS ping-pong: " << options_.count << " pings at " << rate_hz_ << " Hz ("
            << dds.participant_profile << ", profiles measurement/surface_command)\n"
            << std::flush;
  dds_ = RunDdsPing(dds);
  pong.Terminate(std::chrono::milliseconds(3000));
  result_["dds"] = {{"rtt_us", realtime::SummaryJsonUs(dds_.rtt)},
                    {"forward_us", realtime::SummaryJsonUs(dds_.forward)},
                    {"backward_us", realtime::SummaryJsonUs(dds_.backward)},
                    {"sent", dds_.sent},
                    {"lost", dds_.lost},
                    {"stray", dds_.stray}};
}

// 2. Bare CAN ping-pong on the bench's backend (bridge end pings, servo end answers).
void LatencyBench::MeasureCan() {
  const can::BusConfig peer = can::PeerBusConfig(bus_);
  const std::string log = options_.out + "/logs/can_pong.log";
  launcher::ChildProcess pong(
      "can_pong", {options_.self_exe, "--role", "can-pong", "--can-spec", peer.interface}, log,
      log);
  auto b = can::MakeCanBus(bus_, false);
  b->Open();
  realtime::CanPingOptions po;
  po.count = options_.count;
  po.rate_hz = rate_hz_;
  po.warmup = 200;
  std::cout << "bare CAN ping-pong: " << options_.count << " pings at " << rate_hz_ << " Hz on "
            << b->name() << "\n"
            << std::flush;
  // The pong may still be binding its socket: the warm-up pings absorb that (lost, untimed).
  can_ = realtime::RunCanPing(*b, po);
  pong.Terminate(std::chrono::milliseconds(3000));
  result_["can"] = {{"rtt_us", realtime::SummaryJsonUs(can_.rtt)},
                    {"rtt_kernel_us", realtime::SummaryJsonUs(can_.rtt_kernel)},
                    {"sent", can_.sent},
                    {"lost", can_.lost},
                    {"stray", can_.stray}};
}

// 3. The bench's closed loop in real time.
void LatencyBench::MeasureLoop() {
  const std::string loop_out = options_.out + "/loop";
  const std::string cfg = WriteLoopConfig(config_, bench_, options_.loop_seconds, options_.out);
  std::cout << "closed loop: " << options_.loop_seconds << " s real time (" << cfg << ") -> "
            << loop_out << "\n"
            << std::flush;
  launcher::ChildProcess launcher("hil_launcher", {HGV_LAUNCHER_EXE, cfg, "--out", loop_out}, "",
                                  "");
  while (launcher.Running()) {
    if (realtime::StopSignalled()) launcher.Terminate(std::chrono::milliseconds(20000));
    usleep(100000);
  }
  if (!launcher.exited_cleanly()) {
    throw std::runtime_error("the closed-loop run " + launcher.ExitDescription() + "; see " +
                             loop_out);
  }
  std::ifstream f(loop_out + "/latency.json");
  if (!f) throw std::runtime_error(loop_out + "/latency.json: not written");
  const nlohmann::json& lat = loop_latency_ = nlohmann::json::parse(f);
  loop_ = FromSummaryJson(lat.at("loop_us"), "latency.json loop_us");
  ratio_ = OverheadRatio(loop_, bare_);
  result_["loop"] = {{"loop_us", lat.at("loop_us")},
                     {"hops", lat.at("hops")},
                     {"cycles", lat.at("cycles")},
                     {"deadline_misses", lat.at("deadline_misses")},
                     {"deadline_miss_rate", lat.value("deadline_miss_rate", 0.0)},
                     {"run", loop_out}};
  result_["overhead_ratio"] = {{"p50", ratio_.p50_us}, {"p99", ratio_.p99_us}};
}

void LatencyBench::PrintFigures() const {
  std::cout << "\nlatency benchmark (this host, " << rate_hz_ << " Hz, CAN "
            << can::DescribeBus(bus_) << ")\n"
            << "  " << std::string(34, ' ') << "    p50 us     p99 us\n";
  PrintFiguresRow(std::cout, "bare DDS round trip", Us(dds_.rtt),
                  "(lost " + std::to_string(dds_.lost) + ")");
  PrintFiguresRow(std::cout, "  DDS one way, ping -> pong", Us(dds_.forward));
  PrintFiguresRow(std::cout, "bare CAN round trip", Us(can_.rtt),
                  "(lost " + std::to_string(can_.lost) + ")");
  PrintFiguresRow(std::cout, "bare loop = 1.5 DDS rtt + CAN rtt", bare_);
  if (loop_latency_.is_null()) return;
  const nlohmann::json& lat = loop_latency_;
  for (const auto& [name, s] : lat.at("hops").items()) {
    if (s.value("count", 0) > 0)
      PrintFiguresRow(std::cout, "  hop " + name, {s.at("p50"), s.at("p99")});
  }
  PrintFiguresRow(std::cout, "bench loop", loop_);
  char line[200];
  std::snprintf(line, sizeof line,
                "  overhead ratio loop / bare loop: p50 %.2f, p99 %.2f\n"
                "  deadline misses %llu of %llu cycles (%.4f %%) over %.0f s\n",
                ratio_.p50_us, ratio_.p99_us,
                static_cast<unsigned long long>(lat.at("deadline_misses").get<uint64_t>()),
                static_cast<unsigned long long>(lat.at("cycles").get<uint64_t>()),
                100.0 * lat.value("deadline_miss_rate", 0.0), options_.loop_seconds);
  std::cout << line;
}

}  // namespace hgv::latency
