#pragma once
// The IMC 5.4 binary format: a 20-byte header (sync 0xFE54, mgid, payload size, timestamp, src, src_ent, dst,
// dst_ent), the payload (the message's fields in order; an inline message is its uint16_t id then its payload, id
// 0xFFFF for none; a message list is a uint16_t count of inline messages; plaintext and rawdata a uint16_t length
// then the bytes) and a CRC-16 footer over header and payload (crc16.hpp). Little-endian throughout; a big-endian
// packet is refused. Bad bytes throw DecodeError with what is wrong and where; nothing here trusts a length it has
// not checked against the bytes given.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "generator/imc/message.hpp"

namespace auvplan::imc {

inline constexpr std::uint16_t kSync = 0xFE54;
inline constexpr std::uint16_t kNullId = 0xFFFF;       // an absent inline message
inline constexpr std::uint16_t kNullAddress = 0xFFFF;  // no / any system
inline constexpr std::uint8_t kNullEntity = 0xFF;      // no / any entity
inline constexpr std::size_t kHeaderSize = 20;
inline constexpr std::size_t kFooterSize = 2;
// Inline messages nest (a PlanControl holds a PlanSpecification holds maneuvers, actions hold messages); deeper
// input is refused rather than recursed into.
inline constexpr int kMaxNesting = 16;

struct Header {
  std::uint16_t mgid = 0;
  std::uint16_t size = 0;  // payload bytes
  double timestamp = 0.0;  // s since 1970-01-01 UTC
  std::uint16_t src = kNullAddress;
  std::uint8_t src_ent = kNullEntity;
  std::uint16_t dst = kNullAddress;
  std::uint8_t dst_ent = kNullEntity;
  bool operator==(const Header&) const = default;
};

// One packet found in a byte buffer: its header, its payload (a view into the buffer) and its whole length.
struct Frame {
  Header header;
  std::span<const std::uint8_t> payload;
  std::size_t length = 0;
};

struct Packet {
  Header header;
  Message message;
};

// The message's payload (its fields, without header or footer). EncodeError if a text, a list or the whole payload
// is longer than IMC's uint16_t sizes allow.
std::vector<std::uint8_t> encode_payload(const Message& message);
// The whole packet: header (mgid and size from the message, the rest from `header`), payload, CRC.
std::vector<std::uint8_t> encode(const Message& message, const Header& header = {});

// The length of the packet at the start of `bytes` once its header is there (nullopt before); DecodeError for a
// bad sync number. For reading a stream in pieces.
std::optional<std::size_t> frame_length(std::span<const std::uint8_t> bytes);
// The packet at the start of `bytes` (which may go on): sync, size and CRC checked.
Frame read_frame(std::span<const std::uint8_t> bytes);
// Every packet of a buffer holding whole packets back to back (a TCP capture, an LSF log).
std::vector<Frame> split_frames(std::span<const std::uint8_t> bytes);
// The message of a payload; DecodeError for an unknown id, a truncated field or bytes left over.
Message decode_payload(std::uint16_t id, std::span<const std::uint8_t> payload);
// Exactly one packet.
Packet decode(std::span<const std::uint8_t> bytes);

}  // namespace auvplan::imc
