#pragma once
// The bench across hosts (bench.hosts with a netns or remote host; hgv/config/host_placement.h):
// the run's QoS file with the cross-host participant profile, the Fast DDS Discovery Server's
// command, and where each participant ran, for the record and the console.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

// The participant profiles of config/qos/hgv_hosts_participant.xml.
inline constexpr const char* kHostsClientProfile = "hgv_participant_hosts_client";
inline constexpr const char* kHostsMulticastProfile = "hgv_participant_hosts_multicast";

// Writes <out_dir>/dds/hgv_qos_hosts.xml (the plan's QoS file with the template's UDP-only
// profiles added, the discovery server's locator filled in, data-sharing off) and points the
// plan's bench.dds.qos_profiles and participant_profile at it (plan and document). Throws
// std::runtime_error naming the file that cannot be read or written.
void UseHostsQos(config::ResolvedRunPlan& resolved, const std::string& out_dir);

// fast-discovery-server -i 0 -l ADDRESS -p PORT (bench.hosts' discovery_server host).
std::vector<std::string> DiscoveryServerArgv(const bench::BenchConfig& bench);
// "ADDRESS:PORT" of the discovery server.
std::string DiscoveryServerLocator(const bench::BenchConfig& bench);

// The name bench.hosts places a process of the run under: candump and a user's actuator run
// beside the servo emulator; every other process under its own name.
std::string PlacementName(const std::string& process);

// summary.json's `placement`: per participant its host, kind and address; the DDS transport per
// topic as the run's profile makes it; the discovery (multicast, or the server and where).
nlohmann::json PlacementSummary(const bench::BenchConfig& bench);
// The same in one line per host, for the console.
std::string DescribePlacement(const bench::BenchConfig& bench);
// placement.links (HostNamespaces::StopLinks) in one line per shaped host, for the console.
std::string DescribeLinks(const nlohmann::json& links);

}  // namespace hgv::launcher
