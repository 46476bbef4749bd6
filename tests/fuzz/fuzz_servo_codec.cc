// libFuzzer target: any 8 data bytes on each servo message, through the E2E check and the codec
// the bridge and the emulator use, and any sequence of frames through one E2E checker. Decoding
// must never produce a non-finite value, and feedback the codec accepts must lie inside the
// configured feedback range (the bridge relies on it before the plant sees a position).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "hgv/can/can_mapping.h"
#include "hgv/can/e2e.h"
#include "hgv/can/servo_codec.h"

namespace {

void CheckFinite(double v) {
  if (!std::isfinite(v)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hgv::can;
  if (size < 9) return 0;
  static const CanMappingConfig mapping = DefaultCanMapping();
  const ServoChannelConfig& channel = mapping.servos[data[0] % kSurfaceCount];
  const uint8_t* payload = data + 1;
  const ServoCodec codec(channel);

  // A sequence of frames through one checker: counters, skips and repeats as the fuzzer likes.
  E2eChecker checker(mapping.e2e, channel.command, 8);
  for (std::size_t at = 1; at + 8 <= size; at += 8) checker.Check(data + at, 8);

  CommandMessage c;
  if (codec.DecodeCommand(payload, &c) == DecodeStatus::kOk) {
    CheckFinite(c.deflection_rad);
  }
  FeedbackMessage f;
  if (codec.DecodeFeedback(payload, &f) == DecodeStatus::kOk) {
    CheckFinite(f.position_rad);
    CheckFinite(f.rate_radps);
    const double deg = f.position_rad * 180.0 / 3.14159265358979323846;
    const double bit = channel.scaling.deflection_deg_per_bit;
    if (deg < channel.feedback_min_deg - bit || deg > channel.feedback_max_deg + bit) std::abort();
  }
  HeartbeatMessage h;
  if (codec.DecodeHeartbeat(payload, &h) == DecodeStatus::kOk) {
    CheckFinite(h.gain);
    CheckFinite(h.bias_rad);
  }
  FaultCommandMessage fc;
  if (codec.DecodeFaultCommand(payload, &fc) == DecodeStatus::kOk) {
    CheckFinite(fc.gain);
    CheckFinite(fc.bias_rad);
  }
  return 0;
}
