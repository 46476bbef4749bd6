// The launcher's fault commander against a stand-in bridge in this process (two participants on a
// domain of their own): every surface's fault reaches the bridge side as sent, the bridge's
// acknowledgements are matched to the commands, a refusal is reported naming the surface and the
// reason, and answers to another run's commands (transient-local history) are not taken for the
// current run's.
#include <gtest/gtest.h>

#include <unistd.h>

#include "hgv/launcher/fault_commander.h"
#include "hgv/dds/fault_messages.h"

namespace hgv::launcher {
namespace fault_commander_test {

const std::string kQos = std::string(HGV_SOURCE_DIR) + "/config/qos/hgv_qos.xml";

int TestDomain() {
  return 1 + (getpid() * 11 + 3) % 200;
}

// What the bridge node does with fault commands, minus CAN: only its own run's, each answered.
class StandInBridge {
 public:
  StandInBridge(dds::DdsParticipant& p, dds::Wakeup* w, std::uint32_t run_id)
      : commands_(p, dds::kFaultCommandTopic, w), acks_(p, dds::kFaultAckTopic, w), run_(run_id) {}
  int Serve() {
    int served = 0;
    msg::FaultCommand c;
    while (commands_.Take(c)) {
      if (c.stamp().run_id() != run_) continue;
      msg::FaultAck a = dds::ApplyFaultCommand(c, injector_, "stand-in");
      dds::FillStamp(a.stamp(), 0, 0.0, run_, seq_);
      acks_.Write(a);
      ++served;
    }
    return served;
  }
  actuator::CommandFaultInjector injector_;

 private:
  dds::TopicReader<msg::FaultCommandPubSubType> commands_;
  dds::TopicWriter<msg::FaultAckPubSubType> acks_;
  std::uint32_t run_;
  std::uint64_t seq_ = 0;
};

// Sends `faults` for `run_id` and serves them until every surface is answered (or 10 s).
bool Exchange(FaultCommander& commander, StandInBridge& bridge, dds::Wakeup& wakeup,
              std::uint32_t run_id, const std::array<actuator::SurfaceFault, 3>& faults) {
  commander.Send(run_id, faults);
  return wakeup.WaitFor(std::chrono::seconds(10), [&] {
    bridge.Serve();
    commander.Poll();
    return commander.complete();
  });
}

TEST(FaultCommander, EverySurfaceAcknowledgedAsSentAndARefusalNamed) {
  dds::Wakeup wakeup;
  dds::DdsParticipant launcher(kQos, dds::kParticipantProfileShm, TestDomain(), "launcher");
  dds::DdsParticipant bridge_side(kQos, dds::kParticipantProfileShm, TestDomain(), "bridge");
  FaultCommander commander(launcher, &wakeup);
  StandInBridge bridge(bridge_side, &wakeup, 1);

  const auto paper = actuator::PaperFaults();
  ASSERT_TRUE(Exchange(commander, bridge, wakeup, 1, paper)) << commander.Missing();
  EXPECT_EQ(commander.Rejections(), "");
  EXPECT_EQ(commander.error(), "");
  const nlohmann::json s = commander.Summary();
  EXPECT_EQ(s["surfaces"]["rudder"]["applied"]["bias_rad"]["end"].get<double>(),
            paper[2].bias_rad.end_value);
  EXPECT_TRUE(s["surfaces"]["aileron"]["accepted"].get<bool>());
  // What reached the bridge side acts as configured: lambda_2(6.5 s) = 0.6 (eq. (42)).
  EXPECT_NEAR(bridge.injector_.Applied(6.5)[1].gain, 0.6, 1e-12);

  // Run 2 asks for a floating elevator: refused, and the reason reaches the launcher.
  auto floating = paper;
  floating[1] = actuator::SurfaceFault{};
  floating[1].mode = actuator::FaultMode::kFloating;
  StandInBridge second(bridge_side, &wakeup, 2);
  ASSERT_TRUE(Exchange(commander, second, wakeup, 2, floating)) << commander.Missing();
  const std::string refused = commander.Rejections();
  EXPECT_EQ(refused.rfind("elevator: mode floating", 0), 0u) << refused;
  EXPECT_EQ(refused.find("aileron"), std::string::npos) << refused;
  EXPECT_FALSE(commander.Summary()["surfaces"]["elevator"]["accepted"].get<bool>());
  // Run 1's bridge heard run 2's commands (transient-local) and left them alone.
  EXPECT_EQ(bridge.Serve(), 0);
}

TEST(FaultCommander, NoBridgeMeansNotCompleteAndSaysWhatIsMissing) {
  dds::Wakeup wakeup;
  dds::DdsParticipant launcher(kQos, dds::kParticipantProfileShm, TestDomain() + 1, "launcher");
  FaultCommander commander(launcher, &wakeup);
  commander.Send(1, actuator::PaperFaults());
  commander.Poll();
  EXPECT_FALSE(commander.complete());
  const std::string missing = commander.Missing();
  EXPECT_NE(missing.find("aileron (command 1)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no fault_ack writer (bridge) matched"), std::string::npos) << missing;
  EXPECT_FALSE(commander.Summary()["surfaces"]["rudder"]["acknowledged"].get<bool>());
}

}  // namespace fault_commander_test
}  // namespace hgv::launcher
