#pragma once
// The launcher's own DDS participant: it commands the runs (bench_control), hears every
// participant's heartbeat, and records the true state and the controller's estimates step by step
// into the model-in-the-loop runner's RunResult (sigma of eq. (44) on x1 - x1d, histories) with
// the same record builder (bench/loop's RunRecorder). What arrived is kept whatever happens to
// the participants.

#include <map>
#include <memory>
#include <string>

#include <optional>

#include <nlohmann/json.hpp>

#include "hgv/config/bench_config.h"
#include "hgv/dds/participant.h"
#include "hgv/dds/topic_reader.h"
#include "hgv/dds/topic_writer.h"
#include "hgv/dds/topics.h"
#include "hgv/dds/wakeup.h"
#include "hgv/loop/run_record.h"
#include "hgv/plant/hgv_model.h"

namespace hgv::launcher {

struct ParticipantStatus {
  dds::NodeState state = dds::NodeState::kStarting;
  std::uint64_t step = 0;
  std::string detail;
  std::chrono::steady_clock::time_point last_heard{};
  bool heard = false;
};

class Recorder {
 public:
  // position_resolution_rad: per surface, the resolution of the fed-back positions the
  // saturation is measured from (the CAN scaling's deflection per bit; 0 when the plant runs the
  // actuator model).
  // `security`: the launcher's DDS-Security profile (none: unsecured).
  Recorder(const bench::ScenarioConfig& config, const bench::BenchConfig& bench, int domain_id,
           const std::array<double, 3>& position_resolution_rad,
           const dds::SecurityProfile& security = {});

  // Starts recording run `run_id` with `kind` (clears the previous run's record); steps beyond
  // planned_steps are never stored.
  void BeginRun(std::uint32_t run_id, bench::ControllerKind kind, std::uint64_t planned_steps);
  void SendStart(std::uint64_t steps);
  void SendStop();

  // Takes every sample that arrived. Call from the supervision loop.
  void Poll();

  const std::map<std::string, ParticipantStatus>& participants() const { return status_; }
  bool recorder_matched() const { return true_state_.matched() > 0 && estimate_.matched() > 0; }
  std::string DdsErrors() const;  // incompatible QoS seen by the launcher's own entities

  // Steps joined so far (both the plant's true state and the controller's estimate arrived).
  std::uint64_t steps_recorded() const { return joined_; }
  std::uint32_t run_id() const { return run_id_; }  // of the run begun last (BeginRun)
  // The plant reported its end of run and every step before it is joined.
  bool complete() const { return end_seen_ && joined_ >= end_step_; }
  // The plant said its state left the envelope: the controller waits for a measurement that will
  // not come, so the run is stopped at once instead of waiting for the step timeout.
  bool diverged() const { return end_seen_ && diverged_; }
  // The record so far, as the model-in-the-loop runner reports it.
  bench::RunResult Result() const;

  dds::Wakeup& wakeup() { return wakeup_; }
  // The launcher's one participant, shared with its fault commander.
  dds::DdsParticipant& participant() { return participant_; }
  std::uint64_t deadline_misses() const;
  // What the launcher's own readers dropped (heartbeats, record, fault acks) and the name
  // conflicts its discovery saw, since the session started.
  nlohmann::json IntegrityReport() const;

 private:
  void Join();

  const bench::ScenarioConfig& config_;
  const bench::BenchConfig& bench_;
  plant::HgvModel truth_;
  loop::DeltaTruth deltas_;
  double dt_s_;
  std::array<double, 3> position_resolution_rad_;

  dds::Wakeup wakeup_;
  dds::DdsParticipant participant_;
  dds::TopicWriter<msg::BenchControlPubSubType> control_;
  dds::TopicReader<msg::HeartbeatPubSubType> heartbeat_;
  dds::TopicReader<msg::TrueStateBatchPubSubType> true_state_;
  dds::TopicReader<msg::ObserverEstimateBatchPubSubType> estimate_;
  std::uint64_t control_seq_ = 0;

  std::uint32_t run_id_ = 0;
  std::uint64_t planned_steps_ = 0;
  bench::ControllerKind kind_ = bench::ControllerKind::kProposed;
  std::map<std::string, ParticipantStatus> status_;
  std::map<std::uint64_t, msg::TrueState> pending_x_;
  std::map<std::uint64_t, msg::ObserverEstimate> pending_e_;
  std::uint64_t joined_ = 0;
  bool end_seen_ = false;
  std::uint64_t end_step_ = 0;
  bool diverged_ = false;
  std::string diverged_reason_;
  // The run's record and its saturation measured from the fed-back positions (the servos are on
  // the other side of CAN); set by BeginRun.
  std::optional<loop::RunRecorder> record_;
  std::optional<loop::MeasuredSaturation> saturation_;
};

}  // namespace hgv::launcher
