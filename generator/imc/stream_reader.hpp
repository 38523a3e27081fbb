#pragma once
// IMC packets out of a byte stream that arrives in pieces (a TCP connection to a vehicle). Packets of kinds auvplan
// does not know are skipped (DUNE's back seat server relays dozens); bytes that are not a packet (a bad sync number
// or CRC) are skipped up to the next sync number and counted, since one bad packet should not end a mission's
// monitoring. A known packet whose payload does not decode is skipped and counted the same way.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "generator/imc/codec.hpp"

namespace auvplan::imc {

class StreamReader {
 public:
  // Appends bytes; returns the known packets completed by them, in order.
  std::vector<Packet> feed(std::span<const std::uint8_t> bytes);

  std::size_t skipped_bytes() const { return skipped_bytes_; }      // not part of any packet
  std::size_t unknown_packets() const { return unknown_packets_; }  // whole packets of unknown kinds
  std::size_t undecodable_packets() const { return undecodable_packets_; }

 private:
  void resync(std::size_t from);
  std::vector<std::uint8_t> buffer_;
  std::size_t skipped_bytes_ = 0, unknown_packets_ = 0, undecodable_packets_ = 0;
};

}  // namespace auvplan::imc
