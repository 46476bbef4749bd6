#pragma once
// The servo side of the protocol seen from a hand-written sender: the servo emulator on the
// in-memory bus, fed raw command frames built from the README (own E2E counters per surface, so
// that a test can restart them as a new bridge would), its feedback decoded frame by frame.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "hgv/can/e2e.h"
#include "hgv/can/memory_bus.h"
#include "hgv/can/servo_codec.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/units.h"

namespace hgv::can::test {

struct ServoSideRig {
  ManualClock clock;
  MemoryBusHub hub{&clock};
  CanMappingConfig map = DefaultCanMapping();
  EmulatorConfig emu_config;
  std::unique_ptr<MemoryBus> emu_bus;
  std::unique_ptr<MemoryBus> sender;
  std::unique_ptr<ServoEmulator> emu;
  std::vector<E2eProtector> command_tx;

  ServoSideRig() { emu_config.profiles.push_back({"none", {}}); }

  void Build() {
    emu_bus = hub.Attach("servo");
    sender = hub.Attach("sender");
    emu_bus->Open();
    sender->Open();
    emu = std::make_unique<ServoEmulator>(map, emu_config, *emu_bus, 0x1);
    emu->Start();
    NewSender();
  }
  // A new bridge process: its counters start again at 0.
  void NewSender() {
    command_tx.clear();
    for (int i = 0; i < kSurfaceCount; ++i) command_tx.emplace_back(map.e2e, map.servos[i].command);
  }
  void Service() {
    emu->Service();
    while (emu_bus->pending() > 0) emu->OnRead(emu_bus->Read(std::chrono::nanoseconds(0)));
    emu->Service();
  }
  CanFrame CommandFrame(uint16_t step, double deg, CommandMode mode = CommandMode::kNormal,
                        int surface = 0) {
    CanFrame f;
    f.id = map.servos[surface].command.can_id;
    f.dlc = kServoFrameDlc;
    ServoCodec(map.servos[surface]).EncodeCommand({deg * kDegToRad, step, mode}, f.data.data());
    command_tx[surface].Protect(f.data.data(), f.dlc);
    command_tx[surface].Advance();
    return f;
  }
  // Sends one aileron command and returns the feedback the servo answered with, if any.
  std::optional<FeedbackMessage> Command(uint16_t step, double deg,
                                         CommandMode mode = CommandMode::kNormal) {
    Drain();
    sender->Write(CommandFrame(step, deg, mode));
    Service();
    std::optional<FeedbackMessage> out;
    for (const CanFrame& f : Drain()) {
      if (f.id != map.servos[0].feedback.can_id) continue;
      FeedbackMessage m;
      ServoCodec(map.servos[0]).DecodeFeedback(f.data.data(), &m);
      out = m;
    }
    return out;
  }
  std::vector<CanFrame> Drain() {
    std::vector<CanFrame> frames;
    while (sender->pending() > 0) {
      const ReadResult r = sender->Read(std::chrono::nanoseconds(0));
      if (r.status == ReadStatus::kFrame) frames.push_back(r.frame);
    }
    return frames;
  }
  // Lets `seconds` pass with the servo serviced every 10 ms and no command sent; returns the
  // aileron heartbeats sent meanwhile.
  std::vector<HeartbeatMessage> Silence(double seconds) {
    std::vector<HeartbeatMessage> beats;
    for (double t = 0; t < seconds - 1e-9; t += 0.01) {
      clock.Advance(std::chrono::milliseconds(10));
      Service();
      for (const CanFrame& f : Drain()) {
        if (f.id != map.servos[0].heartbeat.can_id) continue;
        HeartbeatMessage m;
        ServoCodec(map.servos[0]).DecodeHeartbeat(f.data.data(), &m);
        beats.push_back(m);
      }
    }
    return beats;
  }
  const EmulatorCounters& counters() const { return emu->counters(0); }
  uint64_t Rejected(RejectReason r) const {
    return counters().commands_rejected[static_cast<int>(r)];
  }
};

}  // namespace hgv::can::test
