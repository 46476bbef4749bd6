// The launcher's --link argument to the emulator, both ways, and its errors.
#include "hgv/link/link_spec.h"

#include <gtest/gtest.h>

namespace hgv::link {
namespace link_spec_test {

TEST(LinkSpec, RoundTripsAndNamesTheBadField) {
  const LinkSpec s = ParseLinkSpec("sim,1234,hgvh0,0.0002,2.5");
  EXPECT_EQ(s.host, "sim");
  EXPECT_EQ(s.holder, 1234);
  EXPECT_EQ(s.hub_tap, "hgvh0");
  EXPECT_DOUBLE_EQ(s.delay_s, 0.0002);
  EXPECT_DOUBLE_EQ(s.loss_pct, 2.5);
  const LinkSpec back = ParseLinkSpec(FormatLinkSpec(s));
  EXPECT_EQ(back.delay_s, s.delay_s);
  EXPECT_EQ(back.holder, s.holder);
  try {
    ParseLinkSpec("sim,1234,hgvh0,fast,0");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("DELAY_S"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseLinkSpec("sim,1234,hgvh0,0.1"), std::invalid_argument);
  EXPECT_THROW(ParseLinkSpec("sim,1234,hgvh0,0.1,101"), std::invalid_argument);
  EXPECT_THROW(ParseLinkSpec("sim,-3,hgvh0,0.1,0"), std::invalid_argument);
  EXPECT_NE(LinkSeed(1, 0), LinkSeed(1, 1));
  EXPECT_EQ(LinkSeed(5, 2), LinkSeed(5, 2));
}

}  // namespace link_spec_test
}  // namespace hgv::link
