#pragma once
// Test rig: the bridge's CAN half, the servo emulator and a sniffer on one in-memory bus with a
// manual clock, stepped by hand so that every test is deterministic.

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <vector>

#include "hgv/can/memory_bus.h"
#include "hgv/can/servo_bridge.h"
#include "hgv/can/servo_codec.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/units.h"

namespace hgv::can::test {

using Deg3 = std::array<double, 3>;

inline std::array<double, 3> Rad(const Deg3& deg) {
  return {deg[0] * kDegToRad, deg[1] * kDegToRad, deg[2] * kDegToRad};
}

struct Rig {
  ManualClock clock;
  MemoryBusHub hub{&clock};
  CanMappingConfig map = DefaultCanMapping();
  EmulatorConfig emu_config;
  unsigned emulated = 0x7;
  std::unique_ptr<MemoryBus> emu_bus;
  std::unique_ptr<MemoryBus> sniffer;
  std::unique_ptr<ServoEmulator> emu;
  std::unique_ptr<CanServoBridge> bridge;
  MemoryBus* bridge_bus = nullptr;
  bool deliver_to_emulator = true;

  Rig() { emu_config.profiles.push_back({"none", {}}); }

  void Build() {
    emu_bus = hub.Attach("emulator");
    sniffer = hub.Attach("sniffer");
    auto b = hub.Attach("bridge");
    bridge_bus = b.get();
    emu_bus->Open();
    sniffer->Open();
    emu = std::make_unique<ServoEmulator>(map, emu_config, *emu_bus, emulated);
    emu->Start();
    bridge = std::make_unique<CanServoBridge>(map, std::move(b));
    bridge->Configure();
    bridge->Activate();
  }
  // Lets the emulator handle what it received and do what is due.
  void ServiceEmulator() {
    emu->Service();
    while (emu_bus->pending() > 0) {
      const ReadResult r = emu_bus->Read(std::chrono::nanoseconds(0));
      if (deliver_to_emulator) emu->OnRead(r);
    }
    emu->Service();
  }
  void BringUp() {
    Build();
    ServiceEmulator();
    bridge->Poll(std::chrono::nanoseconds(0));
  }
  void Step(uint32_t step, const Deg3& deg) {
    bridge->SendCommand(step, Rad(deg));
    ServiceEmulator();
    bridge->Poll(std::chrono::nanoseconds(0));
  }
  // Lets `seconds` pass in 10 ms slices with heartbeats flowing (and anything else due).
  void Idle(double seconds, bool service_emulator = true) {
    for (double t = 0; t < seconds - 1e-9; t += 0.01) {
      clock.Advance(std::chrono::milliseconds(10));
      if (service_emulator) ServiceEmulator();
      bridge->Poll(std::chrono::nanoseconds(0));
    }
  }
  std::vector<CanFrame> Sniffed(uint32_t id) {
    std::vector<CanFrame> out;
    while (sniffer->pending() > 0) {
      const ReadResult r = sniffer->Read(std::chrono::nanoseconds(0));
      if (r.status == ReadStatus::kFrame) last_seen[r.frame.id] = r.frame;
      if (r.status == ReadStatus::kFrame && r.frame.id == id) out.push_back(r.frame);
    }
    return out;
  }
  std::map<uint32_t, CanFrame> last_seen;
  double PositionDeg(int surface) const {
    return bridge->Feedback()[surface].position_rad / kDegToRad;
  }
};

}  // namespace hgv::can::test
