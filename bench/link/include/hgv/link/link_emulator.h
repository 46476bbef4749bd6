#pragma once
// The bench's link emulator (hgv_link_emulator), like a hardware WAN emulator in a lab: for each
// shaped netns host a TAP pair, the host's `eth0` made inside its namespace and a TAP here (the
// launcher's namespace) that the launcher puts on the hub bridge in place of a veth. What the
// host sends goes through a DelayLine (delay, seeded loss), as netem on its eth0 would: one delay
// per hop; toward the host frames pass at once. One thread, epoll over every descriptor, a
// timerfd armed on the earliest release (absolute CLOCK_MONOTONIC; optionally early, then polling
// until due), timer slack 1 ns, and SCHED_FIFO when asked and permitted. SIGTERM/SIGINT/SIGHUP (and
// the launcher's death: PR_SET_PDEATHSIG) end it; it then writes every link's counters as JSON.

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "hgv/link/link_spec.h"

namespace hgv::link {

struct EmulatorOptions {
  std::vector<LinkSpec> links;
  std::uint64_t seed = 1;           // the run's seed (each link's loss generator derives from it)
  std::string report_path;          // the counters' JSON, written when it stops
  int fifo_priority = 0;            // 0: the default scheduler
  std::size_t queue_frames = 4096;  // per link: frames in flight before overflow drops
  // Wake this much before a release and poll (epoll without waiting) until it is due: a timer
  // wake-up on a virtual machine is late by tens of us, a poll by about one. Costs a CPU for the
  // window before each release; 0: sleep on the timer alone.
  std::int64_t spin_ns = 0;
};

class LinkEmulator {
 public:
  // Makes every TAP and the timer. Throws std::runtime_error naming the host and what failed.
  explicit LinkEmulator(EmulatorOptions options);
  ~LinkEmulator();
  LinkEmulator(const LinkEmulator&) = delete;
  LinkEmulator& operator=(const LinkEmulator&) = delete;

  // Says `ready` on `ready` (the TAPs exist), forwards until a stop signal, writes the report.
  // Returns the process exit code.
  int Run(std::ostream& ready);

 private:
  struct Link;
  void SetUpScheduling();
  void ReadFromHost(Link& link);
  void ReadFromHub(Link& link);
  void ReleaseDue();
  std::int64_t NextRelease() const;  // -1: nothing queued
  void ArmTimer(std::int64_t next);
  void WriteReport() const;

  EmulatorOptions options_;
  std::vector<std::unique_ptr<Link>> links_;
  int epoll_ = -1, timer_ = -1, signals_ = -1;
  std::string scheduling_;  // what it got, for the report
  std::vector<std::uint8_t> buffer_;
};

}  // namespace hgv::link
