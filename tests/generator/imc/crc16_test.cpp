#include "generator/imc/crc16.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace auvplan::imc {
namespace {

std::vector<std::uint8_t> bytes_of(std::string_view text) {
  return {text.begin(), text.end()};
}

TEST_CASE("CRC-16-IBM: the catalogue's check value and hand-computed vectors") {
  // CRC-16/ARC (poly 0x8005 reflected, init 0, no final XOR): the check value of "123456789" is 0xBB3D.
  CHECK(crc16(bytes_of("123456789")) == 0xBB3D);
  CHECK(crc16(bytes_of("")) == 0x0000);
  CHECK(crc16(bytes_of("A")) == 0x30C0);
  // A Heartbeat header with timestamp 0 and null addresses, computed bit by bit outside the project.
  const std::array<std::uint8_t, 20> header{0x54, 0xFE, 0x96, 0x00, 0x00, 0x00, 0,    0,    0,    0,
                                            0,    0,    0,    0,    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
  CHECK(crc16(header) == 0x0FE8);
}

TEST_CASE("CRC-16 continues over pieces: crc(a + b) == crc(b, crc(a))") {
  const auto all = bytes_of("123456789");
  const std::span<const std::uint8_t> s(all);
  CHECK(crc16(s.subspan(4), crc16(s.first(4))) == 0xBB3D);
}

}  // namespace
}  // namespace auvplan::imc
