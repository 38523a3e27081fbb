#include "generator/imc/wire.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "generator/imc/error.hpp"

namespace auvplan::imc {
namespace {

TEST_CASE("little-endian integers and IEEE 754 floats, byte by byte") {
  ByteWriter w;
  w.u8(0xAB);
  w.u16(0xFE54);
  w.i32(-2);
  w.f32(1.0f);  // 0x3F800000
  w.f64(-2.5);  // 0xC004000000000000
  const std::vector<std::uint8_t> expected{0xAB, 0x54, 0xFE, 0xFE, 0xFF, 0xFF, 0xFF, 0x00, 0x00, 0x80,
                                           0x3F, 0,    0,    0,    0,    0,    0,    0x04, 0xC0};
  CHECK(w.bytes() == expected);
  ByteReader r(w.bytes());
  CHECK(r.u8() == 0xAB);
  CHECK(r.u16() == 0xFE54);
  CHECK(r.i32() == -2);
  CHECK(r.f32() == 1.0f);
  CHECK(r.f64() == -2.5);
  CHECK(r.remaining() == 0);
}

TEST_CASE("plaintext and rawdata: a uint16_t length, then the bytes") {
  ByteWriter w;
  w.plaintext("lauv");
  w.rawdata(std::vector<std::uint8_t>{1, 2, 3});
  const std::vector<std::uint8_t> expected{4, 0, 'l', 'a', 'u', 'v', 3, 0, 1, 2, 3};
  CHECK(w.bytes() == expected);
  ByteReader r(w.bytes());
  CHECK(r.plaintext() == "lauv");
  CHECK(r.rawdata() == std::vector<std::uint8_t>{1, 2, 3});
  CHECK(r.offset() == expected.size());
}

TEST_CASE("a read past the end is a DecodeError that says how much was missing") {
  const std::vector<std::uint8_t> bytes{5, 0, 'a', 'b'};  // a text of 5 bytes with 2 present
  ByteReader r(bytes);
  CHECK_THROWS_WITH_AS(r.plaintext(), "truncated: 5 bytes needed at offset 2, 2 left", DecodeError);
  const std::vector<std::uint8_t> three{1, 2, 3};
  ByteReader r2(three);
  (void)r2.u16();
  CHECK_THROWS_AS(r2.u16(), DecodeError);
}

TEST_CASE("a text longer than a uint16_t counts is an EncodeError, 65535 bytes is not") {
  ByteWriter w;
  CHECK_NOTHROW(w.plaintext(std::string(65535, 'x')));
  CHECK(w.size() == 65537);
  CHECK_THROWS_AS(w.plaintext(std::string(65536, 'x')), EncodeError);
}

}  // namespace
}  // namespace auvplan::imc
