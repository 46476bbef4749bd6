#include "guest_boot.h"

#include "hgv/report/repo_script.h"

namespace hgv::launcher {

void WriteGuestPreamble(std::ostream& init, const std::string& interface, const GuestBoot& boot) {
  const std::string iface = report::ShellQuote(interface);
  init << "export PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root\n"
          "mount -t proc proc /proc; mount -t sysfs sys /sys\n";
  if (boot.shared_memory) init << "mkdir -p /dev/shm && mount -t tmpfs tmpfs /dev/shm\n";
  init << "ip link set lo up\n"
          "M=/usr/lib/uml/modules/$(uname -r)/kernel\n"
          "for m in net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko"
       << (boot.netem ? " net/sched/sch_netem.ko" : "") << "; do insmod $M/$m; done\n";
  if (boot.netem) {
    init << "# echo=1: frames loop back after the qdisc, so tc netem on the interface acts on "
            "them.\n";
  }
  init << "insmod $M/drivers/net/can/vcan.ko" << (boot.netem ? " echo=1" : "") << "\n"
       << "ip link add dev " << iface << " type vcan && ip link set up " << iface << "\n";
}

std::vector<std::string> GuestKernelArgv(const bench::BenchConfig::Uml& uml,
                                         const std::string& init,
                                         const std::vector<std::string>& extra) {
  std::vector<std::string> argv{"/usr/bin/" + uml.kernel,
                                "mem=" + std::to_string(uml.memory_mb) + "M",
                                "root=/dev/root",
                                "rootfstype=hostfs",
                                "rootflags=/",
                                "rw",
                                "quiet",
                                "init=" + init};
  argv.insert(argv.end(), extra.begin(), extra.end());
  argv.insert(argv.end(), {"con=null", "con0=fd:0,fd:1"});
  return argv;
}

}  // namespace hgv::launcher
