// The cannelloni v2 wire format, bytes worked out by hand from doc/udp_format.md and
// <linux/can.h> (CAN_EFF_FLAG 0x80000000, CAN_RTR_FLAG 0x40000000, CAN_ERR_FLAG 0x20000000).

#include "hgv/can/cannelloni_codec.h"

#include <gtest/gtest.h>
#include <linux/can.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace hgv::can::cannelloni {
namespace cannelloni_codec_test {

std::vector<uint8_t> Datagram(uint8_t seq, const std::vector<CanFrame>& frames) {
  std::vector<uint8_t> out(kHeaderBytes + frames.size() * kMaxFrameBytes);
  EncodeHeader(seq, static_cast<uint16_t>(frames.size()), out.data());
  size_t n = kHeaderBytes;
  for (const CanFrame& f : frames) n += EncodeFrame(f, out.data() + n);
  out.resize(n);
  return out;
}

std::vector<WireFrame> Decode(const std::vector<uint8_t>& d, DecodeStatus* status) {
  std::vector<WireFrame> frames;
  *status = DecodeDatagram(d.data(), d.size(), [&](const WireFrame& w) { frames.push_back(w); });
  return frames;
}

CanFrame Frame(uint32_t id, bool ext, bool rtr, std::vector<uint8_t> data, uint8_t dlc = 0xFF) {
  CanFrame f;
  f.id = id;
  f.extended = ext;
  f.rtr = rtr;
  f.dlc = dlc == 0xFF ? static_cast<uint8_t>(data.size()) : dlc;
  for (size_t i = 0; i < data.size(); ++i) f.data[i] = data[i];
  return f;
}

TEST(CannelloniCodec, FlagConstantsAreLinuxOnes) {
  EXPECT_EQ(kEffFlag, static_cast<uint32_t>(CAN_EFF_FLAG));
  EXPECT_EQ(kRtrFlag, static_cast<uint32_t>(CAN_RTR_FLAG));
  EXPECT_EQ(kErrFlag, static_cast<uint32_t>(CAN_ERR_FLAG));
  EXPECT_EQ(kEffMask, static_cast<uint32_t>(CAN_EFF_MASK));
}

TEST(CannelloniCodec, StandardFrameEncodesToTheExactBytes) {
  const std::vector<uint8_t> d = Datagram(7, {Frame(0x123, false, false, {0xDE, 0xAD, 0xBE})});
  const std::vector<uint8_t> expected = {0x02, 0x00, 0x07, 0x00, 0x01,  // v2, DATA, seq 7, 1
                                         0x00, 0x00, 0x01, 0x23, 0x03,  // id 0x123, len 3
                                         0xDE, 0xAD, 0xBE};
  EXPECT_EQ(d, expected);
}

TEST(CannelloniCodec, ExtendedAndRemoteFramesCarryTheirFlagBits) {
  const std::vector<uint8_t> d = Datagram(
      0xFF,
      {Frame(0x12345678, true, false, {1, 2, 3, 4, 5, 6, 7, 8}), Frame(0x7FF, false, true, {}, 4)});
  const std::vector<uint8_t> expected = {
      0x02, 0x00, 0xFF, 0x00, 0x02, 0x92, 0x34, 0x56, 0x78,
      0x08, 1,    2,    3,    4,    5,    6,    7,    8,  // 0x80000000 | 0x12345678
      0x40, 0x00, 0x07, 0xFF, 0x04};                      // RTR, dlc 4, no data section
  EXPECT_EQ(d, expected);
}

TEST(CannelloniCodec, CountIsBigEndian) {
  std::vector<CanFrame> frames(300, Frame(0x1, false, false, {}));
  const std::vector<uint8_t> d = Datagram(0, frames);
  EXPECT_EQ(d[3], 0x01);  // 300 = 0x012C
  EXPECT_EQ(d[4], 0x2C);
  EXPECT_EQ(d.size(), 5u + 300u * 5u);
}

TEST(CannelloniCodec, HandBuiltDatagramDecodes) {
  const std::vector<uint8_t> d = {0x02, 0x00, 0x2A, 0x00, 0x03, 0x00,
                                  0x00, 0x00, 0x10, 0x02, 0xAA, 0xBB,  // 0x010, 2 bytes
                                  0x9F, 0xFF, 0xFF, 0xFF, 0x01, 0x5A,  // ext 0x1FFFFFFF, 1 byte
                                  0x40, 0x00, 0x01, 0x00, 0x08};       // rtr 0x100, dlc 8
  DecodeStatus st;
  const std::vector<WireFrame> w = Decode(d, &st);
  ASSERT_TRUE(st.ok()) << st.detail;
  EXPECT_EQ(st.header.sequence, 0x2A);
  ASSERT_EQ(w.size(), 3u);
  const CanFrame a = ToCanFrame(w[0]);
  EXPECT_EQ(a.id, 0x010u);
  EXPECT_FALSE(a.extended);
  EXPECT_EQ(a.dlc, 2);
  EXPECT_EQ(a.data[0], 0xAA);
  EXPECT_EQ(a.data[1], 0xBB);
  const CanFrame b = ToCanFrame(w[1]);
  EXPECT_EQ(b.id, 0x1FFFFFFFu);
  EXPECT_TRUE(b.extended);
  EXPECT_EQ(b.data[0], 0x5A);
  const CanFrame c = ToCanFrame(w[2]);
  EXPECT_EQ(c.id, 0x100u);
  EXPECT_TRUE(c.rtr);
  EXPECT_EQ(c.dlc, 8);
}

TEST(CannelloniCodec, EmptyDatagramIsValid) {
  DecodeStatus st;
  EXPECT_TRUE(Decode({0x02, 0x00, 0x00, 0x00, 0x00}, &st).empty());
  EXPECT_TRUE(st.ok());
}

TEST(CannelloniCodec, CanFdFrameIsParsedOverWithItsFlagsByte) {
  std::vector<uint8_t> d = {0x02, 0x00, 0x00, 0x00,      0x02, 0x00,
                            0x00, 0x01, 0x00, 0x80 | 12, 0x01};  // FD, len 12, flags
  for (int i = 0; i < 12; ++i) d.push_back(static_cast<uint8_t>(i));
  d.insert(d.end(), {0x00, 0x00, 0x02, 0x00, 0x01, 0x77});
  DecodeStatus st;
  const std::vector<WireFrame> w = Decode(d, &st);
  ASSERT_TRUE(st.ok()) << st.detail;
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(w[0].canfd);
  EXPECT_EQ(w[0].len, 12);
  EXPECT_FALSE(w[1].canfd);
  EXPECT_EQ(ToCanFrame(w[1]).data[0], 0x77);
}

struct Malformed {
  const char* what;
  std::vector<uint8_t> bytes;
  DecodeError error;
};

TEST(CannelloniCodec, MalformedDatagramsYieldNoFramesAndTheirReason) {
  const std::vector<Malformed> cases = {
      {"empty", {}, DecodeError::kShortHeader},
      {"4-byte header", {0x02, 0x00, 0x00, 0x00}, DecodeError::kShortHeader},
      {"version 1", {0x01, 0x00, 0x00, 0x00, 0x00}, DecodeError::kWrongVersion},
      {"version 3", {0x03, 0x00, 0x00, 0x00, 0x00}, DecodeError::kWrongVersion},
      {"ACK op code", {0x02, 0x01, 0x00, 0x00, 0x00}, DecodeError::kWrongOpCode},
      {"count 2, one frame",
       {0x02, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x01, 0x23, 0x01, 0x55},
       DecodeError::kTruncatedFrameHeader},
      {"frame header cut",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01},
       DecodeError::kTruncatedFrameHeader},
      {"len 9",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x09, 1, 2, 3, 4, 5, 6, 7, 8, 9},
       DecodeError::kLengthTooLong},
      {"len 0x7F",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x7F},
       DecodeError::kLengthTooLong},
      {"FD len 65",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x80 | 65, 0x00},
       DecodeError::kLengthTooLong},
      {"FD flags missing",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x80 | 1},
       DecodeError::kTruncatedData},
      {"len 8, 3 bytes",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x08, 1, 2, 3},
       DecodeError::kTruncatedData},
      {"good frame then truncated one",
       {0x02, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x01, 0x23, 0x01, 0x55, 0x00, 0x00, 0x01, 0x24,
        0x04, 0x01},
       DecodeError::kTruncatedData},
      {"trailing bytes",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x00, 0xEE},
       DecodeError::kTrailingBytes},
      // The fuzz target's first finding (tests/fuzz/corpus/cannelloni_datagram/
      // sff_id_bit_18): 0x00040181 without the EFF flag was masked to 0x181 and delivered as a
      // frame of 0x181; 0x00040210 would have passed as the aileron servo's feedback (0x210).
      {"standard frame with bit 18 of the identifier",
       {0x02, 0x00, 0x07, 0x00, 0x01, 0x00, 0x04, 0x02, 0x10, 0x02, 0x10, 0x20},
       DecodeError::kReservedIdBits},
      {"standard frame with bit 11",
       {0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x08, 0x00, 0x00},
       DecodeError::kReservedIdBits},
  };
  for (const Malformed& c : cases) {
    DecodeStatus st;
    const std::vector<WireFrame> w = Decode(c.bytes, &st);
    EXPECT_EQ(st.error, c.error) << c.what << ": " << DecodeErrorName(st.error) << " " << st.detail;
    EXPECT_TRUE(w.empty()) << c.what;
    EXPECT_FALSE(st.detail.empty()) << c.what;
  }
}

TEST(CannelloniCodec, TruncationReasonSaysWhere) {
  DecodeStatus st;
  Decode({0x02, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x01, 0x23, 0x01, 0x55, 0x00, 0x00, 0x01, 0x24,
          0x04, 0x01},
         &st);
  EXPECT_NE(st.detail.find("frame 1 of 2 at byte 11"), std::string::npos) << st.detail;
  EXPECT_NE(st.detail.find("4 data bytes announced, 1 left"), std::string::npos) << st.detail;
}

TEST(CannelloniCodec, RandomMutationsNeverReadOutOfBounds) {
  // Run under ASan to make the claim strong; here every result must at least be consistent:
  // either a reason, or frames whose data lies inside the datagram.
  std::mt19937 rng(99);
  const std::vector<uint8_t> good = Datagram(
      1, {Frame(0x123, false, false, {1, 2, 3}),
          Frame(0x1234, true, false, {9, 9, 9, 9, 9, 9, 9, 9}), Frame(0x55, false, true, {}, 2)});
  int accepted = 0;
  for (int i = 0; i < 50000; ++i) {
    std::vector<uint8_t> d = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      switch (rng() % 3) {
        case 0:
          d[rng() % d.size()] = static_cast<uint8_t>(rng());
          break;
        case 1:
          d.resize(rng() % (d.size() + 1));
          break;
        default:
          d.push_back(static_cast<uint8_t>(rng()));
          break;
      }
      if (d.empty()) break;
    }
    DecodeStatus st;
    const std::vector<WireFrame> w = Decode(d, &st);
    if (st.ok()) {
      ++accepted;
      EXPECT_EQ(w.size(), st.header.count);
      for (const WireFrame& f : w) {
        const size_t bytes = (f.raw_id & kRtrFlag) ? 0 : f.len;
        EXPECT_GE(f.data, d.data());
        EXPECT_LE(f.data + bytes, d.data() + d.size());
      }
    } else {
      EXPECT_TRUE(w.empty());
    }
  }
  EXPECT_GT(accepted, 0);  // some mutations (data bytes) keep the datagram valid
}

TEST(CannelloniCodec, EncodeRejectsFramesThatCannotExist) {
  uint8_t buf[32];
  EXPECT_THROW(EncodeFrame(Frame(0x123, false, false, {}, 9), buf), std::invalid_argument);
  EXPECT_THROW(EncodeFrame(Frame(0x800, false, false, {}), buf), std::invalid_argument);
  EXPECT_THROW(EncodeFrame(Frame(0x20000000, true, false, {}), buf), std::invalid_argument);
  EXPECT_EQ(EncodeFrame(Frame(0x1FFFFFFF, true, false, {}), buf), 5u);
}

}  // namespace cannelloni_codec_test
}  // namespace hgv::can::cannelloni
