#pragma once
// What hgv_link_emulator is asked to emulate, one link per shaped host, as the launcher passes it
// on the command line (`--link NAME,HOLDER_PID,HUB_TAP,DELAY_S,LOSS_PCT`), and the counters it
// reports for each when it stops (logs/link_emulator.json, summary.json's placement.links).

#include <sys/types.h>

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "hgv/link/delay_line.h"

namespace hgv::link {

struct LinkSpec {
  std::string host;     // the host's name (bench.hosts)
  pid_t holder = 0;     // a process in the host's network namespace: its eth0 is made there
  std::string hub_tap;  // the TAP in the emulator's own namespace, for the hub bridge
  double delay_s = 0.0;
  double loss_pct = 0.0;
};

// Parses "NAME,HOLDER_PID,HUB_TAP,DELAY_S,LOSS_PCT". Throws std::invalid_argument naming the
// field that is missing or wrong.
LinkSpec ParseLinkSpec(const std::string& text);
std::string FormatLinkSpec(const LinkSpec& spec);

// The seed of host index `index`'s delay line from the run's seed: different hosts draw
// different losses, every run of the same seed the same ones.
std::uint64_t LinkSeed(std::uint64_t run_seed, std::size_t index);

// Counters of one link: the delayed direction (host -> hub) and the direct one.
struct DirectCounters {
  std::uint64_t frames = 0;
  std::uint64_t dropped_write = 0;  // the device refused the frame (its queue full)
};
nlohmann::json LinkReport(const LinkSpec& spec, const DelayLine& toward_hub,
                          std::uint64_t toward_hub_write_errors, const DirectCounters& toward_host);

}  // namespace hgv::link
