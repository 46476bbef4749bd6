// The conformance checker of `./bench/hil check-actuator` against the built-in emulator on the
// in-memory bus (it passes), and against the emulator made wrong on its way to the bus: a CRC
// with the wrong polynomial, no heartbeat, the position's sign flipped. Each fails the check
// that names the fault. JUnit XML as CI reads it.

#include <gtest/gtest.h>

#include <map>

#include "actuator_check.h"
#include "actuator_check_report.h"
#include "can_rig.h"
#include "hgv/can/servo_message_map.h"
#include "support/reference_crc.h"

namespace hgv::can {
namespace actuator_check_test {

enum class Breakage { kNone, kCrcPolynomial, kNoHeartbeat, kSign };

// The servo's side of the bus, made wrong as a faulty third-party servo would be.
class BrokenServoBus final : public CanBus {
 public:
  BrokenServoBus(CanBus& inner, const CanMappingConfig& map, Breakage b)
      : inner_(inner), map_(map), breakage_(b) {}
  void Open() override { inner_.Open(); }
  void Close() override { inner_.Close(); }
  void SetFilters(const std::vector<CanFilter>& f) override { inner_.SetFilters(f); }
  ReadResult Read(std::chrono::nanoseconds t) override { return inner_.Read(t); }
  int64_t NowNs() const override { return inner_.NowNs(); }
  std::string name() const override { return "broken:" + inner_.name(); }
  WriteStatus Write(const CanFrame& frame) override {
    CanFrame f = frame;
    const auto ref = LookupServoMessage(map_, f.id);
    if (!ref) return inner_.Write(f);
    const ServoChannelConfig& c = map_.servos[ref->surface];
    const bool heartbeat = ref->kind == ServoMessageKind::kHeartbeat;
    if (breakage_ == Breakage::kNoHeartbeat && heartbeat) return WriteStatus::kOk;
    uint8_t poly = 0x1D;
    if (breakage_ == Breakage::kCrcPolynomial) poly = 0x2F;
    if (breakage_ == Breakage::kSign && ref->kind == ServoMessageKind::kFeedback) {
      const int16_t p = static_cast<int16_t>(f.data[2] | (f.data[3] << 8));
      const auto q = static_cast<uint16_t>(-p);
      f.data[2] = static_cast<uint8_t>(q & 0xFF);
      f.data[3] = static_cast<uint8_t>(q >> 8);
    }
    const uint16_t data_id = heartbeat ? c.heartbeat.data_id : c.feedback.data_id;
    std::vector<uint8_t> crc_in{static_cast<uint8_t>(data_id & 0xFF), 0x00};
    crc_in.insert(crc_in.end(), f.data.begin() + 1, f.data.begin() + 8);
    f.data[0] = hgv::test::BitwiseCrc(poly, crc_in);
    return inner_.Write(f);
  }

 private:
  CanBus& inner_;
  const CanMappingConfig& map_;
  Breakage breakage_;
};

struct CheckRig {
  ManualClock clock;
  MemoryBusHub hub{&clock};
  CanMappingConfig map = DefaultCanMapping();
  EmulatorConfig emu_config;
  std::unique_ptr<MemoryBus> emu_bus;
  std::unique_ptr<BrokenServoBus> servo_side;
  std::unique_ptr<ServoEmulator> emu;

  explicit CheckRig(Breakage b) {
    emu_config.profiles.push_back({"none", {}});
    emu_bus = hub.Attach("servo");
    emu_bus->Open();
    servo_side = std::make_unique<BrokenServoBus>(*emu_bus, map, b);
    emu = std::make_unique<ServoEmulator>(map, emu_config, *servo_side);
    emu->Start();
  }
  void Pump() {
    emu->Service();
    while (emu_bus->pending() > 0) emu->OnRead(emu_bus->Read(std::chrono::nanoseconds(0)));
    emu->Service();
  }
  std::map<std::string, CheckResult> Check() {
    CheckOptions o;
    o.model = emu_config.params;
    o.servo_timeout_s = emu_config.command_timeout_s;
    ActuatorChecker checker(
        map, o, [this] { return hub.Attach("checker"); }, [this] { Pump(); });
    results = checker.RunAll();
    std::map<std::string, CheckResult> by_name;
    for (const CheckResult& r : results) by_name[r.name] = r;
    return by_name;
  }
  std::vector<CheckResult> results;
};

TEST(ActuatorCheck, TheBuiltInEmulatorPassesEveryCheck) {
  CheckRig rig(Breakage::kNone);
  const auto r = rig.Check();
  EXPECT_EQ(rig.results.size(), 10u);
  for (const CheckResult& c : rig.results) {
    EXPECT_EQ(c.outcome, CheckOutcome::kPass) << c.name << ": " << c.detail;
  }
  EXPECT_TRUE(AllPassed(rig.results));
  const std::string xml = JunitXml(rig.results, "memory");
  EXPECT_NE(xml.find("tests=\"10\" failures=\"0\" skipped=\"0\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("name=\"step_response\""), std::string::npos);
}

TEST(ActuatorCheck, AWrongCrcPolynomialFailsE2eAndHeartbeat) {
  CheckRig rig(Breakage::kCrcPolynomial);
  const auto r = rig.Check();
  EXPECT_EQ(r.at("e2e").outcome, CheckOutcome::kFail);
  EXPECT_NE(r.at("e2e").detail.find("crc"), std::string::npos) << r.at("e2e").detail;
  EXPECT_EQ(r.at("heartbeat").outcome, CheckOutcome::kFail);
  EXPECT_EQ(r.at("step_response").outcome, CheckOutcome::kSkipped);
  EXPECT_FALSE(AllPassed(rig.results));
  const std::string xml = JunitXml(rig.results, "memory");
  EXPECT_NE(xml.find("name=\"e2e\" time=\"0\"><failure message=\"frames from the servo rejected: "
                     "crc"),
            std::string::npos)
      << xml;
}

TEST(ActuatorCheck, NoHeartbeatFailsTheHeartbeatCheck) {
  CheckRig rig(Breakage::kNoHeartbeat);
  const auto r = rig.Check();
  EXPECT_EQ(r.at("heartbeat").outcome, CheckOutcome::kFail);
  EXPECT_NE(r.at("heartbeat").detail.find("aileron 0"), std::string::npos)
      << r.at("heartbeat").detail;
  EXPECT_EQ(r.at("e2e").outcome, CheckOutcome::kPass) << r.at("e2e").detail;
}

TEST(ActuatorCheck, AWrongSignFailsTheStepResponseNamingTheSurface) {
  CheckRig rig(Breakage::kSign);
  const auto r = rig.Check();
  EXPECT_EQ(r.at("heartbeat").outcome, CheckOutcome::kPass);
  EXPECT_EQ(r.at("e2e").outcome, CheckOutcome::kPass) << r.at("e2e").detail;
  EXPECT_EQ(r.at("run_start").outcome, CheckOutcome::kPass) << r.at("run_start").detail;
  EXPECT_EQ(r.at("step_response").outcome, CheckOutcome::kFail);
  EXPECT_NE(r.at("step_response").detail.find("aileron at step 0"), std::string::npos)
      << r.at("step_response").detail;
}

}  // namespace actuator_check_test
}  // namespace hgv::can
