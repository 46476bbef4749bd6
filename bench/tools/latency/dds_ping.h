#pragma once
// Bare Fast DDS ping-pong with the bench's own QoS file: the ping writes `measurement` samples
// (writer profile `ping_profile`, default "measurement"), the pong answers each on
// `surface_command` (profile `pong_profile`, default "surface_command"), profiles loaded by name
// from the bench's XML file, on a participant profile of it. Same sample types as the loop. The
// wait is either the participants' own (a Wakeup notified by the reader's listener) or a WaitSet
// in the loop thread with no listener at all (dds_ping_links.h): Fast DDS's floor for the same
// transport and QoS. Alternative profiles of the file (data-sharing, UDP loopback, ...) are
// measured by naming them.
// The pong puts its CLOCK_MONOTONIC receive time into the answer's stamp.source_time_ns (both
// processes are on one host, one clock), so each direction is timed apart as well as the round
// trip. Pings go out on absolute deadlines at rate_hz, as the plant's measurements do.

#include <atomic>
#include <cstdint>
#include <string>

#include "hgv/realtime/latency_histogram.h"

namespace hgv::latency {

enum class DdsWait { kListener, kWaitSet };
// "listener" / "waitset"; Parse throws std::invalid_argument naming the word.
const char* DdsWaitName(DdsWait wait);
DdsWait ParseDdsWait(const std::string& word);

struct DdsPingOptions {
  std::string qos_file;  // the bench's QoS profiles (config/qos/hgv_qos.xml)
  std::string participant_profile = "hgv_participant_shm";
  std::string ping_profile = "measurement";      // ping writer and pong reader
  std::string pong_profile = "surface_command";  // pong writer and ping reader
  DdsWait wait = DdsWait::kListener;
  int domain_id = 0;
  uint64_t count = 10000;   // timed pings
  uint64_t warmup = 200;    // untimed pings first
  double rate_hz = 1000.0;  // 0: back to back
  double timeout_s = 0.1;   // a ping unanswered this long is lost
  double match_timeout_s = 60.0;
  // "": unsecured. Else DDS-Security: the folder of the two sides' security profiles
  // (hgv/dds/security.h), latency_ping.xml and latency_pong.xml, for the certificates of the
  // same names.
  std::string security_dir;
};

struct DdsPingResult {
  realtime::LatencyHistogram rtt;       // before write -> answer taken
  realtime::LatencyHistogram forward;   // before write -> pong took the ping
  realtime::LatencyHistogram backward;  // pong took the ping -> answer taken (incl. its write)
  realtime::LatencyHistogram write;     // the ping's write() call alone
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
