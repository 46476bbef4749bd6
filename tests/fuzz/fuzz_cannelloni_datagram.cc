// libFuzzer target: any UDP payload on the cannelloni port. The decoder must accept or reject it
// without reading past it, and what it accepts must re-encode to the same bytes (the format has
// one encoding per frame list), so a parser that "accepts" garbage is a finding too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hgv/can/cannelloni_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hgv::can;
  using namespace hgv::can::cannelloni;
  std::vector<CanFrame> frames;
  bool any_fd_or_error = false;
  const DecodeStatus status = DecodeDatagram(data, size, [&](const WireFrame& w) {
    if (w.canfd || (w.raw_id & kErrFlag) != 0) {
      any_fd_or_error = true;  // not re-encodable as a classical frame: checked as decoded only
      return;
    }
    if (w.len > 8) std::abort();  // accepted a classical frame longer than 8 bytes
    frames.push_back(ToCanFrame(w));
  });
  if (!status.ok() || any_fd_or_error) return 0;
  std::vector<uint8_t> out(5);
  EncodeHeader(status.header.sequence, static_cast<uint16_t>(frames.size()), out.data());
  for (const CanFrame& f : frames) {
    const std::size_t at = out.size();
    out.resize(at + EncodedSize(f));
    EncodeFrame(f, out.data() + at);
  }
  if (out.size() != size || std::memcmp(out.data(), data, size) != 0) std::abort();
  return 0;
}
