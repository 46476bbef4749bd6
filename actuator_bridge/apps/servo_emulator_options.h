#pragma once
// hgv_servo_emulator's command line: the run plan or a mapping file, which surfaces to emulate, the
// overrides of the config (interface, fault profile, clock, bit rate, peer end of the link), what
// to write (stats, ready file, candump log, latency log) and the real-time process set-up.

#include <cstdint>
#include <string>

#include "hgv/cmdline/app.h"
#include "hgv/realtime/process_setup.h"

namespace hgv::can {

struct EmulatorOptions {
  // Exactly one: the launcher's run plan (its can_mapping), or a plain CAN mapping YAML with an
  // emulator: section (tests/can/vcan, real-actuator users).
  std::string plan_file;
  std::string config_file;
  std::string interface;  // overrides bus.interface when set
  std::string surfaces = "aileron,elevator,rudder";
  std::string fault_profile;  // overrides emulator.initial_profile when set
  std::string clock;          // "lockstep" or "realtime": overrides emulator.clock when set
  int64_t bitrate = -1;       // bit-rate emulation in bit/s; -1: as configured
  double duration_s = 0.0;    // 0: until SIGINT/SIGTERM
  std::string stats_file, ready_file;
  bool peer = false;  // the other end of the mapping's link
  std::string candump_log, candump_name = "can0";
  std::string latency_log;
  std::string rt_stats;   // real-time set-up as applied, JSON (hgv/realtime/rt_stats.h)
  bool realtime = false;  // lock memory
  realtime::RealtimeOptions rt = NoMemoryLock();

 private:
  static realtime::RealtimeOptions NoMemoryLock() {
    realtime::RealtimeOptions rt;
    rt.lock_memory = false;
    return rt;
  }
};

void AddEmulatorOptions(cmdline::App& app, EmulatorOptions& options);

// The surfaces named in a comma-separated list ("aileron,rudder") as a bit mask (bit i: surface
// i). Throws cmdline::ValidationError naming --surfaces and the unknown name.
unsigned ParseSurfaceList(const std::string& list);

}  // namespace hgv::can
