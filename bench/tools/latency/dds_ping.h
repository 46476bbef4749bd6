#pragma once
// Bare Fast DDS ping-pong with the bench's own QoS: the ping writes `measurement` samples (writer
// profile "measurement"), the pong answers each on `surface_command` (profile "surface_command"),
// both profiles loaded by name from the bench's XML file, on the bench's participant profile.
// Same sample types, same profiles and the same wait (a Wakeup notified by the reader's listener)
// as the participants: what this measures is what one DDS hop of the loop costs at the least.
// The pong puts its CLOCK_MONOTONIC receive time into the answer's stamp.source_time_ns (both
// processes are on one host, one clock), so each direction is timed apart as well as the round
// trip. Pings go out on absolute deadlines at rate_hz, as the plant's measurements do.

#include <atomic>
#include <cstdint>
#include <string>

#include "hgv/realtime/latency_histogram.h"

namespace hgv::latency {

struct DdsPingOptions {
  std::string qos_file;  // the bench's QoS profiles (config/qos/hgv_qos.xml)
  std::string participant_profile = "hgv_participant_shm";
  int domain_id = 0;
  uint64_t count = 10000;      // timed pings
  uint64_t warmup = 200;       // untimed pings first
  double rate_hz = 1000.0;     // 0: back to back
  double timeout_s = 0.1;      // a ping unanswered this long is lost
  double match_timeout_s = 60.0;
};

struct DdsPingResult {
  realtime::LatencyHistogram rtt;       // before write -> answer taken
  realtime::LatencyHistogram forward;   // before write -> pong took the ping
  realtime::LatencyHistogram backward;  // pong took the ping -> answer taken (incl. its write)
  uint64_t sent = 0;
  uint64_t lost = 0;
  uint64_t stray = 0;  // answers to an earlier ping (arrived after its timeout)
  uint64_t write_failures = 0;
};

// Throws std::runtime_error (naming the profile or what did not match in time) or
// std::invalid_argument for a zero count, negative rate or non-positive timeout.
DdsPingResult RunDdsPing(const DdsPingOptions& options);

// Answers pings until `stop` is set (checked at least every 50 ms); returns the answers sent.
uint64_t RunDdsPong(const DdsPingOptions& options, const std::atomic<bool>& stop);

}  // namespace hgv::latency
