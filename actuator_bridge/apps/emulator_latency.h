#pragma once
// The servo emulator's two hops of the latency log (bench/realtime/latency_events.h): "servo
// receives command" (the command frame's receive timestamp, kernel where the backend has one) and
// "servo sends feedback" (just before the feedback frame goes to the bus: BeforeWrite, from a
// WriteHookBus), both for the bridge step the servo applied. Read off the emulator's counters after each call into it, so the
// emulator itself stays free of clocks and logs. One mark per surface; the last of the three
// surfaces of a step is what the log keeps (a repeated mark replaces the earlier one).

#include <array>
#include <cstdint>
#include <memory>

#include "hgv/can/can_bus.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/realtime/latency_log.h"

namespace hgv::can {

class EmulatorLatencyMarks {
 public:
  EmulatorLatencyMarks(const ServoEmulator& emulator, CanBus& bus,
                       std::unique_ptr<realtime::LatencyLogWriter> log);
  // After emulator.OnRead(r).
  void AfterRead(const ReadResult& r);
  // Just before `frame` is written (WriteHookBus): marks a feedback frame.
  void BeforeWrite(const CanFrame& frame, const CanMappingConfig& mapping);
  void Close();

 private:
  const ServoEmulator& emu_;
  CanBus& bus_;
  std::unique_ptr<realtime::LatencyLogWriter> log_;
  std::array<uint64_t, kSurfaceCount> accepted_{};
};

}  // namespace hgv::can
