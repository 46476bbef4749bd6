// Faults on the wire and the bridge's answer to a fault command, without any DDS traffic: the
// FaultSpec carries a SurfaceFault losslessly, and ApplyFaultCommand accepts what the command path
// can inject (acknowledging the fault now in place) and refuses the rest naming why, leaving the
// surface as it was.
#include <gtest/gtest.h>

#include <limits>

#include "hgv/dds/fault_messages.h"

namespace hgv::dds {
namespace fault_messages_test {

msg::FaultCommand Command(std::uint32_t id, int surface, const actuator::SurfaceFault& f) {
  msg::FaultCommand c;
  c.command_id(id);
  c.surface(static_cast<std::uint8_t>(surface));
  c.fault(ToMessage(f));
  return c;
}

TEST(FaultMessages, SpecCarriesEveryFieldOfTheFault) {
  actuator::SurfaceFault f = actuator::PaperFaults()[2];
  f.t_start_s = 1.25;
  f.stuck_at_given_position = true;
  f.stuck_position_rad = -0.0123;
  f.floating_time_constant_s = 0.75;
  const actuator::SurfaceFault back = FromMessage(ToMessage(f));
  EXPECT_EQ(back.mode, f.mode);
  for (auto [a, b] : {std::pair{back.gain, f.gain}, std::pair{back.bias_rad, f.bias_rad}}) {
    EXPECT_EQ(a.before, b.before);
    EXPECT_EQ(a.start_value, b.start_value);
    EXPECT_EQ(a.end_value, b.end_value);
    EXPECT_EQ(a.t_start_s, b.t_start_s);
    EXPECT_EQ(a.t_end_s, b.t_end_s);
  }
  EXPECT_EQ(back.t_start_s, 1.25);
  EXPECT_TRUE(back.stuck_at_given_position);
  EXPECT_EQ(back.stuck_position_rad, -0.0123);
  EXPECT_EQ(back.floating_time_constant_s, 0.75);
}

TEST(FaultMessages, AcceptedCommandIsAppliedAndAcknowledgedAsApplied) {
  actuator::CommandFaultInjector injector;
  const actuator::SurfaceFault paper = actuator::PaperFaults()[0];
  const msg::FaultAck ack = ApplyFaultCommand(Command(7, 0, paper), injector, "bridge");
  EXPECT_TRUE(ack.accepted()) << ack.reason();
  EXPECT_EQ(ack.command_id(), 7u);
  EXPECT_EQ(ack.surface(), 0);
  EXPECT_EQ(ack.injector(), "bridge");
  EXPECT_EQ(ack.applied().mode(), 1);
  EXPECT_EQ(ack.applied().gain().end_value(), 0.4);  // eq. (41): lambda_1 ends at 0.4
  // And it acts: u_F = 0.4 u + 9 deg after 9 s.
  const double u = 0.01;
  EXPECT_NEAR(injector.Apply({u, 0, 0}, 10.0, {0, 0, 0})[0],
              0.4 * u + 9.0 * 3.14159265358979323846 / 180.0, 1e-15);
}

TEST(FaultMessages, RefusalsNameTheReasonAndChangeNothing) {
  actuator::CommandFaultInjector injector;
  ASSERT_TRUE(
      ApplyFaultCommand(Command(1, 1, actuator::PaperFaults()[1]), injector, "b").accepted());

  actuator::SurfaceFault floating;
  floating.mode = actuator::FaultMode::kFloating;
  msg::FaultAck ack = ApplyFaultCommand(Command(2, 1, floating), injector, "b");
  EXPECT_FALSE(ack.accepted());
  EXPECT_NE(ack.reason().to_string().find("floating"), std::string::npos) << ack.reason();
  EXPECT_EQ(ack.applied().mode(), 1) << "the ack must say the old fault still acts";

  msg::FaultCommand bad_mode = Command(3, 1, actuator::SurfaceFault{});
  bad_mode.fault().mode(9);
  ack = ApplyFaultCommand(bad_mode, injector, "b");
  EXPECT_FALSE(ack.accepted());
  EXPECT_NE(ack.reason().to_string().find("fault.mode 9"), std::string::npos) << ack.reason();

  ack = ApplyFaultCommand(Command(4, 5, actuator::SurfaceFault{}), injector, "b");
  EXPECT_FALSE(ack.accepted());
  EXPECT_NE(ack.reason().to_string().find("surface 5"), std::string::npos) << ack.reason();

  EXPECT_NEAR(injector.Applied(6.5)[1].gain, 0.6, 1e-12);  // the paper's elevator fault, intact
}

// Found by the dds_samples fuzz target (corpus/dds_samples/regression_fault_gain_1e300): the
// command-path injector accepted any finite gain, and lambda 1e300 with rho near the largest double
// turned a 0.1 rad command into inf. From the wire, the scenario's bounds hold.
TEST(FaultMessages, AFaultThatWouldMakeTheCommandNonFiniteIsRefused) {
  actuator::CommandFaultInjector injector;
  actuator::SurfaceFault huge = actuator::PaperFaults()[0];
  huge.gain = {1e300, 1e300, 1e300, 0.0, 1.0};
  msg::FaultAck ack = ApplyFaultCommand(Command(1, 0, huge), injector, "b");
  EXPECT_FALSE(ack.accepted());
  EXPECT_NE(ack.reason().to_string().find("(0, 1]"), std::string::npos) << ack.reason();
  actuator::SurfaceFault biased = actuator::PaperFaults()[0];
  const double max = std::numeric_limits<double>::max();
  biased.bias_rad = {0.0, max, max, 0.0, 1.0};
  ack = ApplyFaultCommand(Command(2, 0, biased), injector, "b");
  EXPECT_FALSE(ack.accepted());
  EXPECT_NE(ack.reason().to_string().find("pi rad"), std::string::npos) << ack.reason();
  EXPECT_EQ(injector.Apply({0.1, 0, 0}, 5.43, {0, 0, 0})[0], 0.1) << "nothing was applied";
}

}  // namespace fault_messages_test
}  // namespace hgv::dds
