#include "dds_variants.h"

namespace hgv::latency {

std::vector<DdsVariant> DdsVariants(bool alternatives) {
  std::vector<DdsVariant> v{
      {kMinimalDdsKey, "minimal WaitSet, loop profiles", "", "measurement", "surface_command",
       DdsWait::kWaitSet},
      {kBenchEndpointsKey, "bench endpoints, loop profiles", "", "measurement", "surface_command",
       DdsWait::kListener},
  };
  if (!alternatives) return v;
  const auto alt = [&](const std::string& profile, const std::string& what,
                       const std::string& participant = "") {
    v.push_back(
        {profile, "minimal WaitSet, " + what, participant, profile, profile, DdsWait::kWaitSet});
  };
  alt("alt_shm", "SHM transport");
  alt("alt_data_sharing", "data-sharing on");
  alt("alt_auto", "data-sharing automatic");
  alt("alt_no_positive_acks", "SHM, no positive acks");
  alt("alt_timers", "deadline + liveliness");
  v.push_back({"alt_shm_udp", "minimal WaitSet, UDP loopback", "hgv_participant_udp_loopback",
               "alt_shm", "alt_shm", DdsWait::kWaitSet});
  v.push_back({"alt_timers_listener", "bench endpoints, deadline + liveliness", "", "alt_timers",
               "alt_timers", DdsWait::kListener});
  return v;
}

}  // namespace hgv::latency
