#pragma once
// The CAN mapping of the three surface servos: IDs, data IDs, scaling, byte order, E2E profile,
// timeouts and fail-safe. Loaded from YAML by hgv/config/can_mapping_loader.h; the defaults below
// are the protocol of actuator_bridge/README.md and config/hgv_actuators.dbc.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace hgv::can {

constexpr int kSurfaceCount = 3;
enum class Surface : int { kAileron = 0, kElevator = 1, kRudder = 2 };
const char* SurfaceName(int surface);  // "aileron", "elevator", "rudder"

enum class ByteOrder { kLittleEndian, kBigEndian };
enum class E2eProfile { kP11, kP22 };
// P11 only. kBoth: both data ID bytes enter the CRC. kNibble: the low byte enters the CRC and
// bits 8..11 are sent in the high nibble of byte 1, so a wrong data ID is told apart from a bad
// CRC.
enum class DataIdMode { kBoth, kNibble };
enum class FailSafeMode { kHoldLast, kNeutral };

struct E2eConfig {
  E2eProfile profile = E2eProfile::kP11;
  DataIdMode data_id_mode = DataIdMode::kNibble;
  // Largest counter step accepted; 1 accepts only consecutive frames, 2 tolerates one lost frame.
  int max_delta_counter = 1;
};

// One CAN message: its identifier and the E2E data ID that binds a payload to it.
struct MessageConfig {
  uint32_t can_id = 0;  // 11-bit standard identifier
  uint16_t data_id = 0;
  // P22: data ID used with each counter value. Defaults to the low byte of data_id for all 16.
  std::array<uint8_t, 16> data_id_list{};
};

struct ScalingConfig {
  double deflection_deg_per_bit = 0.01;  // command and feedback position, int16
  double rate_degps_per_bit = 0.1;       // feedback rate, int16
  double gain_per_bit = 0.005;           // heartbeat and fault command gain, uint8
  double bias_deg_per_bit = 0.01;        // heartbeat and fault command bias, int16
  ByteOrder byte_order = ByteOrder::kLittleEndian;
};

struct ServoChannelConfig {
  MessageConfig command;    // bridge -> servo
  MessageConfig feedback;   // servo -> bridge
  MessageConfig heartbeat;  // servo -> bridge
  MessageConfig fault;      // fault injection -> servo
  ScalingConfig scaling;
  double command_min_deg = -30.0;  // commands are saturated to this range before encoding
  double command_max_deg = 30.0;
  double feedback_min_deg = -35.0;  // feedback outside this range is rejected (reason "range")
  double feedback_max_deg = 35.0;
  double feedback_rate_limit_degps = 400.0;  // |rate| above this is rejected (reason "range")
  double neutral_deg = 0.0;                  // the fail-safe "neutral" position
  // Where each run starts (run_start.h); NaN: neutral_deg. The model-in-the-loop comparison
  // starts its servos at 0, so a non-zero start is a different experiment.
  double initial_deg = std::nan("");
  double InitialDeg() const { return std::isnan(initial_deg) ? neutral_deg : initial_deg; }
};

struct TimingConfig {
  double command_period_s = 0.001;    // one step; lockstep servos take step * period as time
  double heartbeat_period_s = 0.05;   // servo heartbeat period
  double heartbeat_timeout_s = 0.25;  // bridge: no heartbeat for this long -> servo silent
  double feedback_timeout_s = 0.25;   // bridge: commands sent but no valid feedback this long
  double command_timeout_s = 0.25;    // bridge: the caller stopped sending
  // bridge: bus-off is a fail-safe cause once the interface itself (not an error frame) has
  // reported it for this long.
  double bus_off_confirm_s = 0.1;
};

struct FailSafeConfig {
  FailSafeMode mode = FailSafeMode::kHoldLast;
  bool latch = false;  // true: stay in fail-safe until Reset(), even when the cause clears
};

// Before step 0 of every run the bridge drives each servo to its initial position with run-start
// commands (mode 3) and reports ready only when every surface is there and still.
struct RunStartConfig {
  bool enabled = true;
  double tolerance_deg = 0.05;    // |position - initial| at most this
  double still_degps = 0.5;       // |rate| at most this
  int settle_commands = 10;       // ... in this many consecutive answers
  int max_commands = 3000;        // then the start fails, naming the surface and its position
  double answer_timeout_s = 0.1;  // a run-start command unanswered this long is sent again
};

// Lockstep: each step's feedback against the configured servo model (model_monitor.h).
struct ModelCheckConfig {
  bool enabled = true;
  double tolerance_deg = 0.05;
  bool fatal = false;  // true: the first divergent step ends the run, named
};

struct BusConfig {
  // "socketcan" (interface: any interface name), "cannelloni" (CAN frames over UDP for hosts
  // without SocketCAN or a remote gateway; interface: "local=IP:PORT,remote=IP:PORT[,batch=N]",
  // see cannelloni_spec.h) or "memory" (tests).
  std::string backend = "socketcan";
  std::string interface = "vcan0";
  // 0: off. 500000 or 1000000: the servo emulator delays and serializes frames as a real bus of
  // that bit rate would (worst-case bit stuffing), because vcan itself has no timing.
  int64_t bitrate_emulation_bps = 0;
};

struct CanMappingConfig {
  BusConfig bus;
  E2eConfig e2e;
  TimingConfig timing;
  FailSafeConfig failsafe;
  RunStartConfig run_start;
  ModelCheckConfig model_check;
  std::array<ServoChannelConfig, kSurfaceCount> servos;
};

// The protocol's default IDs (README.md, hgv_actuators.dbc), as used by config/can/*.yaml.
CanMappingConfig DefaultCanMapping();

}  // namespace hgv::can
