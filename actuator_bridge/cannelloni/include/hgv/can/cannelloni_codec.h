#pragma once
// The cannelloni UDP wire format, version 2 (github.com/mguentner/cannelloni, doc/udp_format.md),
// everything big-endian:
//   header (5 bytes): u8 version = 2 | u8 op code (0 DATA, 1 ACK, 2 NACK) | u8 sequence number |
//                     u16 frame count
//   per frame:        u32 can_id as <linux/can.h> has it, with CAN_EFF_FLAG 0x80000000,
//                     CAN_RTR_FLAG 0x40000000, CAN_ERR_FLAG 0x20000000 |
//                     u8 len (bit 7 set: CAN FD, then a u8 flags byte follows) |
//                     len data bytes (none for an RTR frame, whose len is its DLC)
// Classical CAN only on this bench: a CAN FD frame is parsed over (so the rest of the datagram
// still decodes) and reported as dropped. Decoding never trusts the datagram: every length is
// checked before it is read, and a malformed datagram yields no frames and a reason.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>

#include "hgv/can/can_frame.h"

namespace hgv::can::cannelloni {

inline constexpr uint8_t kVersion = 2;
inline constexpr uint8_t kOpData = 0;
inline constexpr size_t kHeaderBytes = 5;
inline constexpr size_t kFrameHeaderBytes = 5;  // can_id + len
inline constexpr size_t kMaxFrameBytes = kFrameHeaderBytes + 8;
inline constexpr uint8_t kCanFdLenFlag = 0x80;
inline constexpr uint32_t kEffFlag = 0x80000000u;
inline constexpr uint32_t kRtrFlag = 0x40000000u;
inline constexpr uint32_t kErrFlag = 0x20000000u;
inline constexpr uint32_t kSffMask = 0x000007FFu;
inline constexpr uint32_t kEffMask = 0x1FFFFFFFu;
inline constexpr uint8_t kCanFdMaxLen = 64;
// cannelloni's own default payload limit (an Ethernet MTU minus IP and UDP headers).
inline constexpr size_t kDefaultMaxDatagramBytes = 1472;

enum class DecodeError {
  kNone,
  kShortHeader,           // fewer than 5 bytes
  kWrongVersion,          // version byte != 2
  kWrongOpCode,           // not DATA
  kTruncatedFrameHeader,  // count says more frames than the bytes hold
  kLengthTooLong,         // classical len > 8 or CAN FD len > 64
  kReservedIdBits,        // a standard (11-bit) frame with identifier bits above bit 10 set
  kTruncatedData,         // data runs past the end
  kTrailingBytes,         // bytes left after `count` frames
};
const char* DecodeErrorName(DecodeError e);

// One frame of a datagram as it came off the wire.
struct WireFrame {
  uint32_t raw_id = 0;  // with flag bits
  uint8_t len = 0;      // without the CAN FD bit
  bool canfd = false;
  const uint8_t* data = nullptr;  // len bytes (none for RTR), inside the datagram
};

struct DatagramHeader {
  uint8_t version = 0;
  uint8_t op_code = 0;
  uint8_t sequence = 0;
  uint16_t count = 0;
};

// Result of checking a whole datagram; `detail` says where (frame index, byte offset).
struct DecodeStatus {
  DecodeError error = DecodeError::kNone;
  DatagramHeader header;
  std::string detail;
  bool ok() const { return error == DecodeError::kNone; }
};

// Validates the whole datagram first, then calls on_frame(const WireFrame&) for each frame;
// on any error it calls nothing. Allocates only to describe an error.
template <typename OnFrame>
DecodeStatus DecodeDatagram(const uint8_t* bytes, size_t size, OnFrame&& on_frame);

// Walks the datagram; with `visit` == nullptr it only validates. Used by DecodeDatagram.
DecodeStatus WalkDatagram(const uint8_t* bytes, size_t size, void (*visit)(const WireFrame&, void*),
                          void* context);

// Reads the frame at `offset` of a datagram WalkDatagram has accepted; returns the next offset.
size_t ReadValidatedFrame(const uint8_t* bytes, size_t offset, WireFrame* out);

// The classical frame a wire frame stands for (flags moved into extended/rtr). Error frames
// (kErrFlag) are not data frames: the caller checks raw_id first.
CanFrame ToCanFrame(const WireFrame& w);
uint32_t RawId(const CanFrame& frame);  // id | EFF | RTR as on the wire

// Bytes EncodeFrame writes for this frame: 5 + dlc (5 for RTR).
size_t EncodedSize(const CanFrame& frame);
// Writes the frame at `out` (room for EncodedSize bytes). Throws std::invalid_argument for a
// dlc > 8 or an identifier wider than its format (11 / 29 bits), naming the frame.
size_t EncodeFrame(const CanFrame& frame, uint8_t* out);
void EncodeHeader(uint8_t sequence, uint16_t count, uint8_t* out);

template <typename OnFrame>
DecodeStatus DecodeDatagram(const uint8_t* bytes, size_t size, OnFrame&& on_frame) {
  DecodeStatus status = WalkDatagram(bytes, size, nullptr, nullptr);
  if (!status.ok()) return status;
  using Fn = std::remove_reference_t<OnFrame>;
  WalkDatagram(
      bytes, size, [](const WireFrame& w, void* ctx) { (*static_cast<Fn*>(ctx))(w); },
      const_cast<void*>(static_cast<const void*>(std::addressof(on_frame))));
  return status;
}

}  // namespace hgv::can::cannelloni
