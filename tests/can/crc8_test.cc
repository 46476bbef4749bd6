// CRC-8 against the AUTOSAR CRC library's check values and a bitwise second implementation, and the
// error-detection claim of Profile 22 checked exhaustively on an 8-byte frame.

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "hgv/can/crc8.h"
#include "support/reference_crc.h"

namespace hgv::can {
namespace crc8_test {

using test::BitwiseCrc;

uint8_t Crc(Crc8Kind kind, const std::vector<uint8_t>& d) {
  return ComputeCrc8(kind, d.data(), d.size());
}

const std::vector<uint8_t> kCheck = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

TEST(Crc8, CheckValuesOfTheStandard) {
  EXPECT_EQ(Crc(Crc8Kind::kSaeJ1850, kCheck), 0x4B);
  EXPECT_EQ(Crc(Crc8Kind::k8H2F, kCheck), 0xDF);
}

// Test vectors of the AUTOSAR CRC library specification (SWS CRC Library, 8-bit tables).
TEST(Crc8, AutosarLibraryVectors) {
  struct V {
    std::vector<uint8_t> data;
    uint8_t j1850;
    uint8_t h2f;
  };
  const std::vector<V> vectors = {
      {{0x00, 0x00, 0x00, 0x00}, 0x59, 0x12},
      {{0xF2, 0x01, 0x83}, 0x37, 0xC2},
      {{0x0F, 0xAA, 0x00, 0x55}, 0x79, 0xC6},
      {{0x00, 0xFF, 0x55, 0x11}, 0xB8, 0x77},
      {{0x33, 0x22, 0x55, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE, 0xFF}, 0xCB, 0x11},
      {{0x92, 0x6B, 0x55}, 0x8C, 0x33},
      {{0xFF, 0xFF, 0xFF, 0xFF}, 0x74, 0x6C},
  };
  for (const V& v : vectors) {
    EXPECT_EQ(Crc(Crc8Kind::kSaeJ1850, v.data), v.j1850);
    EXPECT_EQ(Crc(Crc8Kind::k8H2F, v.data), v.h2f);
  }
}

TEST(Crc8, TableMatchesBitwiseOnRandomData) {
  std::mt19937 rng(7);
  for (int n = 0; n < 500; ++n) {
    std::vector<uint8_t> d(rng() % 16);
    for (auto& b : d) b = static_cast<uint8_t>(rng());
    EXPECT_EQ(Crc(Crc8Kind::kSaeJ1850, d), BitwiseCrc(0x1D, d));
    EXPECT_EQ(Crc(Crc8Kind::k8H2F, d), BitwiseCrc(0x2F, d));
  }
}

TEST(Crc8, StreamingEqualsOnePass) {
  Crc8 crc(Crc8Kind::k8H2F);
  crc.Update(kCheck.data(), 4);
  crc.Update(kCheck.data() + 4, 5);
  EXPECT_EQ(crc.Finish(), 0xDF);
}

// Count the 1..max_bits error patterns in a 64-bit frame (7 data bytes + CRC) that leave it valid.
int UndetectedPatterns(Crc8Kind kind, int max_bits) {
  std::vector<uint8_t> frame = {0x5A, 0x13, 0xC4, 0x00, 0x7F, 0x81, 0x2E, 0};
  frame[7] = ComputeCrc8(kind, frame.data(), 7);
  auto valid = [&](const std::vector<uint8_t>& f) {
    return ComputeCrc8(kind, f.data(), 7) == f[7];
  };
  int undetected = 0;
  auto flip = [](std::vector<uint8_t>& f, int bit) {
    f[bit / 8] ^= static_cast<uint8_t>(1 << (bit % 8));
  };
  for (int a = 0; a < 64; ++a) {
    std::vector<uint8_t> f = frame;
    flip(f, a);
    if (valid(f)) ++undetected;
    if (max_bits < 2) continue;
    for (int b = a + 1; b < 64; ++b) {
      flip(f, b);
      if (valid(f)) ++undetected;
      if (max_bits >= 3) {
        for (int c = b + 1; c < 64; ++c) {
          flip(f, c);
          if (valid(f)) ++undetected;
          flip(f, c);
        }
      }
      flip(f, b);
    }
  }
  return undetected;
}

TEST(Crc8, Profile22DetectsEveryOneToThreeBitErrorInAnEightByteFrame) {
  EXPECT_EQ(UndetectedPatterns(Crc8Kind::k8H2F, 3), 0);
}

TEST(Crc8, J1850DetectsEveryOneAndTwoBitErrorInAnEightByteFrame) {
  EXPECT_EQ(UndetectedPatterns(Crc8Kind::kSaeJ1850, 2), 0);
}

}  // namespace crc8_test
}  // namespace hgv::can
