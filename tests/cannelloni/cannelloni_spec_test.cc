// The one-string form of a cannelloni endpoint pair used in bus configs.

#include "hgv/can/cannelloni_spec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace hgv::can {
namespace cannelloni_spec_test {

std::string ErrorOf(const std::string& spec) {
  try {
    ParseCannelloniSpec(spec);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CannelloniSpec, ParsesEveryKey) {
  const CannelloniOptions o =
      ParseCannelloniSpec("remote=192.168.1.20:20001,local=0.0.0.0:20000,batch=4,any_source=1");
  EXPECT_EQ(o.local_address, "0.0.0.0");
  EXPECT_EQ(o.local_port, 20000);
  EXPECT_EQ(o.remote_address, "192.168.1.20");
  EXPECT_EQ(o.remote_port, 20001);
  EXPECT_EQ(o.max_frames_per_datagram, 4u);
  EXPECT_TRUE(o.accept_any_source);
  EXPECT_EQ(ParseCannelloniSpec(FormatCannelloniSpec(o)).remote_address, "192.168.1.20");
  EXPECT_EQ(FormatCannelloniSpec(o),
            "local=0.0.0.0:20000,remote=192.168.1.20:20001,batch=4,any_source=1");
}

TEST(CannelloniSpec, DefaultsWithoutOptionalKeys) {
  const CannelloniOptions o = ParseCannelloniSpec("local=127.0.0.1:1,remote=127.0.0.1:2");
  EXPECT_EQ(o.max_frames_per_datagram, 1u);
  EXPECT_FALSE(o.accept_any_source);
}

TEST(CannelloniSpec, BadSpecsNameTheirFault) {
  EXPECT_NE(ErrorOf("").find("is not key=value"), std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1:1").find("remote=IP:PORT missing"), std::string::npos);
  EXPECT_NE(ErrorOf("remote=127.0.0.1:1").find("local=IP:PORT missing"), std::string::npos);
  EXPECT_NE(ErrorOf("local=host:1,remote=127.0.0.1:2").find("'host' is not numeric IPv4"),
            std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1,remote=127.0.0.1:2").find("has no :PORT"), std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1:70000,remote=127.0.0.1:2").find("local port '70000'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1:1,remote=127.0.0.1:0").find("remote port must not be 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1:1,remote=127.0.0.1:2,batch=0").find("batch must be >= 1"),
            std::string::npos);
  EXPECT_NE(ErrorOf("local=127.0.0.1:1,remote=127.0.0.1:2,speed=9").find("unknown key 'speed'"),
            std::string::npos);
  const std::string e = ErrorOf("local=127.0.0.1:1,remote=127.0.0.1:-2");
  EXPECT_NE(e.find("cannelloni spec 'local=127.0.0.1:1,remote=127.0.0.1:-2'"), std::string::npos)
      << e;
}

}  // namespace cannelloni_spec_test
}  // namespace hgv::can
