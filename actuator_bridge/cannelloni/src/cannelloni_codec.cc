#include "hgv/can/cannelloni_codec.h"

#include <cstdio>
#include <stdexcept>

namespace hgv::can::cannelloni {
namespace {

uint32_t GetBe32(const uint8_t* p) {
  return (static_cast<uint32_t>(p[0]) << 24) | (static_cast<uint32_t>(p[1]) << 16) |
         (static_cast<uint32_t>(p[2]) << 8) | static_cast<uint32_t>(p[3]);
}

void PutBe32(uint32_t v, uint8_t* p) {
  p[0] = static_cast<uint8_t>(v >> 24);
  p[1] = static_cast<uint8_t>(v >> 16);
  p[2] = static_cast<uint8_t>(v >> 8);
  p[3] = static_cast<uint8_t>(v);
}

DecodeStatus Fail(DecodeStatus s, DecodeError e, std::string detail) {
  s.error = e;
  s.detail = std::move(detail);
  return s;
}

}  // namespace

const char* DecodeErrorName(DecodeError e) {
  switch (e) {
    case DecodeError::kNone:
      return "none";
    case DecodeError::kShortHeader:
      return "short_header";
    case DecodeError::kWrongVersion:
      return "wrong_version";
    case DecodeError::kWrongOpCode:
      return "wrong_op_code";
    case DecodeError::kTruncatedFrameHeader:
      return "truncated_frame_header";
    case DecodeError::kLengthTooLong:
      return "length_too_long";
    case DecodeError::kReservedIdBits:
      return "reserved_id_bits";
    case DecodeError::kTruncatedData:
      return "truncated_data";
    case DecodeError::kTrailingBytes:
      return "trailing_bytes";
  }
  return "unknown";
}

DecodeStatus WalkDatagram(const uint8_t* bytes, size_t size, void (*visit)(const WireFrame&, void*),
                          void* context) {
  DecodeStatus s;
  if (size < kHeaderBytes) {
    return Fail(s, DecodeError::kShortHeader,
                std::to_string(size) + " bytes, the header alone is 5");
  }
  s.header.version = bytes[0];
  s.header.op_code = bytes[1];
  s.header.sequence = bytes[2];
  s.header.count = static_cast<uint16_t>((bytes[3] << 8) | bytes[4]);
  if (s.header.version != kVersion) {
    return Fail(s, DecodeError::kWrongVersion,
                "version " + std::to_string(s.header.version) + ", expected 2");
  }
  if (s.header.op_code != kOpData) {
    return Fail(s, DecodeError::kWrongOpCode,
                "op code " + std::to_string(s.header.op_code) + ", expected 0 (DATA)");
  }
  size_t off = kHeaderBytes;
  for (uint16_t i = 0; i < s.header.count; ++i) {
    const size_t frame_off = off;
    // Built only on failure: the good path allocates nothing.
    auto where = [&] {
      return "frame " + std::to_string(i) + " of " + std::to_string(s.header.count) + " at byte " +
             std::to_string(frame_off);
    };
    if (size - off < kFrameHeaderBytes) {
      return Fail(s, DecodeError::kTruncatedFrameHeader,
                  where() + ": " + std::to_string(size - off) + " bytes left, a frame header is 5");
    }
    WireFrame w;
    w.raw_id = GetBe32(bytes + off);
    w.canfd = (bytes[off + 4] & kCanFdLenFlag) != 0;
    w.len = static_cast<uint8_t>(bytes[off + 4] & ~kCanFdLenFlag);
    off += kFrameHeaderBytes;
    // A standard frame's identifier is 11 bits. Bits 11..28 set without the EFF flag are not an
    // identifier any bus carries: masking them off would make 0x40181 alias the servo at 0x181
    // (found by the cannelloni_datagram fuzz target).
    if ((w.raw_id & kEffFlag) == 0 && (w.raw_id & kEffMask & ~kSffMask) != 0) {
      char id[16];
      std::snprintf(id, sizeof id, "0x%X", static_cast<unsigned>(w.raw_id & kEffMask));
      return Fail(s, DecodeError::kReservedIdBits,
                  where() + ": standard (11-bit) frame with identifier bits " + id);
    }
    const uint8_t max_len = w.canfd ? kCanFdMaxLen : 8;
    if (w.len > max_len) {
      return Fail(s, DecodeError::kLengthTooLong,
                  where() + ": length " + std::to_string(w.len) + " > " + std::to_string(max_len) +
                      (w.canfd ? " (CAN FD)" : " (classical CAN)"));
    }
    if (w.canfd) {
      if (off >= size) {
        return Fail(s, DecodeError::kTruncatedData, where() + ": CAN FD flags byte missing");
      }
      ++off;  // CAN FD flags: not used by a classical bus
    }
    const size_t data_len = (w.raw_id & kRtrFlag) ? 0 : w.len;
    if (size - off < data_len) {
      return Fail(s, DecodeError::kTruncatedData,
                  where() + ": " + std::to_string(data_len) + " data bytes announced, " +
                      std::to_string(size - off) + " left");
    }
    w.data = bytes + off;
    off += data_len;
    if (visit) visit(w, context);
  }
  if (off != size) {
    return Fail(s, DecodeError::kTrailingBytes,
                std::to_string(size - off) + " bytes after the " + std::to_string(s.header.count) +
                    " frames the header announces");
  }
  return s;
}

size_t ReadValidatedFrame(const uint8_t* bytes, size_t offset, WireFrame* out) {
  out->raw_id = GetBe32(bytes + offset);
  out->canfd = (bytes[offset + 4] & kCanFdLenFlag) != 0;
  out->len = static_cast<uint8_t>(bytes[offset + 4] & ~kCanFdLenFlag);
  offset += kFrameHeaderBytes + (out->canfd ? 1 : 0);
  out->data = bytes + offset;
  return offset + ((out->raw_id & kRtrFlag) ? 0 : out->len);
}

CanFrame ToCanFrame(const WireFrame& w) {
  CanFrame f;
  f.extended = (w.raw_id & kEffFlag) != 0;
  f.rtr = (w.raw_id & kRtrFlag) != 0;
  f.id = w.raw_id & (f.extended ? kEffMask : kSffMask);
  f.dlc = w.len > 8 ? 8 : w.len;
  if (!f.rtr) {
    for (uint8_t i = 0; i < f.dlc; ++i) f.data[i] = w.data[i];
  }
  return f;
}

uint32_t RawId(const CanFrame& frame) {
  return frame.id | (frame.extended ? kEffFlag : 0) | (frame.rtr ? kRtrFlag : 0);
}

size_t EncodedSize(const CanFrame& frame) {
  return kFrameHeaderBytes + (frame.rtr ? 0 : frame.dlc);
}

size_t EncodeFrame(const CanFrame& frame, uint8_t* out) {
  if (frame.dlc > 8) {
    throw std::invalid_argument("cannelloni: frame " + FormatFrame(frame) + " has dlc " +
                                std::to_string(frame.dlc) + " > 8");
  }
  if (frame.id > (frame.extended ? kEffMask : kSffMask)) {
    throw std::invalid_argument("cannelloni: identifier of frame " + FormatFrame(frame) +
                                " does not fit " + (frame.extended ? "29" : "11") + " bits");
  }
  PutBe32(RawId(frame), out);
  out[4] = frame.dlc;
  size_t n = kFrameHeaderBytes;
  if (!frame.rtr) {
    for (uint8_t i = 0; i < frame.dlc; ++i) out[n++] = frame.data[i];
  }
  return n;
}

void EncodeHeader(uint8_t sequence, uint16_t count, uint8_t* out) {
  out[0] = kVersion;
  out[1] = kOpData;
  out[2] = sequence;
  out[3] = static_cast<uint8_t>(count >> 8);
  out[4] = static_cast<uint8_t>(count);
}

}  // namespace hgv::can::cannelloni
