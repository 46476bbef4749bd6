#include "hgv/launcher/run_namespace.h"

#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "hgv/config/can_placement.h"

namespace hgv::launcher {

namespace {

void Ip(const std::string& args) {
  const std::string cmd = "ip " + args + " 2>&1";
  if (std::system(cmd.c_str()) != 0) {
    throw std::runtime_error("split placement: 'ip " + args +
                             "' failed inside the run's network namespace; nothing was started");
  }
}

}  // namespace

void EnterRunNetworkNamespace() {
  if (!std::filesystem::exists("/dev/net/tun")) {
    throw std::runtime_error(
        "split placement needs /dev/net/tun (the guest's tap); use bench.can.environment: "
        "all_in_guest; nothing was started");
  }
  if (unshare(CLONE_NEWNET) != 0) {
    throw std::runtime_error(std::string("split placement: cannot make the run's network "
                                         "namespace (unshare: ") +
                             strerror(errno) +
                             "; it needs root): use bench.can.environment: all_in_guest; "
                             "nothing was started");
  }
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

std::string CurrentNetworkNamespace() {
  std::error_code ec;
  const auto target = std::filesystem::read_symlink("/proc/self/ns/net", ec);
  return ec ? std::string("unknown") : target.string();
}

}  // namespace hgv::launcher
