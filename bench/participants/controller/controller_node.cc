#include "controller_node.h"

#include "hgv/config/loop_params.h"
#include "hgv/dds/sample_checks.h"
#include "hgv/loop/controller_stepper.h"

namespace hgv::participants {

namespace {

// The controller the launcher's start command names.
bench::ControllerKind StartedController(const msg::BenchControl& start) {
  for (bench::ControllerKind kind :
       {bench::ControllerKind::kProposed, bench::ControllerKind::kBaseline}) {
    if (start.controller() == bench::ToString(kind)) return kind;
  }
  throw dds::NodeError("start command names an unknown controller '" +
                       start.controller().to_string() + "'");
}

}  // namespace

ControllerNode::ControllerNode(const bench::ScenarioConfig& config, const bench::BenchConfig& bench,
                               const dds::NodeOptions& options)
    : config_(config),
      rt_(bench.realtime_mode(), bench.realtime, bench.realtime.controller, "controller",
          latency::kSourceController, options.latency_log, options.rt_stats),
      node_((rt_.SetUp(), "controller"), bench, options),
      measurement_(node_.participant(), dds::kMeasurementTopic, &node_.wakeup()),
      command_(node_.participant(), dds::kSurfaceCommandTopic, &node_.wakeup()),
      estimate_(node_.participant(), dds::kObserverEstimateTopic, &node_.wakeup()),
      batch_steps_(static_cast<std::size_t>(bench.record.batch_steps)) {
  batch_.samples().reserve(batch_steps_);
  dds::NodeEndpoints& endpoints = node_.endpoints();
  endpoints.Require(measurement_, "no writer of measurement (plant)");
  endpoints.Require(command_, "no reader of surface_command (bridge)");
  endpoints.Require(estimate_, "no reader of observer_estimate (launcher's recorder)");
}

void ControllerNode::FlushRecord() {
  if (batch_.samples().empty()) return;
  const std::uint64_t first = batch_.samples().front().stamp().step();
  dds::FillStamp(batch_.stamp(), first, batch_.samples().front().stamp().sim_time_s(),
                 node_.options().run_id, batch_seq_);
  const bool ok = estimate_.Write(batch_);
  batch_.samples().clear();
  if (!ok) throw dds::NodeError("observer_estimate write refused at step " + std::to_string(first));
}

int ControllerNode::Run() {
  return node_.Run({nullptr, nullptr,
                    [this](const msg::BenchControl& start) {
                      RunSteps(start.steps(), StartedController(start));
                    },
                    [this](std::uint64_t steps) { AnswerResends(steps); }});
}

// Until the stop: the plant re-sends the last step's measurement while it waits for that step's
// answer, so a last command that never arrived (a keep-last reader's sample pushed out by a
// foreign writer's flood) is sent again, as within the run.
void ControllerNode::AnswerResends(std::uint64_t steps) {
  const std::uint32_t run = node_.options().run_id;
  node_.WaitUntil(
      [&] {
        while (measurement_.Take(m_msg_)) {
          if (steps > 0 && dds::IsAnswerOf(m_msg_.stamp(), steps - 1, run)) command_.Write(u_msg_);
        }
        return false;
      },
      3600.0, dds::NodeState::kDone, steps, "stop");
}

void ControllerNode::RunSteps(std::uint64_t steps, bench::ControllerKind kind) {
  loop::ControllerStepper controller(bench::ControllerParamsOf(config_), kind);
  const double dt = config_.steps.control_period_s;
  const std::uint32_t run = node_.options().run_id;

  for (std::uint64_t k = 0; k < steps; ++k) {
    bool have = false;
    const auto ready = [&] {
      while (!have && measurement_.Take(m_msg_)) {
        // Real time: a newer measurement replaces one we missed (keep-last-1); go on from it.
        if (m_msg_.stamp().run_id() != run) continue;  // an earlier run's plant
        have =
            dds::IsAnswerOf(m_msg_.stamp(), k, run) || (rt_.enabled() && m_msg_.stamp().step() > k);
        // The plant re-sent the measurement it has no answer to: our command was lost.
        if (k > 0 && m_msg_.stamp().step() == k - 1) command_.Write(u_msg_);
      }
      return have;
    };
    // The plant may stop early (diverged): then no more measurements come and the launcher stops
    // us.
    bool got = false;
    try {
      got = node_.WaitUntil(ready, 1e9, dds::NodeState::kRunning, k, "measurement");
    } catch (...) {
      FlushRecord();
      throw;
    }
    if (!got) {
      FlushRecord();
      rt_.WriteStats();
      return;
    }
    if (rt_.enabled()) k = m_msg_.stamp().step();
    const int64_t t_in = rt_.MarkNow(k, realtime::LatencyEvent::kControllerReceivesMeasurements);
    const double t = k * dt;
    const plant::Measurement m{dds::ToVector(m_msg_.attitude_rad()),
                               dds::ToVector(m_msg_.body_rates_radps()),
                               plant::AirData{m_msg_.dynamic_pressure_Pa(), m_msg_.mach(),
                                              m_msg_.V_mps(), m_msg_.gamma_rad()}};
    const control::ControllerOutput& out = controller.Step(k, m);

    dds::FillStamp(u_msg_.stamp(), k, t, run, command_seq_);
    dds::ToArray(out.command_rad, u_msg_.command_rad());
    // The record's sample first: after the write the bridge (on the same core in real time) would
    // wait for it. Its batch goes out after the command.
    dds::FillStamp(e_msg_.stamp(), k, t, run, estimate_seq_);
    dds::ToArray(out.command_rad, e_msg_.command_rad());
    dds::ToArray(out.delta1_hat, e_msg_.delta1_hat());
    dds::ToArray(out.delta3_hat, e_msg_.delta3_hat());
    dds::ToArray(out.sliding_S, e_msg_.sliding_S());
    dds::ToArray(controller.x1d(), e_msg_.x1d_rad());
    dds::ToArray(out.y1, e_msg_.y1_rad());
    e_msg_.non_finite_replaced(out.non_finite_replaced);
    batch_.samples().push_back(e_msg_);  // within the reserved capacity: no allocation
    rt_.MaybeSlow(k);
    // Marked before the write: the DDS hop that follows is the write call plus the delivery.
    rt_.MarkNow(k, realtime::LatencyEvent::kControllerPublishesCommand);
    if (!command_.Write(u_msg_)) {
      throw dds::NodeError("surface_command write refused at step " + std::to_string(k));
    }
    rt_.StepDone(k, t_in, realtime::MonotonicNowNs());
    if (batch_.samples().size() >= batch_steps_) FlushRecord();
    node_.Beat(dds::NodeState::kRunning, k + 1);
  }
  FlushRecord();
  rt_.WriteStats();
}

}  // namespace hgv::participants
