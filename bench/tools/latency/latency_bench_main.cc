// hil_latency_bench (./bench/hil bench latency): the bare timer loop, bare DDS (Fast DDS's
// minimal WaitSet ping-pong, the bench's endpoints, the alternative deliveries, Cyclone DDS),
// bare CAN and the bench's real-time loop on both schedules, on this machine, side by side
// (latency_bench.h). The work is LatencyBench's.
#include <iostream>

#include "hgv/cmdline/app.h"
#include "hgv/realtime/stop_signal.h"
#include "latency_bench.h"

int main(int argc, char** argv) {
  hgv::cmdline::App app{
      "HGV bench latency benchmark: bare DDS, bare CAN, the bench's real-time loop"};
  hgv::latency::LatencyBenchOptions o;
  std::string wait = "listener";
  o.self_exe = argv[0];
  app.AddOption("config", o.config_path, "real-time scenario (default config/paper-realtime.yaml)");
  app.AddOption("--out", o.out, "output folder (default runs/latency-bench-<time>/)");
  app.AddOption("--loop-seconds", o.loop_seconds, "closed loop duration (s)")
      .Check(hgv::cmdline::Check::Range(1.0, 3600.0));
  app.AddOption("--count", o.count, "timed pings of each bare ping-pong (at the plant's rate)")
      .Check(hgv::cmdline::Check::Range(uint64_t{100}, uint64_t{10'000'000}));
  app.AddFlag("--skip-loop", o.skip_loop, "bare ping-pongs only");
  app.AddFlag("!--no-alternatives", o.alternatives,
              "only the minimal WaitSet ping-pong and the bench's endpoints (no alt_* profiles)");
  app.AddOption("--schedules", o.schedules, "closed-loop schedules to run (chain, pipelined)")
      .Check(hgv::cmdline::Check::IsMember({"chain", "pipelined"}));
  app.AddOption("--role", o.role, "internal: dds-pong | can-pong").Group("");
  app.AddOption("--qos", o.dds.qos_file, "internal").Group("");
  app.AddOption("--participant-profile", o.dds.participant_profile, "internal").Group("");
  app.AddOption("--domain", o.dds.domain_id, "internal").Group("");
  app.AddOption("--can-spec", o.can_spec, "internal").Group("");
  app.AddOption("--ping-profile", o.dds.ping_profile, "internal").Group("");
  app.AddOption("--pong-profile", o.dds.pong_profile, "internal").Group("");
  app.AddOption("--wait", wait, "internal")
      .Group("")
      .Check(hgv::cmdline::Check::IsMember({"listener", "waitset"}));
  app.AddOption("--security-dir", o.dds.security_dir, "internal").Group("");
  app.AddOption("--rt-fifo", o.rt.fifo_priority, "internal").Group("");
  app.AddOption("--rt-cpu", o.rt.cpu_affinity, "internal").Group("");
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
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
