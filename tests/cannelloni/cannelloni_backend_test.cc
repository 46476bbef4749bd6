// The cannelloni backend chosen by config: the mapping loader takes it (and names a bad endpoint
// spec), MakeCanBus makes it, the peer config is the mirrored link, and the bridge's CAN half
// drives the emulated servos over UDP on 127.0.0.1 exactly as over vcan, with the traffic in a
// candump log. No AF_CAN needed.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#include "hgv/can/bus_factory.h"
#include "hgv/can/cannelloni_bus.h"
#include "hgv/can/emulator_config.h"
#include "hgv/can/servo_bridge.h"
#include "hgv/can/servo_emulator.h"
#include "hgv/config/can_mapping_loader.h"
#include "hgv/config/emulator_config_loader.h"
#include "hgv/units.h"
#include "support/files.h"

namespace hgv::can {
namespace cannelloni_backend_test {

using std::chrono::milliseconds;

const std::string kShipped = std::string(HGV_SOURCE_DIR) + "/config/can/emulated_servos.yaml";

using test::ReadText;

// The shipped mapping with its bus: section replaced.
using config::ConfigError;

// The shipped mapping with its bus replaced, through the mapping loader.
CanMappingConfig MappingWithBus(const std::string& backend, const std::string& interface) {
  YAML::Node root = YAML::Load(ReadText(kShipped));
  root["bus"]["backend"] = backend;
  root["bus"]["interface"] = interface;
  config::YamlReader reader(root, "test.yaml");
  return config::ReadCanMapping(reader);
}

// Ports from the pid, so that parallel test runs on one host do not meet.
uint16_t BasePort(int offset) {
  return static_cast<uint16_t>(30000 + (::getpid() % 5000) * 4 + offset);
}
std::string Spec(uint16_t local, uint16_t remote) {
  return "local=127.0.0.1:" + std::to_string(local) + ",remote=127.0.0.1:" + std::to_string(remote);
}

TEST(CannelloniBackend, LoaderAcceptsItAndKeepsTheSpec) {
  const CanMappingConfig c =
      MappingWithBus("cannelloni", "local=127.0.0.1:20000,remote=127.0.0.1:20001");
  EXPECT_EQ(c.bus.backend, "cannelloni");
  EXPECT_EQ(c.bus.interface, "local=127.0.0.1:20000,remote=127.0.0.1:20001");
}

TEST(CannelloniBackend, LoaderNamesTheKeyOfABadSpec) {
  try {
    MappingWithBus("cannelloni", "vcan0");
    FAIL() << "a network interface name is not a cannelloni spec";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bus.interface"), std::string::npos) << what;
    EXPECT_NE(what.find("vcan0"), std::string::npos) << what;
  }
  try {
    MappingWithBus("udp", "x");
    FAIL() << "unknown backend";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bus.backend"), std::string::npos) << what;
    EXPECT_NE(what.find("cannelloni"), std::string::npos) << what;  // the choices are listed
  }
}

TEST(CannelloniBackend, PeerIsTheMirroredLink) {
  BusConfig bridge;
  bridge.backend = "cannelloni";
  bridge.interface = "local=0.0.0.0:20000,remote=10.0.0.7:20001,batch=3";
  const BusConfig servo = PeerBusConfig(bridge);
  EXPECT_EQ(servo.backend, "cannelloni");
  // A wildcard bind address cannot be sent to; the peer sends to loopback.
  EXPECT_EQ(servo.interface, "local=10.0.0.7:20001,remote=127.0.0.1:20000,batch=3");
  BusConfig vcan;
  EXPECT_EQ(PeerBusConfig(vcan).interface, "vcan0");  // a shared bus: the same interface
  EXPECT_TRUE(CandumpCanWatch(vcan));
  EXPECT_FALSE(CandumpCanWatch(bridge));
  EXPECT_EQ(DescribeBus(bridge), "cannelloni " + bridge.interface);
}

TEST(CannelloniBackend, FactoryMakesItAndRefusesWhatItCannotMake) {
  BusConfig bus;
  bus.backend = "cannelloni";
  bus.interface = Spec(BasePort(0), BasePort(1));
  auto b = MakeCanBus(bus, false);
  ASSERT_NE(dynamic_cast<CannelloniBus*>(b.get()), nullptr) << b->name();
  bus.interface = "can0";
  EXPECT_THROW(MakeCanBus(bus, false), CanBusError);
  bus.backend = "memory";
  EXPECT_THROW(MakeCanBus(bus, false), CanBusError);
}

// The bridge's CAN half and the emulated servos, each on its own end of the UDP link, driven
// step by step from this thread: every command is answered with the feedback of its step, and
// the servo side's candump log holds both directions.
TEST(CannelloniBackend, BridgeAndServosTalkOverUdpWithACandumpLog) {
  CanMappingConfig map =
      MappingWithBus("cannelloni", Spec(BasePort(2), BasePort(3)));
  const EmulatorConfig emu_config = config::LoadEmulatorConfigFile(kShipped);
  const std::string log = ::testing::TempDir() + "/cannelloni_backend_candump.log";
  auto servo_bus = MakeCanBus(PeerBusConfig(map.bus), true, log, "can0");
  servo_bus->Open();
  ServoEmulator emu(map, emu_config, *servo_bus);
  emu.Start();
  CanServoBridge bridge(map, MakeCanBus(map.bus, false));
  bridge.Configure();
  bridge.Activate();

  const auto serve = [&](int rounds) {
    for (int i = 0; i < rounds; ++i) {
      emu.Service();
      ReadResult r = servo_bus->Read(std::chrono::nanoseconds(0));
      while (r.status == ReadStatus::kFrame) {
        emu.OnRead(r);
        r = servo_bus->Read(std::chrono::nanoseconds(0));
      }
      bridge.Poll(milliseconds(1));
    }
  };
  for (int i = 0; i < 200 && bridge.state() != BridgeState::kOperational; ++i) serve(1);
  ASSERT_EQ(bridge.state(), BridgeState::kOperational) << "no heartbeats over UDP";

  const std::array<double, 3> u{2.0 * kDegToRad, -3.0 * kDegToRad, 1.0 * kDegToRad};
  for (uint32_t k = 0; k < 50; ++k) {
    ASSERT_TRUE(bridge.SendCommand(k, u));
    bool answered = false;
    for (int i = 0; i < 500 && !answered; ++i) {
      serve(1);
      answered = true;
      for (int s = 0; s < kSurfaceCount; ++s) answered &= bridge.Feedback()[s].step == k;
    }
    ASSERT_TRUE(answered) << "step " << k;
  }
  // 50 steps of 40/(s+40) at 1 ms: each surface has moved 1 - exp(-40 * 0.05) of the way.
  for (int s = 0; s < kSurfaceCount; ++s) {
    const double expected = u[s] * (1.0 - std::exp(-40.0 * 0.05));
    EXPECT_NEAR(bridge.Feedback()[s].position_rad, expected,
                0.02 * std::abs(u[s]) + 0.01 * kDegToRad)
        << SurfaceName(s);
  }
  EXPECT_EQ(bridge.Counters().RejectedTotal(), 0u);
  servo_bus->Close();

  // Both directions in the log: the aileron's command (0x110) and feedback (0x210) frames.
  const std::string text = ReadText(log);
  int commands = 0, feedbacks = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.find(" can0 110#") != std::string::npos) ++commands;
    if (line.find(" can0 210#") != std::string::npos) ++feedbacks;
  }
  EXPECT_GE(commands, 50);
  EXPECT_GE(feedbacks, 50);
}

}  // namespace cannelloni_backend_test
}  // namespace hgv::can
