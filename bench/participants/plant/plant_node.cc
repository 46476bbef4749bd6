#include "plant_node.h"

#include <cstdio>
#include <utility>

#include "hgv/config/loop_params.h"
#include "hgv/dds/sample_checks.h"

namespace hgv::participants {

PlantNode::PlantNode(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                     const dds::NodeOptions& options)
    : config_(config),
      bench_(bench),
      stepper_(bench::PlantParamsOf(config)),
      actuators_(config.servo, config.faults),
      x_(config.initial_state.x),
      dt_s_(config.steps.control_period_s),
      pipelined_(bench.realtime.pipelined()),
      rt_(bench.realtime_mode(), bench.realtime, bench.realtime.plant, "plant",
          latency::kSourcePlant, options.latency_log, options.rt_stats),
      node_((rt_.SetUp(), "plant"), bench, options),
      measurement_(node_.participant(), dds::kMeasurementTopic, &node_.wakeup()),
      true_state_(node_.participant(), dds::kTrueStateTopic, &node_.wakeup()),
      batch_steps_(static_cast<std::size_t>(bench.record.batch_steps)) {
  actuators_.Reset(Eigen::Vector3d::Zero());
  batch_.samples().reserve(batch_steps_);
  dds::NodeEndpoints& endpoints = node_.endpoints();
  endpoints.Require(measurement_, "no reader of measurement (controller)");
  endpoints.Require(true_state_, "no reader of true_state (launcher's recorder)");
  if (bench.actuator_path == bench::ActuatorPath::kCan) {
    feedback_ = std::make_unique<dds::TopicReader<msg::ActuatorFeedbackPubSubType>>(
        node_.participant(), dds::kActuatorFeedbackTopic, &node_.wakeup());
    endpoints.Require(*feedback_, "no writer of actuator_feedback (bridge)");
  } else {
    command_ = std::make_unique<dds::TopicReader<msg::SurfaceCommandPubSubType>>(
        node_.participant(), dds::kSurfaceCommandTopic, &node_.wakeup());
    endpoints.Require(*command_, "no writer of surface_command (controller)");
  }
}

int PlantNode::Run() {
  return node_.Run({nullptr, nullptr,
                    [this](const msg::BenchControl& start) {
                      if (rt_.enabled()) {
                        RunStepsRealtime(start.steps());
                      } else {
                        RunSteps(start.steps());
                      }
                    },
                    nullptr});
}

Eigen::Vector3d PlantNode::AwaitPositions(std::uint64_t k, double t_s) {
  bool have = false;
  if (feedback_) {
    const auto ready = [&] {
      while (!have && feedback_->Take(fb_msg_)) {
        have = dds::IsAnswerOf(fb_msg_.stamp(), k, node_.options().run_id);
      }
      return have;
    };
    if (!node_.WaitUntil(ready, node_.supervision().step_timeout_s, dds::NodeState::kRunning, k,
                         "actuator_feedback from the bridge",
                         [this] { measurement_.Write(m_msg_); })) {
      throw dds::NodeError("stopped");
    }
    return dds::ToVector(fb_msg_.position_rad());
  }
  const auto ready = [&] {
    while (!have && command_->Take(cmd_msg_)) {
      have = dds::IsAnswerOf(cmd_msg_.stamp(), k, node_.options().run_id);
    }
    return have;
  };
  if (!node_.WaitUntil(ready, node_.supervision().step_timeout_s, dds::NodeState::kRunning, k,
                       "surface_command from the controller",
                       [this] { measurement_.Write(m_msg_); })) {
    throw dds::NodeError("stopped");
  }
  return actuators_.Step(dds::ToVector(cmd_msg_.command_rad()), t_s, dt_s_);
}

void PlantNode::RecordTrueState(std::uint64_t k, double t_s, const plant::Measurement& m,
                                const plant::AirData& air) {
  dds::FillStamp(x_msg_.stamp(), k, t_s, node_.options().run_id, true_state_seq_);
  for (int i = 0; i < plant::kStateSize; ++i) x_msg_.x()[i] = x_[i];
  dds::ToArray(deflection_rad_, x_msg_.deflection_rad());
  dds::ToArray(m.attitude_rad, x_msg_.attitude_measured_rad());
  dds::ToArray(stepper_.truth().TrueDelta1(x_, deflection_rad_), x_msg_.delta1_true());
  x_msg_.aero_clamped(stepper_.AeroClamped(x_, air, deflection_rad_));
  batch_.samples().push_back(x_msg_);  // within the reserved capacity: no allocation
  if (batch_.samples().size() >= batch_steps_) FlushRecord(false, false, 0);
}

void PlantNode::FlushRecord(bool end_of_run, bool diverged, std::uint64_t end_step) {
  if (batch_.samples().empty() && !end_of_run) return;
  const std::uint64_t first =
      batch_.samples().empty() ? end_step : batch_.samples().front().stamp().step();
  dds::FillStamp(batch_.stamp(), first, first * dt_s_, node_.options().run_id, batch_seq_);
  batch_.end_of_run(end_of_run);
  batch_.diverged(diverged);
  batch_.end_step(end_step);
  // The state that left the envelope is x_ itself: the loop stops right after it.
  const char* reason = diverged ? loop::EnvelopeViolation(x_) : nullptr;
  batch_.diverged_reason(reason != nullptr ? reason : "");
  const bool ok = true_state_.Write(batch_);
  batch_.samples().clear();
  if (!ok) throw dds::NodeError("true_state write refused at step " + std::to_string(first));
}

void PlantNode::PublishMeasurement(std::uint64_t k, double t, const plant::AirData& air) {
  const plant::Measurement m = stepper_.Measure(x_, air);
  dds::FillStamp(m_msg_.stamp(), k, t, node_.options().run_id, measurement_seq_);
  dds::ToArray(m.attitude_rad, m_msg_.attitude_rad());
  dds::ToArray(m.body_rates_radps, m_msg_.body_rates_radps());
  m_msg_.dynamic_pressure_Pa(m.air_data.dynamic_pressure_Pa);
  m_msg_.mach(m.air_data.mach);
  m_msg_.V_mps(m.air_data.V_mps);
  m_msg_.gamma_rad(m.air_data.gamma_rad);
  // The record first: after the write the controller (on the same core in real time) would wait
  // for it.
  RecordTrueState(k, t, m, air);
  // Marked before the write (real time only): the DDS hop that follows is the write call plus
  // the delivery, and the loop starts with it.
  rt_.MarkNow(k, realtime::LatencyEvent::kPlantPublishesMeasurements);
  if (!measurement_.Write(m_msg_)) {
    throw dds::NodeError("measurement write refused at step " + std::to_string(k));
  }
}

void PlantNode::RunSteps(std::uint64_t steps) {
  bool diverged = false;
  std::uint64_t k = 0;
  for (; k < steps; ++k) {
    if (node_.stop_requested()) {
      FlushRecord(false, false, 0);  // what was recorded reaches the launcher
      throw dds::NodeError("stopped at step " + std::to_string(k));
    }
    const double t = k * dt_s_;
    const plant::AirData air = stepper_.AirData(x_);
    PublishMeasurement(k, t, air);

    try {
      const Eigen::Vector3d answer = AwaitPositions(k, t);
      // Pipelined: step k integrates with the answer of step k-1 (the MIL runner's delay too).
      deflection_rad_ = pipelined_ ? std::exchange(answered_rad_, answer) : answer;
    } catch (...) {
      FlushRecord(false, false, 0);
      throw;
    }
    const bool inside = stepper_.AdvanceHeld(t, x_, deflection_rad_);
    if (node_.BeatDue(dds::NodeState::kRunning)) {
      char detail[40] = "";  // no allocation in the loop
      if (node_.resends()) {
        std::snprintf(detail, sizeof detail, "resent %llu",
                      static_cast<unsigned long long>(node_.resends()));
      }
      node_.Beat(dds::NodeState::kRunning, k + 1, detail);
    }
    if (!inside) {
      diverged = true;
      ++k;
      break;
    }
  }
  FlushRecord(true, diverged, k);
}

}  // namespace hgv::participants
