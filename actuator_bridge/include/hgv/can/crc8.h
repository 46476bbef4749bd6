#pragma once
// CRC-8 variants of the AUTOSAR CRC library used by the E2E profiles on classical CAN.
// Both are MSB-first (not reflected), init 0xFF, final XOR 0xFF:
//   SAE J1850 (poly 0x1D): check value 0x4B for "123456789" (E2E Profile 11 style).
//   8H2F      (poly 0x2F): check value 0xDF for "123456789" (E2E Profile 22); Hamming distance 4
//             up to 119 data bits, so every 1..3-bit error in an 8-byte frame is detected.

#include <cstddef>
#include <cstdint>

namespace hgv::can {

enum class Crc8Kind { kSaeJ1850, k8H2F };

// Streaming form: Begin, Update over any number of chunks, Finish. One pass over the concatenation
// equals the AUTOSAR chained calls (IsFirstCall = TRUE, then FALSE).
class Crc8 {
 public:
  explicit Crc8(Crc8Kind kind);
  void Update(const uint8_t* data, std::size_t size);
  void Update(uint8_t byte) { Update(&byte, 1); }
  uint8_t Finish() const { return static_cast<uint8_t>(crc_ ^ 0xFF); }

 private:
  const uint8_t* table_;
  uint8_t crc_ = 0xFF;
};

uint8_t ComputeCrc8(Crc8Kind kind, const uint8_t* data, std::size_t size);

}  // namespace hgv::can
