// hgv_link_emulator: the bench's delaying Ethernet link between netns hosts and the hub bridge
// (hgv/link/link_emulator.h). The launcher starts it; by hand:
//   hgv_link_emulator --link sim,<holder pid>,hgvh0,0.0002,0 --seed 1 --report link.json
#include <iostream>
#include <string>
#include <vector>

#include "hgv/cmdline/app.h"
#include "hgv/link/link_emulator.h"

namespace {

struct Options {
  std::vector<std::string> links;
  std::uint64_t seed = 1;
  std::string report;
  int fifo_priority = 0;
  std::size_t queue_frames = 4096;
  double spin_us = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  hgv::cmdline::App app{"The bench's link emulator: delays and drops what netns hosts send"};
  app.AddOption("--link", o.links, "NAME,HOLDER_PID,HUB_TAP,DELAY_S,LOSS_PCT (one per host)")
      .Required();
  app.AddOption("--seed", o.seed, "the run's seed (the loss pattern)");
  app.AddOption("--report", o.report, "where the counters go (JSON) when it stops");
  app.AddOption("--fifo-priority", o.fifo_priority, "SCHED_FIFO priority, 0: none")
      .Check(hgv::cmdline::Check::Range(0, 99));
  app.AddOption("--queue-frames", o.queue_frames, "frames in flight per link")
      .Check(hgv::cmdline::Check::Range(1, 1 << 20));
  app.AddOption("--spin-us", o.spin_us, "poll this long before each release (0: timer only)")
      .Check(hgv::cmdline::Check::Range(0.0, 10000.0));
  if (const std::optional<int> exit = app.Parse(argc, argv)) return *exit;
  try {
    hgv::link::EmulatorOptions e;
    for (const std::string& l : o.links) e.links.push_back(hgv::link::ParseLinkSpec(l));
    e.seed = o.seed;
    e.report_path = o.report;
    e.fifo_priority = o.fifo_priority;
    e.queue_frames = o.queue_frames;
    e.spin_ns = static_cast<std::int64_t>(o.spin_us * 1e3);
    hgv::link::LinkEmulator emulator(std::move(e));
    return emulator.Run(std::cout);
  } catch (const std::exception& ex) {
    std::cerr << "hgv_link_emulator: " << ex.what() << "\n";
    return 1;
  }
}
