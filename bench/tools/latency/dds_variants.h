#pragma once
// The DDS ping-pongs of one latency benchmark run: the bench's own endpoints on the loop topics'
// profiles, the minimal WaitSet ping-pong on the same profiles and transport (the "bare DDS"
// the loop is compared with: Fast DDS's floor for the bench's QoS), and the alternatives the
// choice of the loop topics' delivery was made from (config/qos/hgv_qos.xml, profiles alt_*):
// the SHM transport, data-sharing on, Fast DDS's default (data-sharing automatic), no positive
// acks, the deadline/liveliness timers the loop topics had before, UDP on the loopback interface.

#include <string>
#include <vector>

#include "dds_ping.h"

namespace hgv::latency {

struct DdsVariant {
  std::string key;                  // in latency_bench.json: dds.<key>
  std::string what;                 // the table's row
  std::string participant_profile;  // empty: the bench's
  std::string ping_profile = "measurement";
  std::string pong_profile = "surface_command";
  DdsWait wait = DdsWait::kWaitSet;
  // DDS-Security on both sides (certificates latency_ping / latency_pong); `unsecured`: the key of
  // the same ping-pong without it, which the cost of security is the ratio to.
  bool secured = false;
  std::string unsecured;
};

// The bare DDS baseline's key.
inline constexpr const char* kMinimalDdsKey = "minimal_waitset";
// The bench's own endpoints' key (listener + Wakeup, as in every participant).
inline constexpr const char* kBenchEndpointsKey = "bench_endpoints";

// kMinimalDdsKey and kBenchEndpointsKey first, then both with DDS-Security (bench.dds.security:
// on: the loop topics' _secured profiles, data-sharing off); with `alternatives` the alt_*
// profiles after.
std::vector<DdsVariant> DdsVariants(bool alternatives);

}  // namespace hgv::latency
