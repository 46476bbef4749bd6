#include "hgv/launcher/host_can.h"

#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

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

}  // namespace hgv::launcher
