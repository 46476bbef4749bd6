#include "hgv/launcher/host_can.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "hgv/can/bus_factory.h"
#include "hgv/config/can_placement.h"

namespace hgv::launcher {

namespace {

#ifndef AF_CAN
#define AF_CAN 29
#endif

bool KernelHasCan() {
  const int fd = socket(AF_CAN, SOCK_RAW, 1 /* CAN_RAW */);
  if (fd < 0) return false;
  close(fd);
  return true;
}

}  // namespace

bool CanInterfaceExists(const std::string& interface) {
  return std::filesystem::exists("/sys/class/net/" + interface);
}

bool HostHasCanInterface(const std::string& interface) {
  if (CanInterfaceExists(interface)) return true;
  if (geteuid() != 0 || !KernelHasCan()) return false;
  // Root on a kernel with CAN: try to make a vcan (fails harmlessly without the module).
  const std::string cmd = "(modprobe vcan || true) >/dev/null 2>&1; ip link add dev " + interface +
                          " type vcan >/dev/null 2>&1 && ip link set up " + interface;
  return std::system(cmd.c_str()) == 0 && CanInterfaceExists(interface);
}

bench::CanEnvironment ChooseCanEnvironment(const bench::BenchConfig& bench) {
  if (HostHasCanInterface(bench.can.interface)) return bench::CanEnvironment::kHost;
  return geteuid() == 0 ? bench::CanEnvironment::kSplit : bench::CanEnvironment::kAllInGuest;
}

namespace {

std::string CanPath(const config::RunPlan& plan) {
  const bench::BenchConfig& b = plan.bench;
  if (b.actuator_path != bench::ActuatorPath::kCan) {
    return "no CAN (actuator model in the plant); DDS participants on the host";
  }
  const std::string iface = b.can.interface;
  switch (b.can.environment) {
    case bench::CanEnvironment::kSplit:
      return "CAN: " + iface + " inside user-mode Linux, bridged over UDP (cannelloni format, " +
             config::kSplitHostAddress + " <-> " + config::kSplitGuestAddress +
             " inside the run's own network namespace); DDS participants on the host";
    case bench::CanEnvironment::kAllInGuest:
      return "CAN: " + iface + " inside user-mode Linux; DDS participants inside it too";
    default:
      break;
  }
  if (b.can.backend == "cannelloni") {
    return "CAN: frames over UDP in the cannelloni format (" + can::DescribeBus(plan.mapping.bus) +
           "), no CAN interface; DDS participants on the host";
  }
  return "CAN: " + iface + " on this host; DDS participants on the host";
}

}  // namespace

std::string DescribeCanPath(const config::RunPlan& plan) {
  std::string s = CanPath(plan);
  const bench::HostConfig* rig = plan.bench.hosts.HostOf("bridge");
  if (!plan.bench.hosts.cross_host()) return s;
  // Across hosts the CAN side is the bridge's host's, and the DDS participants are where
  // bench.hosts puts them (the lines that follow).
  s = s.substr(0, s.rfind("; DDS participants"));
  if (rig) s += " on host " + rig->name;
  return s + "; DDS participants on the hosts below";
}

}  // namespace hgv::launcher
