#pragma once
// The actuator bridge participant: DDS surface commands in, CAN commands out (through the CAN
// engineer's CanServoBridge), CAN feedback in, DDS actuator feedback out. In lockstep one command
// of step k gives exactly one servo step and one feedback of step k.

#include <memory>

#include "hgv/can/servo_bridge.h"
#include "hgv/dds/bench_node.h"

namespace hgv::participants {

class BridgeNode {
 public:
  BridgeNode(can::CanMappingConfig mapping, const dds::NodeOptions& options);
  ~BridgeNode();
  int Run();

 private:
  void RunSteps(std::uint64_t steps);
  bool Ready();
  std::string Missing() const;

  dds::BenchNode node_;
  dds::TopicReader<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ActuatorFeedbackPubSubType> feedback_;
  can::CanServoBridge bridge_;
  std::uint64_t feedback_seq_ = 0;
  msg::SurfaceCommand u_msg_;
  msg::ActuatorFeedback fb_msg_;
};

}  // namespace hgv::participants
