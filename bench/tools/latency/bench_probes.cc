#include "bench_probes.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "hgv/launcher/child_process.h"
#include "hgv/realtime/clock.h"

namespace hgv::latency {

TimerLoopResult RunTimerLoop(const realtime::RealtimeOptions& options, double rate_hz,
                             double seconds, double grace_s, double busy_us) {
  realtime::RealtimeReport setup;
  TimerLoopResult r = RunInRealtimeThread(options, setup, [&] {
    realtime::MonotonicClock clock;
    realtime::PeriodicScheduler s(
        clock, {static_cast<int64_t>(1e9 / rate_hz), static_cast<int64_t>(grace_s * 1e9)});
    const int64_t end_ns = clock.NowNs() + static_cast<int64_t>((seconds + grace_s) * 1e9);
    const int64_t busy_ns = static_cast<int64_t>(busy_us * 1e3);
    s.Start();
    while (s.WaitNextCycle().wake_ns < end_ns) {
      if (busy_ns > 0) realtime::BusyFor(clock, busy_ns);
    }
    s.Finish();
    TimerLoopResult out;
    out.stats = s.stats();
    out.lateness = s.lateness();
    return out;
  });
  r.setup = setup;
  return r;
}

namespace {

bool DdsperfInstalled() {
  return access("/usr/bin/ddsperf", X_OK) == 0;
}

// "... 50% 38.212us 90% 52.479us 99% 104.508us max 2006.784us cnt 830": the value after `key`.
std::optional<double> FieldUs(const std::string& line, const std::string& key) {
  const size_t at = line.find(" " + key + " ");
  if (at == std::string::npos) return std::nullopt;
  return std::strtod(line.c_str() + at + key.size() + 2, nullptr);
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

CyclonePingResult RunCyclonePing(const std::string& work_dir, double rate_hz, double seconds,
                                 int domain_id) {
  CyclonePingResult r;
  if (!DdsperfInstalled()) {
    r.why_not = "ddsperf not installed (Debian package cyclonedds-tools)";
    return r;
  }
  // Loopback only, no multicast: nothing leaves this host (the project's network rule).
  const std::string cfg = work_dir + "/cyclonedds_loopback.xml";
  std::ofstream(cfg) << "<CycloneDDS><Domain id=\"any\"><General><Interfaces>"
                        "<NetworkInterface name=\"lo\"/></Interfaces>"
                        "<AllowMulticast>false</AllowMulticast></General><Discovery>"
                        "<ParticipantIndex>auto</ParticipantIndex>"
                        "<MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
                        "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain>"
                        "</CycloneDDS>\n";
  setenv("CYCLONEDDS_URI", ("file://" + cfg).c_str(), 1);
  const std::string dom = std::to_string(domain_id);
  const std::string secs = std::to_string(static_cast<int>(seconds));
  const std::string pong_log = work_dir + "/ddsperf_pong.log";
  const std::string ping_log = work_dir + "/ddsperf_ping.log";
  launcher::ChildProcess pong("ddsperf_pong", {"/usr/bin/ddsperf", "-i", dom, "pong"}, pong_log,
                              pong_log);
  launcher::ChildProcess ping("ddsperf_ping",
                              {"/usr/bin/ddsperf", "-i", dom, "-D", secs, "ping",
                               std::to_string(static_cast<int>(rate_hz)) + "Hz", "size", "48"},
                              ping_log, ping_log);
  ping.WaitExit(std::chrono::milliseconds(static_cast<int64_t>(seconds * 1000) + 20000));
  ping.Terminate(std::chrono::milliseconds(2000));
  pong.Terminate(std::chrono::milliseconds(2000));
  std::ifstream in(ping_log);
  std::vector<double> p50, p99, mx;
  for (std::string line; std::getline(in, line);) {
    const auto a = FieldUs(line, "50%"), b = FieldUs(line, "99%"), c = FieldUs(line, "max");
    if (a && b && c) {
      p50.push_back(*a);
      p99.push_back(*b);
      mx.push_back(*c);
    }
  }
  if (p50.empty()) {
    r.why_not = "ddsperf printed no latency line (see " + ping_log + ")";
    return r;
  }
  r.ran = true;
  r.p50_us = Median(p50);
  r.p99_us = Median(p99);
  r.max_us = *std::max_element(mx.begin(), mx.end());
  r.seconds = p50.size();
  return r;
}

Percentiles PercentilesUs(const realtime::LatencyHistogram& h) {
  return {h.ValueAtPercentile(50) / 1e3, h.ValueAtPercentile(99) / 1e3,
          h.ValueAtPercentile(99.9) / 1e3, static_cast<double>(h.max_ns()) / 1e3};
}

}  // namespace hgv::latency
