#pragma once
// The actuator bridge participant: DDS surface commands in, CAN commands out (through the CAN
// engineer's CanServoBridge), CAN feedback in, DDS actuator feedback out. In lockstep one command
// of step k gives exactly one servo step and one feedback of step k.

#include <memory>

#include "hgv/can/servo_bridge.h"
#include "bench_config.h"
#include "hgv/dds/bench_node.h"
#include "participant_rt.h"

namespace hgv::participants {

class BridgeNode {
 public:
  BridgeNode(can::CanMappingConfig mapping, const bench::BenchConfig& bench,
             const dds::NodeOptions& options);
  ~BridgeNode();
  int Run();

 private:
  void RunSteps(std::uint64_t steps);
  bool Ready();
  std::string Missing() const;

  // Real-time mode: set-up before node_ (its threads inherit it), hops, slow knob, figures.
  latency::ParticipantRealtime rt_;
  dds::BenchNode node_;
  dds::TopicReader<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ActuatorFeedbackPubSubType> feedback_;
  can::CanServoBridge bridge_;
  std::uint64_t feedback_seq_ = 0;
  std::uint64_t can_step_ = 0;  // the step whose command frames are being written
  msg::SurfaceCommand u_msg_;
  msg::ActuatorFeedback fb_msg_;
};

}  // namespace hgv::participants
