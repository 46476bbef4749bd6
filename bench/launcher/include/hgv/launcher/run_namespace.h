#pragma once
// The split placement's network containment: the launcher moves itself into a new network
// namespace (unshare(CLONE_NEWNET)) before any DDS participant exists, so that it and every
// process it starts (participants, the user-mode-Linux guest) live there. In it: lo, and a tap
// with the host side's address (hgv/config/can_placement.h) that the guest takes as its eth0.
// The namespace has no other interface and no route out, so the guest's address is reachable only
// from inside it; it has no name and no mount holding it, so the kernel removes it, tap and all,
// when the run's last process exits, whichever way the run ends (done, Ctrl-C, a participant
// killed; children also get SIGTERM should the launcher itself die: child_process.cc).

#include <sys/types.h>

#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "hgv/config/host_placement.h"
#include "hgv/launcher/link_emulator_process.h"

namespace hgv::launcher {

inline constexpr const char* kSplitTapName = "hgvtap0";

// Enters the new namespace and sets up lo and the tap. Throws std::runtime_error saying what
// failed (not root, no /dev/net/tun, ip failed) and that nothing was started.
void EnterRunNetworkNamespace();

// The same namespace without the tap, for netns hosts (HostNamespaces): the launcher's own, lo up.
void EnterLauncherNetworkNamespace();

// bench.hosts' netns hosts: one network namespace each, made by a holder process (forked from the
// launcher, unshare(CLONE_NEWNET), then it waits; killed with the launcher: PR_SET_PDEATHSIG), so
// that no namespace has a name or a mount that could outlive the run. Each is joined to the
// launcher's namespace (EnterLauncherNetworkNamespace first) by a veth pair: its end `eth0` with
// the host's address (hgv/config/host_placement.h), the other end on the bridge hgvhub0, which
// carries the hub's address. A host with netem (what it sends is delayed and lost) and shaper
// emulator gets instead of the veth pair the link emulator's TAP pair (hgv_link_emulator: eth0 in
// its namespace, hgvhN on the bridge), with shaper tc-netem the veth and netem on its eth0; with
// block_multicast every link has multicast off, so discovery can only go through the server.
// Nothing is configured outside the launcher's own namespace; the kernel removes every namespace,
// veth and bridge when their last process exits, however the run ends.
class HostNamespaces {
 public:
  // Throws std::runtime_error naming the host and the command that failed.
  HostNamespaces(const bench::HostsConfig& hosts, bool block_multicast, const LinkSettings& links);
  ~HostNamespaces();
  HostNamespaces(const HostNamespaces&) = delete;
  HostNamespaces& operator=(const HostNamespaces&) = delete;

  // /proc/<holder>/ns/net of netns host `host`; "" for any other host.
  std::string Path(const std::string& host) const;

  // Stops the link emulator (if any) and returns summary.json's placement.links: per shaped host
  // its delay, loss, what applied it, and the emulator's counters; `link_emulator`: how it ran.
  nlohmann::json StopLinks();
  int link_emulator_pid() const;

 private:
  pid_t AddHolder(const bench::HostConfig& host);
  void ConfigureHost(const bench::HostConfig& host, const std::string& hub_end,
                     bool block_multicast);
  std::map<std::string, pid_t> holders_;
  std::map<std::string, bench::HostConfig::Netem> shaping_;
  std::unique_ptr<LinkEmulatorProcess> emulator_;
};

// This process's network namespace, as the kernel names it ("net:[4026532297]").
std::string CurrentNetworkNamespace();

}  // namespace hgv::launcher
