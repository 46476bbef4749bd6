#pragma once
// `bench.hosts`: which host each participant of the bench runs on. Without the section every
// participant runs on the launcher's own host, as before (the default). With it, each named host
// has a kind:
//   local:  the launcher's host (at most one; the participants run beside the launcher);
//   netns:  a network namespace the launcher makes for the run (a simulated machine), joined to
//           the launcher's by a veth pair on a bridge inside the launcher's own namespace, with
//           its address decided by the launcher (kNetnsSubnet) and an optional netem on its link;
//   remote: a real machine at `address`: the launcher prints the exact command to start each
//           participant there and waits for it, as for `bench.participants.X: external`.
// Each host lists its `participants` (plant, controller, bridge, servo_emulator, and
// discovery_server: the Fast DDS Discovery Server, the only discovery across hosts when placed).
// Every participant of the run is placed exactly once; the servo emulator beside the bridge (CAN
// is a local bus).
//
// The netns addresses are in 198.51.100.0/24 (RFC 5737 TEST-NET-2, documentation only, never
// routed): they exist only on the veth links inside the namespaces the launcher owns, none of
// which has a route to anything else.

#include <string>
#include <vector>

namespace hgv::bench {

enum class HostKind { kLocal, kNetns, kRemote };

struct HostConfig {
  std::string name;
  HostKind kind = HostKind::kLocal;
  // remote: as given; netns: decided (kNetnsSubnet); local: as given (how remote hosts reach
  // the launcher's machine) or "" (with netns hosts: the hub's, kNetnsHubAddress).
  std::string address;
  // netem: {delay_ms, loss_pct, shaper}: what the host sends on its link is delayed and lost.
  // shaper emulator (default): the bench's link emulator (hgv_link_emulator, bench/link) carries
  // the link in user space, on any kernel; tc-netem: `tc qdisc ... netem` on the host's eth0,
  // which needs the kernel's sch_netem (this machine's kernel has none: the run stops at start).
  enum class Shaper { kEmulator, kTcNetem };
  struct Netem {
    double delay_ms = 0.0;  // added to every packet the host sends on its link
    double loss_pct = 0.0;
    Shaper shaper = Shaper::kEmulator;
    bool configured = false;  // the key is there: with the emulator, even 0 ms goes through it
    bool any() const { return delay_ms > 0.0 || loss_pct > 0.0; }
    bool emulated() const { return configured && shaper == Shaper::kEmulator; }
    bool shaped() const { return any() || emulated(); }
  } netem;
  std::vector<std::string> participants;
};

struct HostsConfig {
  std::vector<HostConfig> hosts;  // empty: every participant on the launcher's host
  int discovery_port = 11811;     // the discovery server's UDP port (where one is placed)

  // Some participant runs on another host than the launcher's (netns or remote).
  bool cross_host() const;
  bool any_netns() const;
  // The host `participant` is placed on; nullptr: the launcher's own (no bench.hosts).
  const HostConfig* HostOf(const std::string& participant) const;
  bool discovery_server() const { return HostOf("discovery_server") != nullptr; }
};

// The launcher's side of the netns links: the bridge inside its own namespace.
inline constexpr const char* kNetnsSubnet = "198.51.100.0/24";
inline constexpr const char* kNetnsHubAddress = "198.51.100.1";
inline constexpr int kNetnsPrefixLength = 24;
// The i-th netns host (0-based, in the order written): 198.51.100.(10 + i).
std::string NetnsHostAddress(int index);

// The address the launcher's host is reached at by the others: the hub's when netns hosts exist,
// else the local host's address if given, else "".
std::string LauncherHostAddress(const HostsConfig& hosts);
// The address of the host of `participant`: its host's, or the launcher host's.
std::string AddressOf(const HostsConfig& hosts, const std::string& participant);

const char* ToString(HostKind kind);
const char* ToString(HostConfig::Shaper shaper);

}  // namespace hgv::bench
