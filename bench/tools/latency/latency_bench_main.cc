// hil_latency_bench (./bench/hil bench latency): the bare timer loop, bare DDS (Fast DDS's
// minimal WaitSet ping-pong, the bench's endpoints, the alternative deliveries, Cyclone DDS),
// bare CAN and the bench's real-time loop on both schedules, on this machine, side by side
// (latency_bench.h). The work is LatencyBench's.
#include <iostream>

#include <CLI/CLI.hpp>

#include "hgv/realtime/stop_signal.h"
#include "latency_bench.h"

int main(int argc, char** argv) {
  CLI::App app{"HGV bench latency benchmark: bare DDS, bare CAN, the bench's real-time loop"};
  hgv::latency::LatencyBenchOptions o;
  std::string wait = "listener";
  o.self_exe = argv[0];
  app.add_option("config", o.config_path,
                 "real-time scenario (default config/paper-realtime.yaml)");
  app.add_option("--out", o.out, "output folder (default runs/latency-bench-<time>/)");
  app.add_option("--loop-seconds", o.loop_seconds, "closed loop duration (s)")
      ->check(CLI::Range(1.0, 3600.0));
  app.add_option("--count", o.count, "timed pings of each bare ping-pong (at the plant's rate)")
      ->check(CLI::Range(uint64_t{100}, uint64_t{10'000'000}));
  app.add_flag("--skip-loop", o.skip_loop, "bare ping-pongs only");
  app.add_flag("!--no-alternatives", o.alternatives,
               "only the minimal WaitSet ping-pong and the bench's endpoints (no alt_* profiles)");
  app.add_option("--schedules", o.schedules, "closed-loop schedules to run (chain, pipelined)")
      ->check(CLI::IsMember({"chain", "pipelined"}));
  app.add_option("--role", o.role, "internal: dds-pong | can-pong")->group("");
  app.add_option("--qos", o.dds.qos_file, "internal")->group("");
  app.add_option("--participant-profile", o.dds.participant_profile, "internal")->group("");
  app.add_option("--domain", o.dds.domain_id, "internal")->group("");
  app.add_option("--can-spec", o.can_spec, "internal")->group("");
  app.add_option("--ping-profile", o.dds.ping_profile, "internal")->group("");
  app.add_option("--pong-profile", o.dds.pong_profile, "internal")->group("");
  app.add_option("--wait", wait, "internal")
      ->group("")
      ->check(CLI::IsMember({"listener", "waitset"}));
  app.add_option("--security-dir", o.dds.security_dir, "internal")->group("");
  app.add_option("--rt-fifo", o.rt.fifo_priority, "internal")->group("");
  app.add_option("--rt-cpu", o.rt.cpu_affinity, "internal")->group("");
  CLI11_PARSE(app, argc, argv);
  o.dds.wait = hgv::latency::ParseDdsWait(wait);
  hgv::realtime::InstallStopSignals();
  try {
    if (!o.role.empty()) return hgv::latency::RunPongRole(o);
    return hgv::latency::LatencyBench(std::move(o)).Run();
  } catch (const std::exception& e) {
    std::cerr << "hil_latency_bench: " << e.what() << "\n";
    return 1;
  }
}
