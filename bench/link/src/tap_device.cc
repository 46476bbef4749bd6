#include "hgv/link/tap_device.h"

#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace hgv::link {

namespace {

std::runtime_error Failure(const std::string& name, const std::string& call) {
  return std::runtime_error("TAP " + name + ": " + call + ": " + std::strerror(errno));
}

int OpenHere(const std::string& name) {
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Failure(name, "open /dev/net/tun");
  ifreq ifr{};
  ifr.ifr_flags = IFF_TAP | IFF_NO_PI;
  std::strncpy(ifr.ifr_name, name.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd, TUNSETIFF, &ifr) != 0) {
    const int err = errno;
    close(fd);
    errno = err;
    throw Failure(name, "TUNSETIFF");
  }
  return fd;
}

}  // namespace

int OpenTap(const std::string& name, const std::string& netns) {
  if (netns.empty()) return OpenHere(name);
  const int own = open("/proc/self/ns/net", O_RDONLY | O_CLOEXEC);
  if (own < 0) throw Failure(name, "open /proc/self/ns/net");
  const int target = open(netns.c_str(), O_RDONLY | O_CLOEXEC);
  if (target < 0 || setns(target, CLONE_NEWNET) != 0) {
    const int err = errno;
    if (target >= 0) close(target);
    close(own);
    errno = err;
    throw Failure(name, "enter " + netns);
  }
  close(target);
  int fd = -1;
  std::string error;
  try {
    fd = OpenHere(name);
  } catch (const std::exception& e) {
    error = e.what();
  }
  // Back home before anything else: the next device, and the hub's TAP, belong here.
  if (setns(own, CLONE_NEWNET) != 0) {
    close(own);
    if (fd >= 0) close(fd);
    throw Failure(name, "return to its own network namespace");
  }
  close(own);
  if (!error.empty()) throw std::runtime_error(error + " (in " + netns + ")");
  return fd;
}

}  // namespace hgv::link
