#pragma once
// A second CRC-8 implementation for the CAN tests: bit by bit, MSB first, straight from the
// polynomial (init 0xFF, final XOR 0xFF, as SAE J1850 and the AUTOSAR CRC-8H2F use), with no
// table, so that it shares nothing with the table-driven code under test.

#include <cstdint>
#include <vector>

namespace hgv::test {

inline std::uint8_t BitwiseCrc(std::uint8_t poly, const std::vector<std::uint8_t>& data) {
  std::uint8_t crc = 0xFF;
  for (std::uint8_t byte : data) {
    for (int bit = 7; bit >= 0; --bit) {
      const bool in = ((byte >> bit) & 1) != ((crc >> 7) & 1);
      crc = static_cast<std::uint8_t>(crc << 1);
      if (in) crc ^= poly;
    }
  }
  return static_cast<std::uint8_t>(crc ^ 0xFF);
}

}  // namespace hgv::test
