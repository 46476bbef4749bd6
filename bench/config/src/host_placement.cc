#include "hgv/config/host_placement.h"

#include <arpa/inet.h>

#include <algorithm>
#include <map>
#include <regex>

#include "hgv/config/bench_config.h"
#include "hgv/config/enum_table.h"
#include "hgv/config/yaml_reader.h"
#include "host_reader.h"

namespace hgv::bench {

namespace {

using config::EnumTable;
using config::YamlReader;

const EnumTable<HostKind> kHostKinds{
    {HostKind::kLocal, "local"}, {HostKind::kNetns, "netns"}, {HostKind::kRemote, "remote"}};
const EnumTable<HostConfig::Shaper> kShapers{{HostConfig::Shaper::kEmulator, "emulator"},
                                             {HostConfig::Shaper::kTcNetem, "tc-netem"}};
const char* const kPlaceable[] = {"plant", "controller", "bridge", "servo_emulator",
                                  "discovery_server"};

bool Placeable(const std::string& name) {
  return std::find(std::begin(kPlaceable), std::end(kPlaceable), name) != std::end(kPlaceable);
}

// A unicast IPv4 address a remote machine can have (not any, loopback, multicast or broadcast:
// the others must reach it).
bool RemoteAddress(const std::string& text) {
  in_addr a{};
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) return false;
  const std::uint32_t h = ntohl(a.s_addr);
  const std::uint32_t first = h >> 24;
  return h != 0 && first != 127 && first < 224;
}

void ReadAddress(YamlReader& host, int netns_index, HostConfig& h) {
  if (h.kind == HostKind::kRemote) {
    h.address = host.String("address");
    if (!RemoteAddress(h.address)) {
      host.Fail("address",
                "must be the remote machine's unicast IPv4 address (got '" + h.address + "')");
    }
  } else if (h.kind == HostKind::kNetns) {
    h.address = NetnsHostAddress(netns_index);
    // A plan states the decided address; a config that writes another one is told what it is.
    if (host.Has("address") && host.String("address") != h.address) {
      host.Fail("address", "a netns host's address is decided by the launcher (" + h.address +
                               " for this one, in " + kNetnsSubnet + "): leave it out");
    }
  } else if (host.Has("address") && !host.String("address").empty()) {
    // The launcher's machine as the remote hosts reach it (where the discovery server listens).
    h.address = host.String("address");
    if (!RemoteAddress(h.address)) {
      host.Fail("address",
                "must be this machine's unicast IPv4 address on the hosts' network "
                "(got '" +
                    h.address + "')");
    }
  }
}

void ReadNetem(YamlReader& host, HostConfig& h) {
  if (!host.Has("netem")) return;
  YamlReader netem = host.Map("netem");
  h.netem.configured = true;
  h.netem.delay_ms = netem.NumberIn("delay_ms", 0.0, 0.0, 1000.0);
  h.netem.loss_pct = netem.NumberIn("loss_pct", 0.0, 0.0, 100.0);
  h.netem.shaper = netem.Enum("shaper", kShapers, HostConfig::Shaper::kEmulator);
  netem.Finish();
  if (h.kind != HostKind::kNetns) {
    host.Fail("netem", "only a netns host's link is the launcher's to shape");
  }
}

HostConfig ReadHost(YamlReader host, const std::string& name, int netns_index,
                    std::map<std::string, std::string>& placed) {
  HostConfig h;
  h.name = name;
  h.kind = host.Enum("kind", kHostKinds);
  ReadAddress(host, netns_index, h);
  ReadNetem(host, h);
  for (const YamlReader& item : host.List("participants")) {
    const std::string p = item.AsString();
    if (!Placeable(p)) {
      item.FailHere("unknown participant '" + p +
                    "' (plant, controller, bridge, servo_emulator, discovery_server)");
    }
    if (placed.count(p)) item.FailHere("'" + p + "' is already placed on host " + placed[p]);
    placed[p] = name;
    h.participants.push_back(p);
  }
  host.Finish();
  return h;
}

// What follows for the rest of the bench section.
void CheckPlacement(YamlReader& root, const BenchConfig& b, const HostsConfig& hosts,
                    const std::map<std::string, std::string>& placed) {
  const bool can = b.actuator_path == ActuatorPath::kCan;
  for (const char* p : {"plant", "controller", "bridge", "servo_emulator"}) {
    const bool needed = can || (std::string(p) != "bridge" && std::string(p) != "servo_emulator");
    if (needed && !placed.count(p)) root.Fail("hosts", std::string("'") + p + "' is on no host");
    if (!needed && placed.count(p)) {
      root.Fail("hosts", std::string("'") + p + "' is placed, but actuator_path plant has none");
    }
  }
  if (can && placed.at("bridge") != placed.at("servo_emulator")) {
    root.Fail("hosts", "the servo emulator must be on the bridge's host (" + placed.at("bridge") +
                           "): CAN is a local bus");
  }
  if (!hosts.cross_host()) return;
  // Debian's Fast DDS 2.9.1: a secured server's GUID prefix is derived from its certificate,
  // and even with the clients naming that prefix, each client's security manager rejects the
  // builtin endpoints the server relays back (measured for issue 15): not offered until solved.
  if (b.dds.security && hosts.discovery_server()) {
    root.Fail("hosts",
              "bench.dds.security: on with a discovery_server is not supported (the "
              "secured Fast DDS Discovery Server does not match secured clients here); "
              "leave discovery_server out (multicast discovery) or security off");
  }
  const HostConfig* local = hosts.HostOf("discovery_server");
  if (local && AddressOf(hosts, "discovery_server").empty()) {
    root.Fail("hosts", "the discovery server on host " + local->name +
                           " needs that host's address (address: its IPv4 on the hosts' network)");
  }
  if (b.can.environment == CanEnvironment::kSplit ||
      b.can.environment == CanEnvironment::kAllInGuest) {
    root.Fail("hosts", "several hosts need bench.can.environment host (got " +
                           std::string(ToString(b.can.environment)) + ")");
  }
  const HostConfig* bridge = hosts.HostOf("bridge");
  if (can && bridge && bridge->kind == HostKind::kNetns && b.can.backend != "cannelloni") {
    root.Fail("hosts", "the bridge on netns host " + bridge->name +
                           " needs bench.can.backend: cannelloni (the CAN link on that "
                           "namespace's loopback; a vcan of this machine is not in it)");
  }
}

}  // namespace

HostsConfig ReadHosts(YamlReader& root, const BenchConfig& b) {
  HostsConfig hosts;
  if (!root.Has("hosts")) return hosts;
  YamlReader map = root.Map("hosts");
  std::map<std::string, std::string> placed;
  int netns = 0, local = 0;
  for (const auto& entry : map.Merged()) {
    const std::string name = entry.first.Scalar();
    if (!std::regex_match(name, std::regex("[A-Za-z0-9_-]{1,32}"))) {
      map.Fail(name, "a host name is 1 to 32 letters, digits, '_' or '-'");
    }
    HostConfig h = ReadHost(map.Map(name), name, netns, placed);
    if (h.kind == HostKind::kNetns) ++netns;
    if (h.kind == HostKind::kLocal && ++local > 1) {
      map.Fail(name, "a second local host: the launcher's host is one");
    }
    hosts.hosts.push_back(std::move(h));
  }
  if (netns > 200) map.FailHere("at most 200 netns hosts");
  for (const HostConfig& h : hosts.hosts) {
    if (netns > 0 && h.kind == HostKind::kLocal && !h.address.empty()) {
      map.Map(h.name).Fail("address", std::string("with netns hosts the launcher's host is ") +
                                          kNetnsHubAddress + " (the hub's): leave it out");
    }
  }
  map.Finish();
  if (!hosts.hosts.empty()) CheckPlacement(root, b, hosts, placed);
  return hosts;
}

YAML::Node HostsDocument(const HostsConfig& hosts) {
  YAML::Node n(YAML::NodeType::Map);
  for (const HostConfig& h : hosts.hosts) {
    YAML::Node host;
    host["kind"] = ToString(h.kind);
    host["address"] = h.address;
    if (h.netem.configured) {
      host["netem"]["delay_ms"] = h.netem.delay_ms;
      host["netem"]["loss_pct"] = h.netem.loss_pct;
      host["netem"]["shaper"] = ToString(h.netem.shaper);
    }
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string& p : h.participants) list.push_back(p);
    host["participants"] = list;
    n[h.name] = host;
  }
  return n;
}

bool HostsConfig::cross_host() const {
  return std::any_of(hosts.begin(), hosts.end(),
                     [](const HostConfig& h) { return h.kind != HostKind::kLocal; });
}

bool HostsConfig::any_netns() const {
  return std::any_of(hosts.begin(), hosts.end(),
                     [](const HostConfig& h) { return h.kind == HostKind::kNetns; });
}

const HostConfig* HostsConfig::HostOf(const std::string& participant) const {
  for (const HostConfig& h : hosts) {
    if (std::find(h.participants.begin(), h.participants.end(), participant) !=
        h.participants.end()) {
      return &h;
    }
  }
  return nullptr;
}

std::string NetnsHostAddress(int index) {
  return "198.51.100." + std::to_string(10 + index);
}

std::string LauncherHostAddress(const HostsConfig& hosts) {
  if (hosts.any_netns()) return kNetnsHubAddress;
  for (const HostConfig& h : hosts.hosts) {
    if (h.kind == HostKind::kLocal) return h.address;
  }
  return "";
}

std::string AddressOf(const HostsConfig& hosts, const std::string& participant) {
  const HostConfig* h = hosts.HostOf(participant);
  return h == nullptr || h->kind == HostKind::kLocal ? LauncherHostAddress(hosts) : h->address;
}

const char* ToString(HostKind kind) {
  return kHostKinds.Name(kind);
}

const char* ToString(HostConfig::Shaper shaper) {
  return kShapers.Name(shaper);
}

}  // namespace hgv::bench
