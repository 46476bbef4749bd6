#include "hgv/launcher/run_namespace.h"

#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "hgv/config/can_placement.h"

namespace hgv::launcher {

namespace {

// `prefix` is the command run before ip (nsenter into a host's namespace), `what` names the
// placement for the error.
void Ip(const std::string& args, const std::string& what = "split placement",
        const std::string& prefix = "") {
  const std::string cmd = prefix + "ip " + args + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error(what + ": 'ip " + args +
                             "' failed inside the run's network namespace; nothing was started");
  }
}

void Unshare(const std::string& what, const std::string& instead) {
  if (unshare(CLONE_NEWNET) != 0) {
    throw std::runtime_error(
        what + ": cannot make the run's network namespace (unshare: " + strerror(errno) +
        "; it needs root)" + instead + "; nothing was started");
  }
}

}  // namespace

void EnterLauncherNetworkNamespace() {
  Unshare("bench.hosts (netns hosts)", "");
  Ip("link set lo up", "bench.hosts");
}

void EnterRunNetworkNamespace() {
  if (!std::filesystem::exists("/dev/net/tun")) {
    throw std::runtime_error(
        "split placement needs /dev/net/tun (the guest's tap); use bench.can.environment: "
        "all_in_guest; nothing was started");
  }
  Unshare("split placement", ": use bench.can.environment: all_in_guest");
  // The host side's address sits on lo, not on the tap: Fast DDS derives each participant's host
  // id (GUID prefix) from the interfaces that are up and running when it starts, and the tap
  // runs only while a guest holds it, so an address there would give participants started
  // before and after a guest's boot different host ids, and shared memory would not match them.
  // The tap carries no address of its own (nor an IPv6 link-local); a route sends the guest's
  // address through it.
  const std::string tap = kSplitTapName;
  const std::string host = config::kSplitHostAddress;
  Ip("link set lo up");
  Ip("addr add " + host + "/32 dev lo");
  Ip("tuntap add dev " + tap + " mode tap");
  Ip("link set " + tap + " addrgenmode none");
  Ip("link set " + tap + " up");
  Ip("route add " + std::string(config::kSplitGuestAddress) + "/32 dev " + tap + " src " + host);
}

HostNamespaces::HostNamespaces(const bench::HostsConfig& hosts, bool block_multicast,
                               const LinkSettings& links) {
  const std::string hub = "hgvhub0";
  Ip("link add " + hub + " type bridge forward_delay 0", "bench.hosts");
  Ip("addr add " + std::string(bench::kNetnsHubAddress) + "/" +
         std::to_string(bench::kNetnsPrefixLength) + " dev " + hub,
     "bench.hosts");
  if (block_multicast) Ip("link set " + hub + " multicast off", "bench.hosts");
  Ip("link set " + hub + " up", "bench.hosts");
  // First every namespace and its link's two ends (a veth pair, or the emulator's TAP pair,
  // which needs every holder), then the addresses.
  std::vector<link::LinkSpec> emulated;
  int index = 0;
  for (const bench::HostConfig& h : hosts.hosts) {
    if (h.kind != bench::HostKind::kNetns) continue;
    const std::string hub_end = "hgvh" + std::to_string(index++);
    const pid_t pid = AddHolder(h);
    if (h.netem.emulated()) {
      emulated.push_back({h.name, pid, hub_end, h.netem.delay_ms / 1e3, h.netem.loss_pct});
    } else {
      Ip("link add " + hub_end + " type veth peer name eth0 netns " + std::to_string(pid),
         "bench.hosts." + h.name);
    }
  }
  if (!emulated.empty()) emulator_ = std::make_unique<LinkEmulatorProcess>(emulated, links);
  index = 0;
  for (const bench::HostConfig& h : hosts.hosts) {
    if (h.kind == bench::HostKind::kNetns) {
      ConfigureHost(h, "hgvh" + std::to_string(index++), block_multicast);
    }
  }
}

// The holder: a child that only holds its new namespace until it is killed (or the launcher dies).
pid_t HostNamespaces::AddHolder(const bench::HostConfig& host) {
  int ready[2];
  if (pipe(ready) != 0)
    throw std::runtime_error("bench.hosts: pipe: " + std::string(strerror(errno)));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench.hosts: fork: " + std::string(strerror(errno)));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    close(ready[0]);
    const char ok = unshare(CLONE_NEWNET) == 0 ? 1 : 0;
    (void)!write(ready[1], &ok, 1);
    close(ready[1]);
    while (true) pause();
  }
  holders_[host.name] = pid;
  shaping_[host.name] = host.netem;
  close(ready[1]);
  char ok = 0;
  const bool got = read(ready[0], &ok, 1) == 1;
  close(ready[0]);
  if (!got || ok != 1) {
    throw std::runtime_error("bench.hosts." + host.name + ": cannot make its network namespace");
  }
  return pid;
}

void HostNamespaces::ConfigureHost(const bench::HostConfig& host, const std::string& hub_end,
                                   bool block_multicast) {
  const std::string what = "bench.hosts." + host.name;
  const std::string in = "nsenter --net=" + Path(host.name) + " ";
  Ip("link set " + hub_end + " master hgvhub0", what);
  if (block_multicast) Ip("link set " + hub_end + " multicast off", what);
  Ip("link set " + hub_end + " up", what);
  Ip("link set lo up", what, in);
  Ip("addr add " + host.address + "/" + std::to_string(bench::kNetnsPrefixLength) + " dev eth0",
     what, in);
  if (block_multicast) Ip("link set eth0 multicast off", what, in);
  Ip("link set eth0 up", what, in);
  if (!host.netem.any() || host.netem.emulated()) return;
  const std::string tc = in + "tc qdisc add dev eth0 root netem delay " +
                         std::to_string(host.netem.delay_ms) + "ms loss " +
                         std::to_string(host.netem.loss_pct) + "%";
  if (std::system((tc + " 2>&1").c_str()) != 0) {
    throw std::runtime_error(what + ".netem: '" + tc.substr(in.size()) +
                             "' failed (a kernel without sch_netem answers 'Specified qdisc "
                             "kind is unknown'; netem.shaper: emulator needs none); nothing "
                             "was started");
  }
}

nlohmann::json HostNamespaces::StopLinks() {
  nlohmann::json j;
  const nlohmann::json emulator = emulator_ ? emulator_->Stop() : nlohmann::json();
  for (const auto& [name, netem] : shaping_) {
    if (!netem.shaped()) continue;
    if (netem.emulated() && emulator.contains("links") && emulator["links"].contains(name)) {
      j[name] = emulator["links"][name];
      continue;
    }
    j[name] = {{"delay_ms", netem.delay_ms},
               {"loss_pct", netem.loss_pct},
               {"applied_by", netem.emulated() ? "bench link emulator (no counters)" : "tc netem"}};
  }
  if (!emulator.is_null()) {
    j["link_emulator"] = emulator;
    j["link_emulator"].erase("links");
  }
  return j;
}

int HostNamespaces::link_emulator_pid() const {
  return emulator_ ? emulator_->pid() : -1;
}

HostNamespaces::~HostNamespaces() {
  emulator_.reset();  // its TAPs first, then the namespaces they are in
  for (const auto& [name, pid] : holders_) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
}

std::string HostNamespaces::Path(const std::string& host) const {
  auto it = holders_.find(host);
  return it == holders_.end() ? "" : "/proc/" + std::to_string(it->second) + "/ns/net";
}

std::string CurrentNetworkNamespace() {
  std::error_code ec;
  const auto target = std::filesystem::read_symlink("/proc/self/ns/net", ec);
  return ec ? std::string("unknown") : target.string();
}

}  // namespace hgv::launcher
