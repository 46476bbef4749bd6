#pragma once
// What every bench participant process shares: its DDS participant, the heartbeat it publishes,
// the launcher's bench_control it obeys, Ctrl-C/SIGTERM handling and
// the lifecycle (Run): configured (the node's constructor, which registers its endpoints), wait
// until matched with a report of what is missing, run the steps, wait for the stop. The plant,
// controller and bridge nodes add their own topics and steps on top.

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "hgv/config/bench_config.h"
#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/wakeup.h"
#include "hgv/node/node_endpoints.h"
#include "hgv/realtime/stop_signal.h"

namespace hgv::dds {

// What a participant's command line adds to the run plan (hgv/config/run_plan.h), which holds
// everything else: DDS domain, QoS, supervision periods and timeouts (bench.supervision).
struct NodeOptions {
  std::string plan_path;         // <run>/plan.yaml, written by the launcher
  std::uint32_t run_id = 1;      // only the launcher's start/stop of this run is obeyed
  std::string latency_log;       // real-time mode: this node's hops (bench/realtime/latency_log.h)
  std::string rt_stats;          // real-time mode: its figures file (hgv/realtime/rt_stats.h)
  std::string integrity_report;  // where its integrity report goes at exit (empty: only stderr)
};

// The process-wide stop flag (hgv/realtime/stop_signal.h), named here for the nodes' mains.
using realtime::InstallStopSignals;
using realtime::StopSignalled;

// The security profile participant `name` of the run planned in plan_path loads: none with
// bench.dds.security off, else <run>/security/<name>.xml (the launcher wrote it).
SecurityProfile ParticipantSecurity(const bench::BenchConfig& bench, const std::string& plan_path,
                                    const std::string& name);

// A setup or run failure of a node; the message names what is wrong.
class NodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A node's own parts of the lifecycle.
struct NodeLifecycle {
  // Besides the registered endpoints: whether the node is ready to start (the bridge: its CAN bus
  // operational; called on every poll, so it may serve the bus) and what is missing if not.
  // Null: nothing more.
  std::function<bool()> ready;
  std::function<std::string()> missing;
  // Runs the steps the launcher's start command asks for.
  std::function<void(const msg::BenchControl& start)> run_steps;
  // From the end of the steps until the launcher's stop. Null: WaitForStop(steps, 3600 s).
  std::function<void(std::uint64_t steps)> after_run;
};

class BenchNode {
 public:
  // DDS participant and supervision from the plan's bench section.
  BenchNode(const std::string& name, const bench::BenchConfig& bench, const NodeOptions& options);
  ~BenchNode();

  DdsParticipant& participant() { return *participant_; }
  Wakeup& wakeup() { return wakeup_; }
  const NodeOptions& options() const { return options_; }
  const bench::BenchConfig::Supervision& supervision() const { return supervision_; }
  const std::string& name() const { return name_; }

  // A signal or the launcher's stop command arrived.
  bool stop_requested();

  // Heartbeat: at once when the state changes, else at most once per heartbeat period. Allocates
  // nothing (the step loops beat while running): the sample is built once, and its texts are
  // the IDL's bounded strings (fixed arrays); at most 255 characters of `detail` are sent.
  void Beat(NodeState state, std::uint64_t step, std::string_view detail = {});
  // Whether Beat(state, ...) would publish now: lets the step loop build a detail text only then.
  bool BeatDue(NodeState state) const;

  // The endpoints that must be matched before the start (register them in the constructor).
  NodeEndpoints& endpoints() { return endpoints_; }

  // The lifecycle: WaitForStart, run_steps, after_run. Returns the process exit code: 0, or 1
  // with the failure reported on the heartbeat and stderr (Fail).
  int Run(const NodeLifecycle& lifecycle);

  // Waits until ready() holds, beating with (state, step). Returns false on stop; throws NodeError
  // after timeout_s naming `what`. on_idle runs after every resend period
  // (bench.supervision.resend_period_s) without success: the lockstep chain re-sends its last
  // sample, so that a sample lost while the machine was stalled (a participant lease expiring under
  // load, a match lost and found) cannot stall the run. Duplicates are recognised by their step and
  // ignored.
  bool WaitUntil(const std::function<bool()>& ready, double timeout_s, NodeState state,
                 std::uint64_t step, const std::string& what,
                 const std::function<void()>& on_idle = nullptr);

  // Waits for the launcher's stop (after `done`), beating `done`, at most timeout_s.
  void WaitForStop(std::uint64_t step, double timeout_s);

  // Reports the failure on the heartbeat (the launcher shows it) and on stderr.
  void Fail(const std::string& message, std::uint64_t step);

  // How often the chain re-sent a sample (reported on the heartbeat).
  std::uint64_t resends() const { return resends_; }

  // Integrity without security: what its readers dropped (per topic and origin), who sent the
  // start and the stop it obeyed, and what the node adds (`extra`: the bridge's faults applied).
  // Printed on stderr at exit and written to options.integrity_report.
  nlohmann::json IntegrityReport() const;
  nlohmann::json& integrity_extra() { return integrity_extra_; }

 private:
  void PollControl();
  void WriteIntegrityReport() const;
  // Reports `starting` until every endpoint is matched and the node is ready, then `ready` until
  // the launcher's start command for this run arrives; returns it. Throws NodeError on timeout
  // (naming what is missing) or stop, and at once on a QoS error: QoS that cannot match never
  // will by waiting.
  msg::BenchControl WaitForStart(const NodeLifecycle& lifecycle);
  std::string Missing(const NodeLifecycle& lifecycle) const;

  std::string name_;
  NodeOptions options_;
  bench::BenchConfig::Supervision supervision_;
  Wakeup wakeup_;
  NodeEndpoints endpoints_;
  std::unique_ptr<DdsParticipant> participant_;
  std::unique_ptr<TopicWriter<msg::HeartbeatPubSubType>> heartbeat_;
  msg::Heartbeat beat_;  // the heartbeat sample, reused (Beat allocates nothing)
  std::unique_ptr<TopicReader<msg::BenchControlPubSubType>> control_;
  std::uint64_t heartbeat_sequence_ = 0;
  NodeState last_state_ = NodeState::kStarting;
  std::chrono::steady_clock::time_point last_beat_{};
  bool stop_commanded_ = false;
  std::uint64_t resends_ = 0;
  bool started_ = false;
  msg::BenchControl start_;
  nlohmann::json start_origin_, stop_origin_;
  std::uint64_t control_other_run_ = 0;  // start/stop commands of another run, ignored
  nlohmann::json integrity_extra_ = nlohmann::json::object();
};

}  // namespace hgv::dds
