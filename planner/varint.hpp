#pragma once

#include <concepts>
#include <cstdint>

namespace auvplan::planner {

// LEB128 varints: 7 bits a byte, least significant first, the high bit set on every byte but the last. One writer
// for the packed state rows and the proof log's records (the certificate's reader in verify/ has its own: it shares
// no code with the search by design).
template <typename Byte, std::unsigned_integral Unsigned>
Byte* put_varint(Byte* p, Unsigned x) {
  while (x >= 0x80) {
    *p++ = static_cast<Byte>((x & 0x7f) | 0x80);
    x >>= 7;
  }
  *p++ = static_cast<Byte>(x);
  return p;
}

// Reads what put_varint wrote; the caller knows that the bytes are there (no bounds: the rows are the registry's own).
inline const std::uint8_t* get_varint(const std::uint8_t* p, std::uint32_t& x) {
  x = 0;
  for (int shift = 0;; shift += 7) {
    const std::uint8_t b = *p++;
    x |= static_cast<std::uint32_t>(b & 0x7f) << shift;
    if (b < 0x80) return p;
  }
}

}  // namespace auvplan::planner
