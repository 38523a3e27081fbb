#include "generator/imc/wire.hpp"

#include <bit>

#include "generator/imc/error.hpp"

namespace auvplan::imc {

void ByteWriter::u16(std::uint16_t v) {
  bytes_.push_back(static_cast<std::uint8_t>(v & 0xFFu));
  bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
}

void ByteWriter::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
}

void ByteWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu));
}

void ByteWriter::f32(float v) {
  u32(std::bit_cast<std::uint32_t>(v));
}

void ByteWriter::f64(double v) {
  u64(std::bit_cast<std::uint64_t>(v));
}

void ByteWriter::count(std::size_t n, std::string_view what) {
  if (n > 0xFFFFu) {
    throw EncodeError("IMC: " + std::string(what) + " has " + std::to_string(n) +
                      " elements, more than a uint16_t counts (65535)");
  }
  u16(static_cast<std::uint16_t>(n));
}

void ByteWriter::plaintext(std::string_view text) {
  count(text.size(), "a plaintext field");
  bytes_.insert(bytes_.end(), text.begin(), text.end());
}

void ByteWriter::rawdata(std::span<const std::uint8_t> data) {
  count(data.size(), "a rawdata field");
  bytes_.insert(bytes_.end(), data.begin(), data.end());
}

void ByteReader::need(std::size_t n) const {
  if (n > remaining()) {
    throw DecodeError("truncated: " + std::to_string(n) + " bytes needed at offset " + std::to_string(at_) + ", " +
                      std::to_string(remaining()) + " left");
  }
}

std::uint8_t ByteReader::u8() {
  need(1);
  return bytes_[at_++];
}

std::uint16_t ByteReader::u16() {
  need(2);
  const auto v = static_cast<std::uint16_t>(bytes_[at_] | (bytes_[at_ + 1] << 8));
  at_ += 2;
  return v;
}

std::uint32_t ByteReader::u32() {
  need(4);
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | bytes_[at_ + static_cast<std::size_t>(i)];
  at_ += 4;
  return v;
}

std::uint64_t ByteReader::u64() {
  need(8);
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | bytes_[at_ + static_cast<std::size_t>(i)];
  at_ += 8;
  return v;
}

float ByteReader::f32() {
  return std::bit_cast<float>(u32());
}

double ByteReader::f64() {
  return std::bit_cast<double>(u64());
}

std::span<const std::uint8_t> ByteReader::take(std::size_t n) {
  need(n);
  const auto s = bytes_.subspan(at_, n);
  at_ += n;
  return s;
}

std::string ByteReader::plaintext() {
  const std::uint16_t n = u16();
  const auto s = take(n);
  return {s.begin(), s.end()};
}

std::vector<std::uint8_t> ByteReader::rawdata() {
  const std::uint16_t n = u16();
  const auto s = take(n);
  return {s.begin(), s.end()};
}

}  // namespace auvplan::imc
