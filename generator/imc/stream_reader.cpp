#include "generator/imc/stream_reader.hpp"

#include <algorithm>

#include "generator/imc/error.hpp"

namespace auvplan::imc {
namespace {

constexpr std::uint8_t kSyncLow = kSync & 0xFFu, kSyncHigh = kSync >> 8;  // little-endian: 0x54 then 0xFE

}  // namespace

// Drops the buffer's bytes before the first sync number found at or after `from` (all but a last 0x54 if none).
void StreamReader::resync(std::size_t from) {
  std::size_t at = from;
  while (at + 1 < buffer_.size() && !(buffer_[at] == kSyncLow && buffer_[at + 1] == kSyncHigh)) ++at;
  if (at + 1 >= buffer_.size() && !(at < buffer_.size() && buffer_[at] == kSyncLow)) at = buffer_.size();
  skipped_bytes_ += at;
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
}

std::vector<Packet> StreamReader::feed(std::span<const std::uint8_t> bytes) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  std::vector<Packet> packets;
  for (;;) {
    if (buffer_.size() >= 2 && !(buffer_[0] == kSyncLow && buffer_[1] == kSyncHigh)) resync(1);
    if (buffer_.size() < kHeaderSize) break;
    const std::size_t length = *frame_length(buffer_);
    if (buffer_.size() < length) break;
    const std::span<const std::uint8_t> whole(buffer_.data(), length);
    Frame frame;
    try {
      frame = read_frame(whole);
    } catch (const DecodeError&) {
      resync(1);  // a bad CRC: the "header" may not have been one
      continue;
    }
    if (message_name(frame.header.mgid).empty()) {
      ++unknown_packets_;
    } else {
      try {
        packets.push_back({frame.header, decode_payload(frame.header.mgid, frame.payload)});
      } catch (const DecodeError&) {
        ++undecodable_packets_;
      }
    }
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(length));
  }
  return packets;
}

}  // namespace auvplan::imc
