#pragma once
// What every bench participant process shares: its DDS participant, the heartbeat it publishes,
// the launcher's bench_control it obeys, Ctrl-C/SIGTERM handling and the common command line.
// The plant, controller and bridge nodes add their own topics on top.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/wakeup.h"
#include "hgv/realtime/stop_signal.h"

namespace hgv::dds {

struct NodeOptions {
  std::string config_path;  // the scenario YAML (with its bench: section)
  std::string qos_file;     // Fast DDS XML profiles
  std::string participant_profile = kParticipantProfileShm;
  int domain_id = 0;
  std::uint32_t run_id = 1;  // only the launcher's start/stop of this run is obeyed
  double heartbeat_period_s = 0.1;
  double start_timeout_s = 120.0;  // discovery, matching and the start command together
  double step_timeout_s = 10.0;    // a lockstep partner silent this long fails the run
  double resend_period_s = 1.0;    // waiting this long, the chain re-sends its last sample
  std::string latency_log;  // real-time mode: this node's hops (bench/realtime/latency_log.h)
  std::string rt_stats;     // real-time mode: its figures file (bench/latency/rt_stats.h)
};

// --config, --qos, --participant-profile, --domain, --run-id, --heartbeat-period, --start-timeout,
// --step-timeout.
void AddNodeOptions(CLI::App& app, NodeOptions& options);

// The process-wide stop flag (hgv/realtime/stop_signal.h), named here for the nodes' mains.
using realtime::InstallStopSignals;
using realtime::StopSignalled;

// A setup or run failure of a node; the message names what is wrong.
class NodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class BenchNode {
 public:
  BenchNode(const std::string& name, const NodeOptions& options);
  ~BenchNode();

  DdsParticipant& participant() { return *participant_; }
  Wakeup& wakeup() { return wakeup_; }
  const NodeOptions& options() const { return options_; }
  const std::string& name() const { return name_; }

  // A signal or the launcher's stop command arrived.
  bool stop_requested();

  // Heartbeat: at once when the state changes, else at most once per heartbeat period.
  void Beat(NodeState state, std::uint64_t step, const std::string& detail = "");
  // Whether Beat(state, ...) would publish now: lets the step loop build a detail text only then.
  bool BeatDue(NodeState state) const;

  // Reports `starting` until matched() holds, then `ready` until the launcher's start command for
  // this run arrives; returns it. Throws NodeError on timeout (naming describe_missing()) or stop,
  // and at once when qos_errors() is not empty: QoS that cannot match never will by waiting.
  msg::BenchControl WaitForStart(const std::function<bool()>& matched,
                                 const std::function<std::string()>& describe_missing,
                                 const std::function<std::string()>& qos_errors);

  // Waits until ready() holds, beating with (state, step). Returns false on stop; throws NodeError
  // after timeout_s naming `what`. on_idle runs after every resend period (--resend-period)
  // without success: the lockstep chain re-sends its last sample, so that a sample lost while
  // the machine was stalled (a participant lease expiring under load, a match lost and found)
  // cannot stall the run. Duplicates are recognised by their step and ignored.
  bool WaitUntil(const std::function<bool()>& ready, double timeout_s, NodeState state,
                 std::uint64_t step, const std::string& what,
                 const std::function<void()>& on_idle = nullptr);

  // Waits for the launcher's stop (after `done`), beating `done`, at most timeout_s.
  void WaitForStop(std::uint64_t step, double timeout_s);

  // Reports the failure on the heartbeat (the launcher shows it) and on stderr.
  void Fail(const std::string& message, std::uint64_t step);

  // How often the chain re-sent a sample (reported on the heartbeat).
  std::uint64_t resends() const { return resends_; }

 private:
  void PollControl();

  std::string name_;
  NodeOptions options_;
  Wakeup wakeup_;
  std::unique_ptr<DdsParticipant> participant_;
  std::unique_ptr<TopicWriter<msg::HeartbeatPubSubType>> heartbeat_;
  std::unique_ptr<TopicReader<msg::BenchControlPubSubType>> control_;
  std::uint64_t heartbeat_sequence_ = 0;
  NodeState last_state_ = NodeState::kStarting;
  std::chrono::steady_clock::time_point last_beat_{};
  bool stop_commanded_ = false;
  std::uint64_t resends_ = 0;
  bool started_ = false;
  msg::BenchControl start_;
};

}  // namespace hgv::dds
