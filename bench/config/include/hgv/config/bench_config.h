#pragma once
// The `bench:` section of a scenario file: how the distributed bench runs (mode, DDS, CAN, which
// participants the launcher starts, supervision limits, recording). Every key is optional and has
// the default below; unknown keys, wrong types and out-of-range values are rejected with a
// ConfigError naming the file, the key path and the line. Paths are relative to the config file.

#include <string>

#include "hgv/config/host_placement.h"
#include "hgv/config/realtime_config.h"
#include "hgv/config/scenario_config.h"

namespace hgv::bench {

enum class ActuatorPath {
  kCan,    // bridge -> CAN -> servos -> CAN -> bridge (the bench)
  kPlant,  // the plant node runs the actuator model itself: DDS only, no CAN (a check of the DDS
           // loop against the model-in-the-loop runner, bit for bit)
};

// How the launcher treats a participant.
enum class Launch {
  kLaunch,    // the launcher starts and supervises it
  kExternal,  // started by hand or replaced (e.g. real actuators on can0); DDS nodes are still
              // waited for through their heartbeat
};

// Where the CAN side runs (can_placement.h). auto is decided by the launcher into the plan:
// host where this machine has the interface (or can make it), else split (root: it makes the
// run's network namespace and tap), else all_in_guest.
enum class CanEnvironment {
  kAuto,
  kHost,        // everything on this host, on bench.can.interface
  kSplit,       // only the CAN side (vcan, servos, candump, gateway) in user-mode Linux; the
                // bridge reaches it over UDP (cannelloni format) inside the run's namespace
  kAllInGuest,  // the whole bench inside user-mode Linux (the bridge's own SocketCAN backend)
};

// Where the scenario's faults (eq. (14)) are applied on the CAN path.
enum class FaultInjection {
  kServoEmulator,  // the emulated servos run the scenario's profile (any mode; emulator only)
  kBridge,         // the bridge applies u_F = lambda u + rho to each command before CAN, commanded
                   // over DDS (fault_command, acknowledged on fault_ack): works with real servos;
                   // gain/bias, and stuck where it is (the command holds the position fed
                   // back at t_start); not floating or stuck at a given position
};

struct BenchConfig {
  // lockstep: deterministic, step by step; realtime: the plant on absolute deadlines at
  // realtime.plant.rate_hz, every hop timed (realtime_config.h).
  std::string mode = "lockstep";
  bool realtime_mode() const { return mode == "realtime"; }
  ActuatorPath actuator_path = ActuatorPath::kCan;

  struct Dds {
    int domain_id = -1;  // -1: "auto", picked by the launcher so that parallel runs do not meet
    std::string qos_profiles;  // absolute; default <config dir>/qos/hgv_qos.xml
    // Participant profile of every node: hgv_participant_shm (shared memory only: one machine,
    // and the fastest inside user-mode Linux) or hgv_participant (shared memory and UDP).
    std::string participant_profile = "hgv_participant_shm";
    // DDS-Security (on): every participant authenticates with its certificate from the bench CA
    // (builtin.PKI-DH), may publish and subscribe only what permissions.xml grants it
    // (builtin.Access-Permissions), and every topic is encrypted (builtin.AES-GCM-GMAC).
    bool security = false;
    // The keys folder: CA, certificates and keys, signed governance and permissions, the profile
    // template. Absolute; default the build's (made by the build's target hgv_security_keys).
    std::string security_keys;
    // The Fast DDS Discovery Server's UDP port, where bench.hosts places one (discovery_server).
    int discovery_server_port = 11811;
  } dds;

  struct Can {
    // socketcan: interface is a network interface (vcan0, can0); cannelloni: CAN frames over UDP,
    // interface "auto" (127.0.0.1, ports picked by the launcher) or the bridge's end
    // "local=IP:PORT,remote=IP:PORT" (the servo emulator takes the mirrored end).
    std::string backend = "socketcan";
    std::string interface = "vcan0";
    CanEnvironment environment = CanEnvironment::kAuto;  // decided (not auto) in a run plan
    std::string mapping;  // CAN mapping YAML; default <config dir>/can/emulated_servos.yaml
    bool candump = true;  // record the bus with candump -L
    // "": the launcher's servo emulator. Else a shell command the launcher runs in its place on
    // the CAN side (in split placement inside the guest), e.g. a third-party or python-can
    // actuator; it finds the interface in $HGV_CAN_INTERFACE and the run folder in $HGV_RUN_DIR
    // (one command: it is exec'd, so that SIGTERM at the end of a run reaches it).
    std::string actuator_command;
  } can;

  struct Faults {
    FaultInjection injection = FaultInjection::kServoEmulator;
  } faults;

  struct Participants {
    Launch plant = Launch::kLaunch;
    Launch controller = Launch::kLaunch;
    Launch bridge = Launch::kLaunch;
    Launch servo_emulator = Launch::kLaunch;
  } participants;

  struct Supervision {
    // Heartbeats are as many DDS messages as lockstep steps inside a slow guest: keep them rare.
    double heartbeat_period_s = 0.5;
    // No heartbeat for this long: the participant is silent. Generous, because a user-mode-Linux
    // guest on a loaded host can starve a process for seconds.
    double silence_timeout_s = 30.0;
    double start_timeout_s = 120.0;  // processes up, discovered, matched and ready
    // A start that stalled (nobody failed or died, someone never got ready) is tried again with
    // fresh processes this many times in all: with DDS-Security, Fast DDS 2.9.1 now and then
    // leaves one pair's authentication handshake pending for good (the launcher README, "A start
    // that stalls").
    int start_attempts = 2;
    double step_timeout_s = 60.0;  // lockstep made no progress for this long
    double resend_period_s = 1.0;  // a lockstep sample unanswered this long is sent again
  } supervision;

  struct Record {
    double history_period_s = 0.01;  // decimation of the time histories (as the MIL runner)
    int batch_steps = 50;            // steps per record sample (1..100, the IDL's bound)
  } record;

  RealtimeConfig realtime;

  HostsConfig hosts;  // where each participant runs (host_placement.h); default: all here

  struct Uml {
    std::string kernel = "linux.uml";
    int memory_mb = 768;
  } uml;
};

// Parses config.bench (null: all defaults). Throws ConfigError. Also checks what the bench needs
// of the rest of the scenario (lockstep needs control period == plant step).
BenchConfig ParseBenchConfig(const ScenarioConfig& config);

// The section written back with every key explicit (domain_id "auto" while undecided), which
// ParseBenchConfig reads back to the same values: the run plan's bench: (run_plan.h). Doubles
// round-trip when emitted with 17 significant digits.
YAML::Node BenchConfigDocument(const BenchConfig& bench);

const char* OffOn(bool on);  // "off" / "on", as bench.dds.security is written
const char* ToString(ActuatorPath path);
const char* ToString(Launch launch);
const char* ToString(CanEnvironment environment);
const char* ToString(FaultInjection injection);

}  // namespace hgv::bench
