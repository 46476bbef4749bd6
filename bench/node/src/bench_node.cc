#include "hgv/node/bench_node.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "hgv/config/run_plan.h"
#include "hgv/dds/sample_checks.h"

namespace hgv::dds {

namespace {
constexpr auto kPollSlice = std::chrono::milliseconds(50);
constexpr std::size_t kMaxBeatDetail = 255;  // Heartbeat.detail is a string<256>
}  // namespace

SecurityProfile ParticipantSecurity(const bench::BenchConfig& bench, const std::string& plan_path,
                                    const std::string& name) {
  if (!bench.dds.security) return {};
  return {config::SecurityProfilePath(plan_path, name), SecurityProfileName(name)};
}

BenchNode::BenchNode(const std::string& name, const bench::BenchConfig& bench,
                     const NodeOptions& options)
    : name_(name), options_(options), supervision_(bench.supervision) {
  participant_ = std::make_unique<DdsParticipant>(
      bench.dds.qos_profiles, bench.dds.participant_profile, bench.dds.domain_id, name,
      ParticipantSecurity(bench, options.plan_path, name));
  heartbeat_ = std::make_unique<TopicWriter<msg::HeartbeatPubSubType>>(*participant_,
                                                                       kHeartbeatTopic, &wakeup_);
  control_ = std::make_unique<TopicReader<msg::BenchControlPubSubType>>(
      *participant_, kBenchControlTopic, &wakeup_);
  beat_.participant(name_);
}

BenchNode::~BenchNode() {
  control_.reset();
  heartbeat_.reset();
  participant_.reset();
}

void BenchNode::PollControl() {
  msg::BenchControl c;
  while (control_->Take(c)) {  // only the launcher's (writer_guard.h)
    const ControlDecision d = AcceptControl(c, options_.run_id, started_, stop_commanded_);
    if (d == ControlDecision::kOtherRun) ++control_other_run_;
    // Who sent it and when: rare (one start, one stop), so the record may allocate.
    const auto origin = [&] {
      return nlohmann::json{{"from", control_->last_origin()},
                            {"guid_prefix", ToString(control_->last_writer())},
                            {"step", c.stamp().step()},
                            {"steps", c.steps()},
                            {"seq", c.stamp().seq()}};
    };
    if (d == ControlDecision::kStop) {
      stop_commanded_ = true;
      stop_origin_ = origin();
    }
    if (d == ControlDecision::kStart) {
      started_ = true;
      start_ = c;
      start_origin_ = origin();
    }
  }
}

nlohmann::json BenchNode::IntegrityReport() const {
  nlohmann::json j = integrity_extra_;
  j["participant"] = name_;
  j["guid_prefix"] = ToString(participant_->guid_prefix());
  j["dropped"] = participant_->ledger().Report();
  j["dropped_total"] = participant_->ledger().dropped();
  j["start"] = start_origin_;
  j["stop"] = stop_origin_;
  j["control_of_other_runs"] = control_other_run_;
  // Lockstep re-sends: a foreign writer's flood pushing samples out of keep-last readers shows
  // here.
  j["resends"] = resends_;
  j["name_conflicts"] = participant_->directory().Conflicts();
  j["peers"] = participant_->directory().Peers();
  return j;
}

void BenchNode::WriteIntegrityReport() const {
  const nlohmann::json j = IntegrityReport();
  std::cerr << name_ << ": integrity exit summary: " << j.dump() << "\n" << std::flush;
  if (options_.integrity_report.empty()) return;
  const std::string tmp = options_.integrity_report + ".tmp";
  std::ofstream(tmp) << j.dump(2) << "\n";
  std::rename(tmp.c_str(), options_.integrity_report.c_str());  // whole or absent
}

bool BenchNode::stop_requested() {
  PollControl();
  return stop_commanded_ || StopSignalled();
}

bool BenchNode::BeatDue(NodeState state) const {
  return state != last_state_ || std::chrono::steady_clock::now() - last_beat_ >=
                                     std::chrono::duration<double>(supervision_.heartbeat_period_s);
}

void BenchNode::Beat(NodeState state, std::uint64_t step, std::string_view detail) {
  if (!BeatDue(state)) return;
  const auto now = std::chrono::steady_clock::now();
  last_state_ = state;
  last_beat_ = now;
  FillStamp(beat_.stamp(), step, 0.0, options_.run_id, heartbeat_sequence_);
  beat_.state(static_cast<std::uint8_t>(state));
  beat_.detail().assign(detail.data(), std::min(detail.size(), kMaxBeatDetail));
  heartbeat_->Write(beat_);
}

std::string BenchNode::Missing(const NodeLifecycle& lifecycle) const {
  return endpoints_.Missing() + (lifecycle.missing ? lifecycle.missing() : "") +
         endpoints_.QosErrors();
}

msg::BenchControl BenchNode::WaitForStart(const NodeLifecycle& lifecycle) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(supervision_.start_timeout_s);
  while (true) {
    if (stop_requested()) throw NodeError("stopped before the start");
    const std::string qos = endpoints_.QosErrors();
    if (!qos.empty()) throw NodeError("QoS cannot match: " + qos);
    const bool ready = !lifecycle.ready || lifecycle.ready();  // first: it may serve the bus
    const bool ok = ready && endpoints_.Matched();
    if (ok && started_) return start_;
    Beat(ok ? NodeState::kReady : NodeState::kStarting, 0, ok ? "" : Missing(lifecycle));
    if (std::chrono::steady_clock::now() > deadline) {
      throw NodeError(ok ? "no start command from the launcher within " +
                               std::to_string(supervision_.start_timeout_s) + " s"
                         : "discovery/matching not complete within " +
                               std::to_string(supervision_.start_timeout_s) +
                               " s: " + Missing(lifecycle));
    }
    wakeup_.WaitFor(kPollSlice, [&] { return false; });
  }
}

int BenchNode::Run(const NodeLifecycle& lifecycle) {
  std::uint64_t step = 0;
  try {
    const msg::BenchControl start = WaitForStart(lifecycle);
    lifecycle.run_steps(start);
    step = start.steps();
    if (lifecycle.after_run) {
      lifecycle.after_run(step);
    } else {
      WaitForStop(step, 3600.0);
    }
    WriteIntegrityReport();
    return 0;
  } catch (const std::exception& e) {
    Fail(e.what(), step);
    try {
      WriteIntegrityReport();
    } catch (...) {
    }
    return 1;
  }
}

bool BenchNode::WaitUntil(const std::function<bool()>& ready, double timeout_s, NodeState state,
                          std::uint64_t step, const std::string& what,
                          const std::function<void()>& on_idle) {
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(timeout_s);
  const auto resend = std::chrono::duration<double>(supervision_.resend_period_s);
  auto next_resend = start + resend;
  while (true) {
    if (wakeup_.WaitFor(kPollSlice, ready)) return true;
    if (stop_requested()) return false;
    Beat(state, step);
    const auto now = std::chrono::steady_clock::now();
    if (on_idle && now > next_resend) {
      on_idle();
      ++resends_;
      next_resend = now + resend;
    }
    if (now > deadline) {
      throw NodeError("no " + what + " within " + std::to_string(timeout_s) + " s (step " +
                      std::to_string(step) + ")");
    }
  }
}

void BenchNode::WaitForStop(std::uint64_t step, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!stop_requested() && std::chrono::steady_clock::now() < deadline) {
    Beat(NodeState::kDone, step);
    wakeup_.WaitFor(kPollSlice, [&] { return false; });
  }
}

void BenchNode::Fail(const std::string& message, std::uint64_t step) {
  std::cerr << name_ << ": " << message << "\n";
  try {
    Beat(NodeState::kFailed, step, message);
  } catch (...) {
  }
}

}  // namespace hgv::dds
