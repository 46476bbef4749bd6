#pragma once
// The plant participant: integrates the HGV model, publishes the measurement m_k (and the true
// state for the record), and advances one step when that step's actuator positions arrive. The
// step itself is bench/loop's PlantStepper, the model-in-the-loop runner's code: in lockstep the
// run is the MIL run (hgv/mil/closed_loop.h).

#include <memory>

#include "hgv/actuator/servo_model.h"
#include "hgv/config/bench_config.h"
#include "hgv/config/scenario_config.h"
#include "hgv/loop/plant_stepper.h"
#include "hgv/node/bench_node.h"
#include "hgv/node/participant_rt.h"

namespace hgv::participants {

class PlantNode {
 public:
  PlantNode(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
            const dds::NodeOptions& options);
  // Waits for the start, runs the steps the launcher asked for, waits for the stop.
  // Returns the process exit code; failures are reported on the heartbeat.
  int Run();

 private:
  void RunSteps(std::uint64_t steps);
  // Real-time mode (plant_realtime.cc): step k at release k of a PeriodicScheduler at
  // bench.realtime.plant.rate_hz; the cycle waits for the feedback it integrates with (step k's,
  // or step k-1's on the pipelined schedule) at most realtime.feedback_timeout_s, so a loop slower
  // than its budget overruns the cycle and is counted.
  void RunStepsRealtime(std::uint64_t steps);
  // The answer of `step` (feedback, or on the plant path the command) taken from its reader;
  // samples of other steps are counted in `stale`. Never blocks.
  bool TakeAnswer(std::uint64_t step, std::uint64_t& stale);
  // Waits at most `wait` for it and marks its arrival in the latency log.
  bool AwaitAnswer(std::uint64_t step, std::chrono::nanoseconds wait, std::uint64_t& stale);
  // The positions the taken answer of `step` gives.
  Eigen::Vector3d AnswerPositions(std::uint64_t step);
  // m_k: measured from x_ (with its air data), step k recorded (RecordTrueState), then published.
  void PublishMeasurement(std::uint64_t k, double t_s, const plant::AirData& air);
  // The positions that act over step k: from the bridge's feedback (CAN path) or from the
  // actuator model run here on the controller's command (plant path).
  Eigen::Vector3d AwaitPositions(std::uint64_t k, double t_s);
  // Adds step k to the record batch; writes the batch when full.
  void RecordTrueState(std::uint64_t k, double t_s, const plant::Measurement& m,
                       const plant::AirData& air);
  // Writes the batch so far (with the end-of-run mark when the run is over).
  void FlushRecord(bool end_of_run, bool diverged, std::uint64_t end_step);

  const bench::ScenarioConfig& config_;
  const bench::BenchConfig& bench_;
  loop::PlantStepper stepper_;
  actuator::ActuatorSet actuators_;  // plant path only
  plant::StateVector x_;
  Eigen::Vector3d deflection_rad_ = Eigen::Vector3d::Zero();
  // Pipelined schedule: the positions that answered step k-1, applied over step k (the start's
  // positions before the first answer).
  Eigen::Vector3d answered_rad_ = Eigen::Vector3d::Zero();
  double dt_s_;
  bool pipelined_;

  // Before node_: its set-up (priority, affinity) must precede the DDS participant's threads.
  latency::ParticipantRealtime rt_;
  dds::BenchNode node_;
  dds::TopicWriter<msg::MeasurementPubSubType> measurement_;
  dds::TopicWriter<msg::TrueStateBatchPubSubType> true_state_;
  std::unique_ptr<dds::TopicReader<msg::ActuatorFeedbackPubSubType>> feedback_;
  std::unique_ptr<dds::TopicReader<msg::SurfaceCommandPubSubType>> command_;
  std::uint64_t measurement_seq_ = 0, true_state_seq_ = 0, batch_seq_ = 0;
  // Samples reused every step: the loop allocates nothing.
  msg::Measurement m_msg_;
  msg::TrueState x_msg_;
  msg::TrueStateBatch batch_;
  std::size_t batch_steps_;
  msg::ActuatorFeedback fb_msg_;
  msg::SurfaceCommand cmd_msg_;
};

}  // namespace hgv::participants
