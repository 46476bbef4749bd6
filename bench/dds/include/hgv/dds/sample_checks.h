#pragma once
// What each participant does with a sample it took, without DDS: the checks that decide whether a
// sample is used, and what it changes. The nodes and the launcher's recorder call these; the
// dds_samples fuzz target feeds them arbitrary field values.

#include <cstdint>

#include "hgv/msg/hgv_bench.h"

namespace hgv::dds {

enum class ControlDecision : std::uint8_t {
  kOtherRun,  // stamped for another run: ignored
  kStart,     // the start of this run, the first one
  kStop,      // the stop of this run
  kIgnored,   // a repeated start, a start after the stop, an unknown command
};

// A bench_control sample for a node of run `run_id` that has `started` / `stopped` already.
// A start must ask for at least one step.
ControlDecision AcceptControl(const msg::BenchControl& c, std::uint32_t run_id, bool started,
                              bool stopped);

enum class HeartbeatDecision : std::uint8_t {
  kAccept,
  kOtherRun,      // of another run: ignored, not counted
  kForgedName,    // claims a participant other than its writer's: dropped and counted
  kInvalidState,  // a state outside 0..4: dropped and counted
};

// A heartbeat for the launcher of run `run_id`, written by the participant named `writer` (its
// discovery name, writer_guard.h).
HeartbeatDecision AcceptHeartbeat(const msg::Heartbeat& hb, const char* writer,
                                  std::uint32_t run_id);

// The answer the lockstep chain waits for: the sample of step `step` of run `run_id` (samples of
// other steps are the re-sent or the stale; they are skipped).
bool IsAnswerOf(const msg::Stamp& stamp, std::uint64_t step, std::uint32_t run_id);

// A record batch sample (true state, estimate) of step `step`, for a recorder that joined
// `joined` steps of `planned`: a step already joined or beyond the plan is never stored, so no
// sample can grow the recorder's pending maps without bound.
bool AcceptRecordStep(std::uint64_t step, std::uint64_t joined, std::uint64_t planned);

}  // namespace hgv::dds
