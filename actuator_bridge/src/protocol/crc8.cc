#include "hgv/can/crc8.h"

#include <array>

namespace hgv::can {
namespace {

constexpr std::array<uint8_t, 256> MakeTable(uint8_t poly) {
  std::array<uint8_t, 256> table{};
  for (int i = 0; i < 256; ++i) {
    uint8_t crc = static_cast<uint8_t>(i);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x80) ? static_cast<uint8_t>((crc << 1) ^ poly) : static_cast<uint8_t>(crc << 1);
    }
    table[i] = crc;
  }
  return table;
}

constexpr std::array<uint8_t, 256> kJ1850Table = MakeTable(0x1D);
constexpr std::array<uint8_t, 256> k8H2FTable = MakeTable(0x2F);

}  // namespace

Crc8::Crc8(Crc8Kind kind)
    : table_(kind == Crc8Kind::kSaeJ1850 ? kJ1850Table.data() : k8H2FTable.data()) {}

void Crc8::Update(const uint8_t* data, std::size_t size) {
  for (std::size_t i = 0; i < size; ++i) crc_ = table_[crc_ ^ data[i]];
}

uint8_t ComputeCrc8(Crc8Kind kind, const uint8_t* data, std::size_t size) {
  Crc8 crc(kind);
  crc.Update(data, size);
  return crc.Finish();
}

}  // namespace hgv::can
