#include "latency_bench.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "hgv/can/bus_factory.h"
#include "hgv/dds/security.h"
#include "hgv/launcher/child_process.h"
#include "hgv/node/participant_rt.h"
#include "hgv/realtime/latency_report.h"
#include "hgv/realtime/process_setup.h"
#include "hgv/realtime/rt_stats.h"
#include "hgv/realtime/stop_signal.h"
#include "hgv/report/run_folder.h"

namespace hgv::latency {

namespace fs = std::filesystem;

namespace {

Percentiles Us(const realtime::LatencyHistogram& h) {
  return PercentilesUs(h);
}

// The scenario for one loop part: the given real-time scenario, one controller, `seconds` long,
// on `schedule`, its bench files as absolute paths (the copy lives in the output folder).
std::string WriteLoopConfig(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                            double seconds, const std::string& schedule,
                            const std::string& out_dir) {
  YAML::Node root;  // only the differences: the copy extends the given file
  root["extends"] = std::filesystem::absolute(config.source_path).string();
  root["scenario"]["duration_s"] = seconds;
  YAML::Node controllers(YAML::NodeType::Sequence);
  controllers.push_back("proposed");
  root["controllers"] = controllers;
  root["bench"]["dds"]["qos_profiles"] = bench.dds.qos_profiles;
  root["bench"]["can"]["mapping"] = bench.can.mapping;
  root["bench"]["realtime"]["schedule"] = schedule;
  const std::string path = out_dir + "/loop_config_" + schedule + ".yaml";
  YAML::Emitter e;
  e << root;
  std::ofstream(path) << "# hil_latency_bench: " << config.source_path << ", " << seconds
                      << " s, proposed controller only, schedule " << schedule << "\n"
                      << e.c_str() << "\n";
  return path;
}

std::vector<std::string> RtArgs(const realtime::RealtimeOptions& rt) {
  std::vector<std::string> a{"--rt-fifo", std::to_string(rt.fifo_priority)};
  for (int cpu : rt.cpu_affinity) a.insert(a.end(), {"--rt-cpu", std::to_string(cpu)});
  return a;
}

nlohmann::json PingJson(const DdsPingResult& r, const DdsVariant& v) {
  return {{"what", v.what},
          {"wait", DdsWaitName(v.wait)},
          {"profiles", {v.ping_profile, v.pong_profile}},
          {"participant_profile", v.participant_profile},
          {"rtt_us", realtime::SummaryJsonUs(r.rtt)},
          {"forward_us", realtime::SummaryJsonUs(r.forward)},
          {"backward_us", realtime::SummaryJsonUs(r.backward)},
          {"write_us", realtime::SummaryJsonUs(r.write)},
          {"sent", r.sent},
          {"lost", r.lost},
          {"stray", r.stray},
          {"loadavg", LoadAverageJson()}};
}

}  // namespace

int RunPongRole(const LatencyBenchOptions& options) {
  if (options.role == "dds-pong") {
    realtime::RealtimeReport rt;
    const uint64_t n = RunInRealtimeThread(
        options.rt, rt, [&] { return RunDdsPong(options.dds, realtime::StopFlag()); });
    std::cerr << "dds pong (" << rt.Summary() << "): " << n << " answers\n";
    return 0;
  }
  realtime::RealtimeReport rt;
  const uint64_t n = RunInRealtimeThread(options.rt, rt, [&] {
    can::BusConfig bus;
    bus.backend = options.can_spec.rfind("local=", 0) == 0 ? "cannelloni" : "socketcan";
    bus.interface = options.can_spec;
    auto b = can::MakeCanBus(bus, false);
    b->Open();
    return realtime::RunCanPong(*b, realtime::CanPingOptions{}, realtime::StopFlag());
  });
  std::cerr << "can pong (" << rt.Summary() << "): " << n << " answers\n";
  return 0;
}

int LatencyBench::Run() {
  Setup();
  MeasureTimerLoop("timer_loop", 0.0, timer_);
  if (!realtime::StopSignalled()) MeasureDds();
  if (!realtime::StopSignalled()) MeasureCyclone();
  if (!realtime::StopSignalled()) MeasureCan();
  bare_ = BareLoop(minimal_rtt_, Us(can_.rtt));
  result_["bare_loop_us"] = ToJson(bare_);
  for (const std::string& schedule : options_.schedules) {
    if (!options_.skip_loop && !realtime::StopSignalled()) MeasureLoop(schedule);
  }
  if (loops_.count("chain") && !realtime::StopSignalled()) {
    busy_us_ = FromSummaryJson(loops_.at("chain").at("loop_us"), "loop_us").p50_us;
    MeasureTimerLoop("timer_loop_busy", busy_us_, busy_timer_);
  }
  result_["loadavg_end"] = LoadAverageJson();
  realtime::WriteJsonFile(options_.out + "/latency_bench.json", result_);
  PrintFigures();
  std::cout << "results in " << options_.out << "/latency_bench.json\n";
  return 0;
}

realtime::RealtimeOptions LatencyBench::RtOf(const bench::RealtimeParticipantConfig& p) const {
  return OptionsFor(bench_.realtime, p);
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
  std::cout << "latency benchmark on this host, " << rate_hz_ << " Hz, load average "
            << LoadAverage()[0] << "\n"
            << std::flush;
  result_["host"] = "host";
  result_["rate_hz"] = rate_hz_;
  result_["can_backend"] = can::DescribeBus(bus_);
  result_["qos_profiles"] = bench_.dds.qos_profiles;
  result_["loadavg_start"] = LoadAverageJson();
}

// 1. (and 6.) The scheduler alone, as the plant is scheduled.
void LatencyBench::MeasureTimerLoop(const std::string& key, double busy_us, TimerLoopResult& into) {
  std::cout << "bare timer loop: " << options_.loop_seconds << " s at " << rate_hz_
            << " Hz, the plant's set-up";
  if (busy_us > 0.0) std::cout << ", each cycle busy for " << busy_us << " us";
  std::cout << "\n" << std::flush;
  into = RunTimerLoop(RtOf(bench_.realtime.plant), rate_hz_, options_.loop_seconds,
                      bench_.realtime.grace_s, busy_us);
  const realtime::SchedulerStats& s = into.stats;
  result_[key] = {{"seconds", options_.loop_seconds},
                  {"busy_us", busy_us},
                  {"cycles", s.releases},
                  {"deadline_misses", s.deadline_misses()},
                  {"overruns", s.overruns},
                  {"missed_releases", s.missed_releases},
                  {"deadline_miss_rate", s.deadline_miss_rate()},
                  {"wake_lateness_us", realtime::SummaryJsonUs(into.lateness)},
                  {"realtime_setup", RealtimeReportJson(into.setup)},
                  {"loadavg", LoadAverageJson()}};
}

// The two sides' security profiles for the secured ping-pongs, from the bench's keys folder.
// False (and why in the results) where the build made no keys.
bool LatencyBench::PrepareSecurity() {
  try {
    for (const char* side : {"latency_ping", "latency_pong"}) {
      dds::WriteSecurityProfile(bench_.dds.security_keys, side,
                                options_.out + "/security/" + side + ".xml");
    }
    return true;
  } catch (const std::exception& e) {
    std::cout << "DDS-Security ping-pongs not measured: " << e.what() << "\n";
    result_["dds_security"] = {{"ran", false}, {"why_not", e.what()}};
    return false;
  }
}

// 2. The DDS ping-pongs, one after the other, each on a domain of its own.
void LatencyBench::MeasureDds() {
  variants_ = DdsVariants(options_.alternatives);
  const bool secured = PrepareSecurity();
  for (size_t i = 0; i < variants_.size() && !realtime::StopSignalled(); ++i) {
    const DdsVariant& v = variants_[i];
    if (v.secured && !secured) continue;
    const DdsPingResult r = MeasureDdsVariant(v, static_cast<int>(i));
    dds_rtt_[v.key] = Us(r.rtt);
    result_["dds"][v.key] = PingJson(r, v);
  }
  minimal_rtt_ = dds_rtt_.at(kMinimalDdsKey);
  // The cost of security: each secured ping-pong's round trip against the same one without.
  for (const DdsVariant& v : variants_) {
    if (!v.secured || !dds_rtt_.count(v.key) || !dds_rtt_.count(v.unsecured)) continue;
    const Percentiles r = OverheadRatio(dds_rtt_.at(v.key), dds_rtt_.at(v.unsecured));
    result_["dds"][v.key]["security_ratio"] = {
        {"of", v.unsecured}, {"p50", r.p50_us}, {"p99", r.p99_us}};
  }
}

DdsPingResult LatencyBench::MeasureDdsVariant(const DdsVariant& v, int index) {
  DdsPingOptions dds = options_.dds;
  dds.qos_file = bench_.dds.qos_profiles;
  dds.participant_profile =
      v.participant_profile.empty() ? bench_.dds.participant_profile : v.participant_profile;
  dds.ping_profile = v.ping_profile;
  dds.pong_profile = v.pong_profile;
  dds.wait = v.wait;
  dds.domain_id = 100 + static_cast<int>(getpid() % 10) * 12 + index;
  dds.count = options_.count;
  dds.rate_hz = rate_hz_;
  if (v.secured) dds.security_dir = options_.out + "/security";
  const std::string log = options_.out + "/logs/dds_pong_" + v.key + ".log";
  std::vector<std::string> argv{options_.self_exe,
                                "--role",
                                "dds-pong",
                                "--qos",
                                dds.qos_file,
                                "--participant-profile",
                                dds.participant_profile,
                                "--domain",
                                std::to_string(dds.domain_id),
                                "--ping-profile",
                                dds.ping_profile,
                                "--pong-profile",
                                dds.pong_profile,
                                "--wait",
                                DdsWaitName(dds.wait)};
  if (v.secured) argv.insert(argv.end(), {"--security-dir", dds.security_dir});
  const std::vector<std::string> rt = RtArgs(RtOf(bench_.realtime.controller));
  argv.insert(argv.end(), rt.begin(), rt.end());
  launcher::ChildProcess pong("dds_pong", argv, log, log);
  std::cout << "DDS ping-pong " << v.what << ": " << options_.count << " pings at " << rate_hz_
            << " Hz\n"
            << std::flush;
  realtime::RealtimeReport setup;
  DdsPingResult r =
      RunInRealtimeThread(RtOf(bench_.realtime.plant), setup, [&] { return RunDdsPing(dds); });
  pong.Terminate(std::chrono::milliseconds(3000));
  return r;
}

// 3. Another DDS implementation's floor on this machine, same sitting.
void LatencyBench::MeasureCyclone() {
  std::cout << "Cyclone DDS ddsperf ping-pong (loopback): 10 s at " << rate_hz_ << " Hz\n"
            << std::flush;
  cyclone_ =
      RunCyclonePing(options_.out + "/logs", rate_hz_, 10.0, 200 + static_cast<int>(getpid() % 30));
  if (!cyclone_.ran) {
    std::cout << "  not measured: " << cyclone_.why_not << "\n";
    result_["cyclone"] = {{"ran", false}, {"why_not", cyclone_.why_not}};
    return;
  }
  result_["cyclone"] = {
      {"ran", true},
      {"rtt_us", {{"p50", cyclone_.p50_us}, {"p99", cyclone_.p99_us}, {"max", cyclone_.max_us}}},
      {"note", "medians of ddsperf's per-second p50 and p99, overall max"},
      {"seconds", cyclone_.seconds},
      {"loadavg", LoadAverageJson()}};
}

// 4. Bare CAN ping-pong on the bench's backend (bridge end pings, servo end answers).
void LatencyBench::MeasureCan() {
  const can::BusConfig peer = can::PeerBusConfig(bus_);
  const std::string log = options_.out + "/logs/can_pong.log";
  std::vector<std::string> argv{options_.self_exe, "--role", "can-pong", "--can-spec",
                                peer.interface};
  const std::vector<std::string> rt = RtArgs(RtOf(bench_.realtime.servo_emulator));
  argv.insert(argv.end(), rt.begin(), rt.end());
  launcher::ChildProcess pong("can_pong", argv, log, log);
  realtime::CanPingOptions po;
  po.count = options_.count;
  po.rate_hz = rate_hz_;
  po.warmup = 200;
  std::cout << "bare CAN ping-pong: " << options_.count << " pings at " << rate_hz_ << " Hz on "
            << can::DescribeBus(bus_) << "\n"
            << std::flush;
  // The pong may still be binding its socket: the warm-up pings absorb that (lost, untimed).
  realtime::RealtimeReport setup;
  can_ = RunInRealtimeThread(RtOf(bench_.realtime.bridge), setup, [&] {
    auto b = can::MakeCanBus(bus_, false);
    b->Open();
    return realtime::RunCanPing(*b, po);
  });
  pong.Terminate(std::chrono::milliseconds(3000));
  result_["can"] = {{"rtt_us", realtime::SummaryJsonUs(can_.rtt)},
                    {"rtt_kernel_us", realtime::SummaryJsonUs(can_.rtt_kernel)},
                    {"sent", can_.sent},
                    {"lost", can_.lost},
                    {"stray", can_.stray},
                    {"loadavg", LoadAverageJson()}};
}

// 5. The bench's closed loop in real time on `schedule`.
void LatencyBench::MeasureLoop(const std::string& schedule) {
  const std::string loop_out = options_.out + "/loop_" + schedule;
  const std::string cfg =
      WriteLoopConfig(config_, bench_, options_.loop_seconds, schedule, options_.out);
  std::cout << "closed loop, schedule " << schedule << ": " << options_.loop_seconds
            << " s real time -> " << loop_out << "\n"
            << std::flush;
  launcher::ChildProcess launcher("hil_launcher", {HGV_LAUNCHER_EXE, cfg, "--out", loop_out},
                                  loop_out + ".log", loop_out + ".log");
  while (launcher.Running()) {
    if (realtime::StopSignalled()) launcher.Terminate(std::chrono::milliseconds(20000));
    usleep(100000);
  }
  if (!launcher.exited_cleanly()) {
    throw std::runtime_error("the closed-loop run " + launcher.ExitDescription() + "; see " +
                             loop_out + ".log");
  }
  std::ifstream f(loop_out + "/latency.json");
  if (!f) throw std::runtime_error(loop_out + "/latency.json: not written");
  const nlohmann::json lat = nlohmann::json::parse(f);
  const Percentiles loop = FromSummaryJson(lat.at("loop_us"), "latency.json loop_us");
  nlohmann::json j = {{"loop_us", lat.at("loop_us")},
                      {"hops", lat.at("hops")},
                      {"cycles", lat.at("cycles")},
                      {"deadline_misses", lat.at("deadline_misses")},
                      {"overruns", lat.value("overruns", 0)},
                      {"missed_releases", lat.value("missed_releases", 0)},
                      {"deadline_miss_rate", lat.value("deadline_miss_rate", 0.0)},
                      {"realtime_setup", lat.value("realtime_setup", nlohmann::json())},
                      {"loadavg", lat.value("loadavg", LoadAverageJson())},
                      {"run", loop_out}};
  j["overhead_ratio"] = ToJson(OverheadRatio(loop, bare_));
  loops_[schedule] = j;
  result_["loops"][schedule] = j;
}

}  // namespace hgv::latency
