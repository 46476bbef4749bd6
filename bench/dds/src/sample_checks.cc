#include "hgv/dds/sample_checks.h"

#include <cstring>

#include "hgv/dds/topics.h"

namespace hgv::dds {

ControlDecision AcceptControl(const msg::BenchControl& c, std::uint32_t run_id, bool started,
                              bool stopped) {
  if (c.stamp().run_id() != run_id) return ControlDecision::kOtherRun;
  if (c.command() == kCommandStop) return ControlDecision::kStop;
  if (c.command() == kCommandStart && !started && !stopped && c.steps() > 0) {
    return ControlDecision::kStart;
  }
  return ControlDecision::kIgnored;
}

HeartbeatDecision AcceptHeartbeat(const msg::Heartbeat& hb, const char* writer,
                                  std::uint32_t run_id) {
  if (hb.stamp().run_id() != run_id) return HeartbeatDecision::kOtherRun;
  if (std::strcmp(hb.participant().c_str(), writer) != 0) return HeartbeatDecision::kForgedName;
  if (hb.state() > static_cast<std::uint8_t>(NodeState::kFailed)) {
    return HeartbeatDecision::kInvalidState;
  }
  return HeartbeatDecision::kAccept;
}

bool IsAnswerOf(const msg::Stamp& stamp, std::uint64_t step, std::uint32_t run_id) {
  return stamp.step() == step && stamp.run_id() == run_id;
}

bool AcceptRecordStep(std::uint64_t step, std::uint64_t joined, std::uint64_t planned) {
  return step >= joined && step < planned;
}

}  // namespace hgv::dds
