#pragma once
// IMC's primitive encodings, little-endian: integers, fp32_t / fp64_t (IEEE 754), and plaintext / rawdata (a
// uint16_t length, then the bytes). The reader checks every read against what is left and throws DecodeError; the
// writer throws EncodeError for a text or a list longer than a uint16_t can count.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace auvplan::imc {

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void u64(std::uint64_t v);
  void f32(float v);
  void f64(double v);
  // A uint16_t count of something (list elements, text bytes): EncodeError beyond 65535.
  void count(std::size_t n, std::string_view what);
  void plaintext(std::string_view text);
  void rawdata(std::span<const std::uint8_t> data);

  std::size_t size() const { return bytes_.size(); }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }
  std::vector<std::uint8_t> take() { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::uint64_t u64();
  float f32();
  double f64();
  std::string plaintext();
  std::vector<std::uint8_t> rawdata();
  // The next n bytes, consumed.
  std::span<const std::uint8_t> take(std::size_t n);

  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  void need(std::size_t n) const;
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace auvplan::imc
