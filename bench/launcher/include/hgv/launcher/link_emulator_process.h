#pragma once
// The launcher's side of the bench's link emulator (hgv/link/link_emulator.h): starts
// hgv_link_emulator for the netns hosts whose netem it applies, waits until it says its TAPs
// exist, and at the end stops it and reads back its counters (logs/link_emulator.json). It runs
// in the launcher's own network namespace like every child (PR_SET_PDEATHSIG: it ends with the
// launcher), so its TAPs exist only there and in the hosts' namespaces, and vanish with it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/link/link_spec.h"

namespace hgv::launcher {

class ChildProcess;

struct LinkSettings {
  std::string out_dir;     // the run folder: logs/link_emulator.{log,json}
  std::uint64_t seed = 1;  // the scenario's seed: the loss pattern
  int fifo_priority = 0;   // real-time runs: SCHED_FIFO for the emulator (0: none)
  double spin_us = 0.0;    // real-time runs: poll before each release (LinkEmulatorSpinUs)
  double start_timeout_s = 10.0;
};

class LinkEmulatorProcess {
 public:
  // Throws std::runtime_error naming the emulator's own error (its log) if it does not get ready.
  LinkEmulatorProcess(const std::vector<link::LinkSpec>& links, const LinkSettings& settings);
  ~LinkEmulatorProcess();
  LinkEmulatorProcess(const LinkEmulatorProcess&) = delete;
  LinkEmulatorProcess& operator=(const LinkEmulatorProcess&) = delete;

  // Stops it (once) and returns its report: `links` per host, `scheduling`, and `exit` (how it
  // ended; a report missing says why).
  nlohmann::json Stop();
  int pid() const;

 private:
  std::unique_ptr<ChildProcess> child_;
  std::string report_path_;
  nlohmann::json report_;
  bool stopped_ = false;
};

// The emulator's SCHED_FIFO priority for a run: in real time one above the highest participant's
// (a hardware link does not wait for the hosts' CPUs), at least 1, at most 98; 0 in lockstep.
int LinkEmulatorPriority(bool realtime, const std::vector<int>& participant_priorities);
// How long before each release the emulator polls instead of sleeping: in real time
// kLinkSpinUs (a timer wake-up here is late by ~40 us at the median), 0 in lockstep (where only
// the order of frames matters, not their time).
inline constexpr double kLinkSpinUs = 100.0;
inline double LinkEmulatorSpinUs(bool realtime) {
  return realtime ? kLinkSpinUs : 0.0;
}

}  // namespace hgv::launcher
