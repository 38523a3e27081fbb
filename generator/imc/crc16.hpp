#pragma once
// IMC's footer checksum: CRC-16-IBM (polynomial 0x8005, bits reflected, i.e. 0xA001 shifted right; initial value
// 0, no final XOR; the CRC-16/ARC of the CRC catalogue), over the header and the payload.
#include <cstdint>
#include <span>

namespace auvplan::imc {

std::uint16_t crc16(std::span<const std::uint8_t> bytes, std::uint16_t crc = 0);

}  // namespace auvplan::imc
