#include "hgv/launcher/fault_commander.h"

#include "hgv/dds/fault_messages.h"

namespace hgv::launcher {

namespace {
nlohmann::json RampJson(const msg::FaultRamp& r) {
  return {{"before", r.before()},
          {"start", r.start_value()},
          {"end", r.end_value()},
          {"t_start_s", r.t_start_s()},
          {"t_end_s", r.t_end_s()}};
}
}  // namespace

FaultCommander::FaultCommander(dds::DdsParticipant& participant, dds::Wakeup* wakeup)
    : command_(participant, dds::kFaultCommandTopic, wakeup),
      ack_(participant, dds::kFaultAckTopic, wakeup) {}

void FaultCommander::Send(std::uint32_t run_id,
                          const std::array<actuator::SurfaceFault, 3>& faults) {
  run_id_ = run_id;
  sent_.clear();
  acks_.clear();
  for (int i = 0; i < 3; ++i) {
    msg::FaultCommand c;
    dds::FillStamp(c.stamp(), 0, 0.0, run_id, seq_);
    c.command_id(next_id_);
    c.surface(static_cast<std::uint8_t>(i));
    c.fault(dds::ToMessage(faults[i]));
    if (!command_.Write(c)) {
      throw dds::DdsError(std::string("fault_command write refused for ") +
                          actuator::SurfaceName(i));
    }
    sent_[next_id_++] = i;
  }
}

void FaultCommander::Poll() {
  msg::FaultAck a;
  while (ack_.Take(a)) {
    if (a.stamp().run_id() != run_id_) continue;
    auto it = sent_.find(a.command_id());
    if (it == sent_.end()) continue;  // an answer to a command of another run
    acks_[it->second] = a;
  }
}

std::string FaultCommander::Rejections() const {
  std::string s;
  for (const auto& [surface, a] : acks_) {
    if (a.accepted()) continue;
    s += std::string(s.empty() ? "" : "; ") + actuator::SurfaceName(surface) + ": " +
         a.reason().to_string();
  }
  return s;
}

std::string FaultCommander::Missing() const {
  std::string s;
  for (const auto& [id, surface] : sent_) {
    if (acks_.count(surface)) continue;
    s += std::string(s.empty() ? "" : ", ") + actuator::SurfaceName(surface) + " (command " +
         std::to_string(id) + ")";
  }
  if (ack_.matched() == 0) s += "; no fault_ack writer (bridge) matched";
  return s;
}

std::string FaultCommander::error() const {
  std::string s = command_.error();
  const std::string r = ack_.error();
  if (!r.empty()) s += (s.empty() ? "" : "; ") + r;
  return s;
}

nlohmann::json FaultCommander::Summary() const {
  nlohmann::json j;
  j["injector"] = "bridge";
  for (const auto& [id, surface] : sent_) {
    nlohmann::json s;
    s["command_id"] = id;
    auto it = acks_.find(surface);
    if (it == acks_.end()) {
      s["acknowledged"] = false;
    } else {
      const msg::FaultAck& a = it->second;
      const std::uint8_t mode = a.applied().mode();
      s["acknowledged"] = true;
      s["accepted"] = a.accepted();
      s["by"] = a.injector().to_string();
      s["reason"] = a.reason().to_string();
      s["applied"] = {{"mode", dds::FaultModeName(static_cast<actuator::FaultMode>(mode))},
                      {"gain", RampJson(a.applied().gain())},
                      {"bias_rad", RampJson(a.applied().bias_rad())}};
      s["acknowledged_at_step"] = a.stamp().step();
    }
    j["surfaces"][actuator::SurfaceName(surface)] = s;
  }
  return j;
}

}  // namespace hgv::launcher
