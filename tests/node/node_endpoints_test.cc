// The start condition and the missing-endpoint report every participant gives, on stand-in
// endpoints (anything with matched() and error(), as TopicReader and TopicWriter have).
#include <gtest/gtest.h>

#include <string>

#include "hgv/node/node_endpoints.h"

namespace hgv::dds {
namespace node_endpoints_test {

struct FakeEndpoint {
  int matched_count = 0;
  std::string qos_error;
  int matched() const { return matched_count; }
  std::string error() const { return qos_error; }
};

TEST(NodeEndpoints, MatchedWhenEveryRequiredEndpointIsAndNamesTheMissingOnes) {
  FakeEndpoint measurement, command, fault_command;
  NodeEndpoints endpoints;
  endpoints.Require(measurement, "no writer of measurement (plant)");
  endpoints.Require(command, "no reader of surface_command (bridge)");
  endpoints.Watch(fault_command);  // never required

  EXPECT_FALSE(endpoints.Matched());
  EXPECT_EQ(endpoints.Missing(),
            "no writer of measurement (plant); no reader of surface_command (bridge); ");
  measurement.matched_count = 1;
  EXPECT_FALSE(endpoints.Matched());
  EXPECT_EQ(endpoints.Missing(), "no reader of surface_command (bridge); ");
  command.matched_count = 2;
  EXPECT_TRUE(endpoints.Matched());
  EXPECT_EQ(endpoints.Missing(), "");
}

TEST(NodeEndpoints, QosErrorsOfRequiredAndWatchedEndpointsInOrder) {
  FakeEndpoint a, b, watched;
  NodeEndpoints endpoints;
  endpoints.Require(a, "no a");
  endpoints.Require(b, "no b");
  endpoints.Watch(watched);
  EXPECT_EQ(endpoints.QosErrors(), "");
  watched.qos_error = "fault_command: incompatible reliability";
  a.qos_error = "measurement: incompatible durability";
  EXPECT_EQ(endpoints.QosErrors(),
            "measurement: incompatible durability; fault_command: incompatible reliability; ");
  EXPECT_TRUE(NodeEndpoints().Matched());  // nothing required: matched at once
}

}  // namespace node_endpoints_test
}  // namespace hgv::dds
