#include "dds_variants.h"

namespace hgv::latency {

std::vector<DdsVariant> DdsVariants(bool alternatives) {
  const auto plain = [](const std::string& key, const std::string& what,
                        const std::string& participant, const std::string& ping,
                        const std::string& pong, DdsWait wait) {
    return DdsVariant{key, what, participant, ping, pong, wait, false, ""};
  };
  // Secured endpoints cannot use data-sharing: the loop topics' _secured profiles (hgv_qos.xml).
  const auto secured = [](const std::string& key, const std::string& what, DdsWait wait,
                          const std::string& unsecured) {
    return DdsVariant{key,  what, "",       "measurement_secured", "surface_command_secured",
                      wait, true, unsecured};
  };
  std::vector<DdsVariant> v{
      plain(kMinimalDdsKey, "minimal WaitSet, loop profiles", "", "measurement", "surface_command",
            DdsWait::kWaitSet),
      plain(kBenchEndpointsKey, "bench endpoints, loop profiles", "", "measurement",
            "surface_command", DdsWait::kListener),
      secured("minimal_waitset_secured", "minimal WaitSet, DDS-Security", DdsWait::kWaitSet,
              kMinimalDdsKey),
      secured("bench_endpoints_secured", "bench endpoints, DDS-Security", DdsWait::kListener,
              kBenchEndpointsKey),
  };
  if (!alternatives) return v;
  const auto alt = [&](const std::string& profile, const std::string& what) {
    v.push_back(
        plain(profile, "minimal WaitSet, " + what, "", profile, profile, DdsWait::kWaitSet));
  };
  alt("alt_shm", "SHM transport");
  alt("alt_data_sharing", "data-sharing on");
  alt("alt_auto", "data-sharing automatic");
  alt("alt_no_positive_acks", "SHM, no positive acks");
  alt("alt_timers", "deadline + liveliness");
  v.push_back(plain("alt_shm_udp", "minimal WaitSet, UDP loopback", "hgv_participant_udp_loopback",
                    "alt_shm", "alt_shm", DdsWait::kWaitSet));
  v.push_back(plain("alt_timers_listener", "bench endpoints, deadline + liveliness", "",
                    "alt_timers", "alt_timers", DdsWait::kListener));
  return v;
}

}  // namespace hgv::latency
