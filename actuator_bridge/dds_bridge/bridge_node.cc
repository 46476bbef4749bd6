#include "bridge_node.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "counters_json.h"
#include "hgv/can/bus_factory.h"
#include "hgv/can/servo_message_map.h"
#include "hgv/can/write_hook_bus.h"
#include "hgv/dds/fault_messages.h"
#include "hgv/dds/sample_checks.h"
#include "hgv/units.h"

namespace hgv::participants {

namespace {
std::chrono::nanoseconds ToNs(double s) {
  return std::chrono::nanoseconds(static_cast<std::int64_t>(s * 1e9));
}
}  // namespace

BridgeNode::BridgeNode(can::CanMappingConfig mapping, const bench::BenchConfig& bench,
                       const dds::NodeOptions& options, const can::EmulatorConfig& servo_model,
                       std::string can_report)
    : rt_(bench.realtime_mode(), bench.realtime, bench.realtime.bridge, "bridge",
          latency::kSourceBridge, options.latency_log, options.rt_stats),
      node_((rt_.SetUp(), "bridge"), bench, options),
      command_(node_.participant(), dds::kSurfaceCommandTopic, &node_.wakeup()),
      feedback_(node_.participant(), dds::kActuatorFeedbackTopic, &node_.wakeup()),
      fault_command_(node_.participant(), dds::kFaultCommandTopic, &node_.wakeup()),
      fault_ack_(node_.participant(), dds::kFaultAckTopic, &node_.wakeup()),
      // "CAN command sent" is marked just before each command frame's write (the last of the
      // three is what the log keeps): after it, the receiver may already have stamped it.
      bridge_(mapping, std::make_unique<can::WriteHookBus>(
                           can::MakeCanBus(mapping.bus, /*with_bitrate_emulation=*/false),
                           [this, mapping](const can::CanFrame& f) {
                             if (!rt_.enabled() || f.extended) return;
                             const auto ref = can::LookupServoMessage(mapping, f.id);
                             if (ref && ref->kind == can::ServoMessageKind::kCommand) {
                               rt_.MarkNow(can_step_, realtime::LatencyEvent::kCanCommandSent);
                             }
                           })),
      starter_(bridge_),
      monitor_(
          mapping.model_check, servo_model.params,
          servo_model.profiles.at(static_cast<std::size_t>(servo_model.initial_profile)).faults,
          mapping.timing.command_period_s, servo_model.servo_period_s),
      can_report_(std::move(can_report)) {
  dds::NodeEndpoints& endpoints = node_.endpoints();
  endpoints.Require(command_, "no writer of surface_command (controller)");
  endpoints.Require(feedback_, "no reader of actuator_feedback (plant)");
  endpoints.Watch(fault_command_);
  endpoints.Watch(fault_ack_);
  bridge_.Configure();
  bridge_.Activate();
}

BridgeNode::~BridgeNode() {
  try {
    WriteCanReport();
  } catch (const std::exception& e) {
    std::cerr << "bridge: CAN report not written: " << e.what() << "\n";
  }
  bridge_.Deactivate();
}

// Every servo heard (heartbeats) on the bus and at its initial position, still (run_start.h);
// serves the bus and the fault commands meanwhile.
bool BridgeNode::CanReady() {
  bridge_.Poll(std::chrono::nanoseconds(0));
  ServeFaultCommands(0);
  const can::RunStarter::Status s = starter_.Service(std::chrono::milliseconds(40));
  if (s == can::RunStarter::Status::kFailed) throw dds::NodeError(starter_.failure());
  return s == can::RunStarter::Status::kReady && bridge_.state() == can::BridgeState::kOperational;
}

std::string BridgeNode::CanMissing() const {
  if (bridge_.state() == can::BridgeState::kOperational) return starter_.Progress();
  std::string s = std::string("CAN bridge ") + can::BridgeStateName(bridge_.state()) + " on " +
                  bridge_.config().bus.interface + " (servo heartbeats:";
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    s += std::string(" ") + can::SurfaceName(i) +
         (bridge_.Feedback()[i].heartbeat_seen ? " seen" : " missing");
  }
  return s + "); ";
}

int BridgeNode::Run() {
  return node_.Run({[this] { return CanReady(); }, [this] { return CanMissing(); },
                    [this](const msg::BenchControl& start) { RunSteps(start.steps()); },
                    [this](std::uint64_t step) {
                      // Keep serving the bus (heartbeats) until the launcher stops the run,
                      // and answer a re-sent last command (our last feedback was lost).
                      node_.WaitUntil(
                          [this, step] {
                            bridge_.Poll(std::chrono::nanoseconds(0));
                            ServeFaultCommands(step);
                            while (command_.Take(u_msg_)) {
                              if (step > 0 && dds::IsAnswerOf(u_msg_.stamp(), step - 1,
                                                              node_.options().run_id)) {
                                feedback_.Write(fb_msg_);
                              }
                            }
                            return false;
                          },
                          3600.0, dds::NodeState::kDone, step, "stop");
                    }});
}

void BridgeNode::ServeFaultCommands(std::uint64_t step) {
  while (fault_command_.Take(fault_msg_)) {
    if (fault_msg_.stamp().run_id() != node_.options().run_id) {
      ++fault_commands_ignored_;
      continue;
    }
    msg::FaultAck ack = dds::ApplyFaultCommand(fault_msg_, injector_, "bridge (command path)");
    const double t_s = step * bridge_.config().timing.command_period_s;
    dds::FillStamp(ack.stamp(), step, t_s, node_.options().run_id, fault_ack_seq_);
    // The record of who asked for what and when it acts (rare: not per step).
    node_.integrity_extra()["faults"].push_back(
        {{"command_id", fault_msg_.command_id()},
         {"surface", fault_msg_.surface()},
         {"accepted", ack.accepted()},
         {"reason", ack.reason().to_string()},
         {"mode", dds::FaultModeName(static_cast<actuator::FaultMode>(ack.applied().mode()))},
         {"applied_by", ack.injector().to_string()},
         {"requested_by", fault_command_.last_origin()},
         {"requested_by_guid_prefix", dds::ToString(fault_command_.last_writer())},
         {"step", step},
         {"sim_time_s", t_s}});
    if (!fault_ack_.Write(ack)) {
      throw dds::NodeError("fault_ack write refused for command " +
                           std::to_string(fault_msg_.command_id()));
    }
  }
}

void BridgeNode::PublishFeedback(std::uint64_t k, std::uint32_t run) {
  const auto& fb = bridge_.Feedback();
  bool fail_safe = bridge_.state() == can::BridgeState::kFailSafe;
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    fb_msg_.position_rad()[i] = fb[i].position_rad;
    fb_msg_.servo_status()[i] = static_cast<std::uint32_t>(fb[i].heartbeat.state) |
                                (static_cast<std::uint32_t>(fb[i].heartbeat.fault) << 8) |
                                (static_cast<std::uint32_t>(fb[i].heartbeat.error_flags) << 16);
    if (!fb[i].valid) fail_safe = true;
  }
  dds::FillStamp(fb_msg_.stamp(), k, k * bridge_.config().timing.command_period_s, run,
                 feedback_seq_);
  fb_msg_.frames_rejected(bridge_.Counters().RejectedTotal());
  fb_msg_.fail_safe(fail_safe);
  // Marked before the write: the DDS hop that follows is the write call plus the delivery.
  rt_.MarkNow(k, realtime::LatencyEvent::kBridgePublishesFeedback);
  if (!feedback_.Write(fb_msg_)) {
    throw dds::NodeError("actuator_feedback write refused at step " + std::to_string(k));
  }
}

void BridgeNode::RunSteps(std::uint64_t steps) {
  const double timeout_s = node_.supervision().step_timeout_s;
  const std::uint32_t run = node_.options().run_id;
  for (std::uint64_t k = 0; k < steps; ++k) {
    bool have = false;
    const auto ready = [&] {
      while (!have && command_.Take(u_msg_)) {
        // Real time: a newer command replaces one we missed (keep-last-1); go on from it.
        if (u_msg_.stamp().run_id() != run) continue;  // an earlier run's controller
        have =
            dds::IsAnswerOf(u_msg_.stamp(), k, run) || (rt_.enabled() && u_msg_.stamp().step() > k);
        // The controller re-sent the command of the step we answered: our feedback was lost.
        if (k > 0 && u_msg_.stamp().step() == k - 1) feedback_.Write(fb_msg_);
      }
      if (!have) {
        bridge_.Poll(std::chrono::nanoseconds(0));  // heartbeats, timeouts
        ServeFaultCommands(k);
      }
      return have;
    };
    // The plant may end early (diverged): the launcher then stops us while we wait.
    if (!node_.WaitUntil(ready, 1e9, dds::NodeState::kRunning, k, "surface_command")) {
      rt_.WriteStats();
      return;
    }
    if (rt_.enabled()) k = u_msg_.stamp().step();
    const int64_t t_in = rt_.MarkNow(k, realtime::LatencyEvent::kBridgeReceivesCommand);
    rt_.MaybeSlow(k);
    can_step_ = k;

    // t_k, the time the servo step starts from: where the servo-side fault is evaluated too. The
    // last feedback is the positions at t_k (a stuck fault freezes them).
    const auto& before = bridge_.Feedback();
    const std::array<double, can::kSurfaceCount> u =
        injector_.Apply({u_msg_.command_rad()[0], u_msg_.command_rad()[1], u_msg_.command_rad()[2]},
                        static_cast<double>(k) * bridge_.config().timing.command_period_s,
                        {before[0].position_rad, before[1].position_rad, before[2].position_rad});
    if (!bridge_.SendCommand(static_cast<std::uint32_t>(k), u)) {
      throw dds::NodeError(std::string("CAN bridge not active (") +
                           can::BridgeStateName(bridge_.state()) + ") at step " +
                           std::to_string(k));
    }
    if (!bridge_.WaitForStep(static_cast<std::uint32_t>(k), ToNs(timeout_s))) {
      std::string who;
      for (int i = 0; i < can::kSurfaceCount; ++i) {
        if (bridge_.Feedback()[i].step != k) who += std::string(" ") + can::SurfaceName(i);
      }
      throw dds::NodeError("no CAN feedback of step " + std::to_string(k) + " within " +
                           std::to_string(timeout_s) + " s from servo(s):" + who);
    }
    const auto& fb = bridge_.Feedback();
    if (rt_.enabled()) {
      // The last of the three feedback frames, on the bus's clock (kernel receive timestamp).
      std::int64_t rx = 0;
      for (int i = 0; i < can::kSurfaceCount; ++i) rx = std::max(rx, fb[i].rx_time_ns);
      if (rx > 0) rt_.Mark(k, realtime::LatencyEvent::kBridgeReceivesFeedback, rx);
    }
    if (!rt_.enabled()) CheckServoModel(k);
    PublishFeedback(k, run);
    steps_done_ = k + 1;
    rt_.StepDone(k, t_in, realtime::MonotonicNowNs());
    if (node_.BeatDue(dds::NodeState::kRunning)) {
      char detail[48];  // no allocation in the loop
      std::snprintf(detail, sizeof detail, "rejected CAN frames %llu",
                    static_cast<unsigned long long>(bridge_.Counters().RejectedTotal()));
      node_.Beat(dds::NodeState::kRunning, k + 1, detail);
    }
  }
  rt_.WriteStats({{"can_bus", bridge_.bus().name()},
                  {"frames_rejected", bridge_.Counters().RejectedTotal()},
                  {"fault_commands_ignored", fault_commands_ignored_}});
}

}  // namespace hgv::participants

namespace hgv::participants {

void BridgeNode::CheckServoModel(std::uint64_t k) {
  if (!bridge_.config().model_check.enabled) return;
  const auto& fb = bridge_.Feedback();
  const bool diverged =
      monitor_.Check(k, bridge_.sent_deflections_rad(),
                     {fb[0].position_rad, fb[1].position_rad, fb[2].position_rad});
  if (diverged && bridge_.config().model_check.fatal) {
    throw dds::NodeError("servo model mismatch (model_check.fatal): " +
                         monitor_.result().Describe());
  }
}

void BridgeNode::WriteCanReport() const {
  nlohmann::json j;
  j["counters"] = can::BridgeCountersJson(bridge_.Counters());
  j["bus_drops"] = can::DropCountersJson(bridge_.bus());
  j["controller_state"] = can::ControllerStateName(bridge_.controller_status().state);
  j["steps"] = steps_done_;
  const bool started = starter_.status() == can::RunStarter::Status::kReady;
  nlohmann::json rs;
  rs["enabled"] = bridge_.config().run_start.enabled;
  rs["status"] = started                                                 ? "ready"
                 : starter_.status() == can::RunStarter::Status::kFailed ? "failed"
                                                                         : "not_reached";
  rs["commands"] = starter_.commands_sent();
  if (!starter_.failure().empty()) rs["failure"] = starter_.failure();
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    rs["initial_deg"][can::SurfaceName(i)] = bridge_.config().servos[i].InitialDeg();
    // What the servo reported last before step 0: the record of where the run started.
    rs["position_at_step0_deg"][can::SurfaceName(i)] =
        started ? nlohmann::json(starter_.initial_positions_rad()[i] * kRadToDeg) : nullptr;
  }
  j["run_start"] = rs;
  const can::ModelCheckResult& m = monitor_.result();
  nlohmann::json mc;
  mc["enabled"] = bridge_.config().model_check.enabled && !rt_.enabled();
  mc["tolerance_deg"] = bridge_.config().model_check.tolerance_deg;
  mc["steps"] = m.steps;
  for (int i = 0; i < can::kSurfaceCount; ++i) {
    mc["divergent_steps"][can::SurfaceName(i)] = m.divergent_steps[i];
    mc["max_error_deg"][can::SurfaceName(i)] = m.max_error_deg[i];
  }
  mc["first_divergence"] = m.Diverged() ? nlohmann::json(m.Describe()) : nlohmann::json();
  j["model_check"] = mc;
  std::cerr << "bridge: CAN exit summary: " << j.dump() << "\n" << std::flush;
  if (can_report_.empty()) return;
  const std::string tmp = can_report_ + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  std::rename(tmp.c_str(), can_report_.c_str());  // whole or absent for the launcher
}

}  // namespace hgv::participants
