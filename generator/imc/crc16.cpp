#include "generator/imc/crc16.hpp"

#include <array>

namespace auvplan::imc {
namespace {

constexpr std::array<std::uint16_t, 256> make_table() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    std::uint16_t c = static_cast<std::uint16_t>(byte);
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? static_cast<std::uint16_t>((c >> 1) ^ 0xA001u) : (c >> 1);
    table[byte] = c;
  }
  return table;
}

constexpr std::array<std::uint16_t, 256> kTable = make_table();

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc) {
  for (const std::uint8_t b : bytes) crc = static_cast<std::uint16_t>((crc >> 8) ^ kTable[(crc ^ b) & 0xFFu]);
  return crc;
}

}  // namespace auvplan::imc
