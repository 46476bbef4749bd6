#pragma once
// The actuator bridge participant: DDS surface commands in, CAN commands out (through the CAN
// engineer's CanServoBridge), CAN feedback in, DDS actuator feedback out. In lockstep one command
// of step k gives exactly one servo step and one feedback of step k.
// It is also the command-path fault injector: fault commands of its run (bench.faults.injection:
// bridge) turn u into u_F = lambda u + rho (eq. (14)) before CAN, each answered by a fault ack.

#include <memory>

#include "hgv/actuator/command_fault_injector.h"
#include "hgv/can/emulator_config.h"
#include "hgv/can/model_monitor.h"
#include "hgv/can/run_start.h"
#include "hgv/can/servo_bridge.h"
#include "hgv/config/bench_config.h"
#include "hgv/node/bench_node.h"
#include "hgv/node/participant_rt.h"

namespace hgv::participants {

class BridgeNode {
 public:
  // `can_report`: where the CAN half's exit report goes (JSON; empty: only the log line).
  // `servo_model`: the configured servo (the plan's emulator section: model and servo-side
  // faults) each lockstep step's feedback is compared with.
  BridgeNode(can::CanMappingConfig mapping, const bench::BenchConfig& bench,
             const dds::NodeOptions& options, const can::EmulatorConfig& servo_model,
             std::string can_report = "");
  ~BridgeNode();
  int Run();

 private:
  void RunSteps(std::uint64_t steps);
  bool CanReady();
  // Every reject and drop counter, the run start and the positions at step 0: the exit
  // summary in the log and, with --can-report, the file the launcher puts into summary.json.
  void WriteCanReport() const;
  std::string CanMissing() const;
  // Applies and acknowledges every fault command that arrived (rare: not per step).
  void ServeFaultCommands(std::uint64_t step);
  // actuator_feedback of step k from the bridge's last CAN feedback (marked before the write).
  void PublishFeedback(std::uint64_t k, std::uint32_t run);

  // Real-time mode: set-up before node_ (its threads inherit it), hops, slow knob, figures.
  latency::ParticipantRealtime rt_;
  dds::BenchNode node_;
  dds::TopicReader<msg::SurfaceCommandPubSubType> command_;
  dds::TopicWriter<msg::ActuatorFeedbackPubSubType> feedback_;
  dds::TopicReader<msg::FaultCommandPubSubType> fault_command_;
  dds::TopicWriter<msg::FaultAckPubSubType> fault_ack_;
  can::CanServoBridge bridge_;
  can::RunStarter starter_;
  can::ModelMonitor monitor_;
  // Compares step k's feedback with the servo model; throws if the mismatch is fatal.
  void CheckServoModel(std::uint64_t k);
  std::string can_report_;
  std::uint64_t steps_done_ = 0;
  actuator::CommandFaultInjector injector_;
  std::uint64_t fault_ack_seq_ = 0;
  std::uint64_t fault_commands_ignored_ = 0;  // of another run (transient-local history)
  msg::FaultCommand fault_msg_;
  std::uint64_t feedback_seq_ = 0;
  std::uint64_t can_step_ = 0;  // the step whose command frames are being written
  msg::SurfaceCommand u_msg_;
  msg::ActuatorFeedback fb_msg_;
};

}  // namespace hgv::participants
