#pragma once
// One launcher session where the bench's DDS side runs (the host, its split placement's network
// namespace, or the all-in-guest placement's user-mode Linux): for each controller of the config,
// start the participants, wait until every one is discovered, matched and ready, start the run,
// supervise it, stop everyone, and write the record.

#include <map>
#include <string>

#include "hgv/config/run_plan.h"

namespace hgv::launcher {

class ClockResponders;
class HostNamespaces;

struct SessionOptions {
  std::string out_dir;            // exists
  std::string environment;        // bench.can.environment as decided: host, split or all_in_guest
  std::string stop_file;          // if it appears, stop as on Ctrl-C (the UML guest's Ctrl-C)
  std::string network_namespace;  // split placement: the run's ("net:[...]"), for the summary
  // bench.hosts' netns hosts: host name -> its namespace (/proc/<pid>/ns/net), where the
  // participants placed there are started.
  std::map<std::string, std::string> host_netns;
  const ClockResponders* clocks = nullptr;  // across hosts: the clock offsets' responders
  HostNamespaces* hosts = nullptr;          // netns hosts: their links, stopped before the summary
};

// <out_dir>/can_mapping.yaml: with bench.participants.servo_emulator external, the plan's
// can_mapping as a plain mapping file for whoever starts the servos (the launcher writes it).
std::string ExternalCanMappingPath(const std::string& out_dir);

// Runs the plan written at plan.path (every participant reads it). Returns the exit code: 0
// complete, 1 a run failed (the record is kept), 130 interrupted.
int RunSession(const config::RunPlan& plan, const SessionOptions& options);

}  // namespace hgv::launcher
