#pragma once
// The controller participant: for every measurement m_k it takes the reference r_k, runs one step
// of the fault-tolerant controller (or the baseline) and publishes u_k and the observer estimates.
// It has no clock of its own: the plant's measurements pace it. The step itself is bench/loop's
// ControllerStepper, the model-in-the-loop runner's code.

#include "hgv/config/scenario_config.h"
#include "hgv/node/bench_node.h"

#include "hgv/config/bench_config.h"
#include "hgv/node/participant_rt.h"

namespace hgv::participants {

class ControllerNode {
 public:
  ControllerNode(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                 const dds::NodeOptions& options);
  int Run();

 private:
  void RunSteps(std::uint64_t steps, bench::ControllerKind kind);
  void FlushRecord();
  void AnswerResends(std::uint64_t steps);

  const bench::ScenarioConfig& config_;
  // Real-time mode: set-up before node_ (its threads inherit it), hops, slow knob, figures.
  latency::ParticipantRealtime rt_;
  dds::BenchNode node_;
  dds::TopicReader<msg::MeasurementPubSubType> measurement_;
  dds::TopicWriter<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ObserverEstimateBatchPubSubType> estimate_;
  std::uint64_t command_seq_ = 0, estimate_seq_ = 0, batch_seq_ = 0;
  msg::Measurement m_msg_;
  msg::SurfaceCommand u_msg_;
  msg::ObserverEstimate e_msg_;
  msg::ObserverEstimateBatch batch_;
  std::size_t batch_steps_;
};

}  // namespace hgv::participants
