#pragma once
// The clock offsets of a bench across hosts: how far each host's CLOCK_MONOTONIC (the clock of
// the latency logs) is from the launcher host's, measured NTP-style before and after the run.
// A responder per netns host, in its namespace, answers UDP pings on the host's own address with
// the times it received and sent them (t2, t3); the launcher stamps send and receipt (t1, t4).
// Of all exchanges the one with the smallest round trip counts: offset = ((t2 - t1) + (t3 - t4))
// / 2, uncertainty = round trip / 2 (the true offset lies within it whatever the asymmetry).
// Remote hosts have no responder the launcher could start: their offsets are "not measured".

#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hgv/config/host_placement.h"

namespace hgv::launcher {

inline constexpr int kClockPort = 12300;  // the responders' UDP port, inside each host's namespace

struct ClockOffset {
  std::string host;
  bool measured = false;
  double offset_us = 0.0;       // host clock minus launcher clock
  double uncertainty_us = 0.0;  // half the round trip of the exchange used
  double rtt_us = 0.0;
  int exchanges = 0;  // answered
  std::string note;   // why not measured
};

// The offset between two timestamps' exchanges (ns): exposed for the unit test.
struct Exchange {
  std::int64_t t1, t2, t3, t4;
};
ClockOffset BestExchange(const std::vector<Exchange>& exchanges);

class ClockResponders {
 public:
  // One responder per netns host (host name -> its namespace, HostNamespaces::Path). Start them
  // before any thread exists (they are forked). Throws std::runtime_error naming the host.
  ClockResponders(const bench::HostsConfig& hosts, const std::map<std::string, std::string>& netns);
  ~ClockResponders();
  ClockResponders(const ClockResponders&) = delete;
  ClockResponders& operator=(const ClockResponders&) = delete;

  // Every host but the launcher's, `count` exchanges each (a 100 ms timeout per exchange).
  std::vector<ClockOffset> Measure(int count = 200) const;

 private:
  const bench::HostsConfig& hosts_;
  std::map<std::string, pid_t> pids_;
};

// Before and after, per host: {before, after, offset_us (the mean), uncertainty_us (the larger
// one plus half the drift between them)}, and what linuxptp says of a PTP clock.
nlohmann::json ClockOffsetsJson(const std::vector<ClockOffset>& before,
                                const std::vector<ClockOffset>& after);
// Per host the correction in ns to subtract from its latency records (0 where not measured).
std::map<std::string, std::int64_t> CorrectionsNs(const nlohmann::json& offsets);

}  // namespace hgv::launcher
