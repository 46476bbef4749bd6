#pragma once
// The `bench.realtime:` section of a scenario (read by bench/config/src/bench_config.cc with the
// rest of the bench section, strictly): how each participant runs when bench.mode is realtime.
//   realtime:
//     grace_s: 0.5              # start-up whose misses are reported apart
//     lock_memory: true         # mlockall; refused -> warning
//     timer_slack_ns: 1
//     feedback_timeout_s: 0.1   # the plant waits this long for a step's feedback, then holds
//     schedule: chain           # chain | pipelined (below)
//     plant:      {rate_hz: 1000, fifo_priority: 0, cpus: []}
//     controller: {fifo_priority: 0, cpus: [], slow_every: 0, slow_us: 0}
//     bridge:     {fifo_priority: 0, cpus: [], slow_every: 0, slow_us: 0}
//     servo_emulator: {fifo_priority: 0, cpus: []}
// The plant runs on absolute deadlines at rate_hz (= 1 / steps.plant_step_s); the controller
// and the bridge are triggered by their input sample at that rate and count a step that takes
// longer than one period as an overrun. slow_every/slow_us make a participant deliberately late:
// slow_us of busy work on every slow_every-th step.
// schedule: `chain`: the plant integrates step k with the feedback of step k, which must arrive
// before release k+1 (the whole chain inside one period). `pipelined`: the plant integrates step k
// with the feedback of step k-1 (as a real HIL frame does), so the chain has a full period plus
// the plant's slack; the model-in-the-loop comparison models the same one-step delay.

#include <cstdint>
#include <string>
#include <vector>

namespace hgv::bench {

struct RealtimeParticipantConfig {
  double rate_hz = 1000.0;  // plant only
  int fifo_priority = 0;    // 0: default scheduler, 1..99 SCHED_FIFO
  std::vector<int> cpus;    // empty: any
  uint64_t slow_every = 0;  // 0: never
  double slow_us = 0.0;
};

enum class Schedule { kChain, kPipelined };
const char* ToString(Schedule schedule);

struct RealtimeConfig {
  double grace_s = 0.5;
  bool lock_memory = true;
  long timer_slack_ns = 1;
  double feedback_timeout_s = 0.1;
  Schedule schedule = Schedule::kChain;
  bool pipelined() const { return schedule == Schedule::kPipelined; }
  RealtimeParticipantConfig plant, controller, bridge, servo_emulator;
};

}  // namespace hgv::bench
