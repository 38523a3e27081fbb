#include "planner/varint.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <limits>

using auvplan::planner::get_varint;
using auvplan::planner::put_varint;

TEST_CASE("varints take one byte per 7 bits and read back as written") {
  const std::array<std::uint32_t, 7> values{0, 1, 127, 128, 16383, 16384, std::numeric_limits<std::uint32_t>::max()};
  const std::array<std::ptrdiff_t, 7> bytes{1, 1, 1, 2, 2, 3, 5};
  for (std::size_t i = 0; i < values.size(); ++i) {
    CAPTURE(values[i]);
    std::array<std::uint8_t, 8> buffer{};
    const std::uint8_t* end = put_varint(buffer.data(), values[i]);
    CHECK(end - buffer.data() == bytes[i]);
    std::uint32_t read = 12345;
    CHECK(get_varint(buffer.data(), read) == end);
    CHECK(read == values[i]);
  }
}

TEST_CASE("a 64-bit varint into chars gives the LEB128 bytes, least significant group first") {
  std::array<char, 10> buffer{};
  const char* end = put_varint(buffer.data(), std::uint64_t{300});  // 300 = 0b10'0101100
  REQUIRE(end - buffer.data() == 2);
  CHECK(static_cast<unsigned char>(buffer[0]) == 0xac);
  CHECK(static_cast<unsigned char>(buffer[1]) == 0x02);
  CHECK(put_varint(buffer.data(), std::numeric_limits<std::uint64_t>::max()) - buffer.data() == 10);
}
