// StreamReader: DUNE's packets out of a TCP stream that arrives in pieces, with bytes and packets it cannot use.
#include "generator/imc/stream_reader.hpp"

#include "generator/imc/crc16.hpp"

#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "tests/generator/imc/captured_packets.hpp"

namespace auvplan::imc {
namespace {

using testing::Bytes;

Bytes data(const std::string& name) { return testing::captured(name); }

Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// DUNE's captured stream pieces: Announce, EstimatedState, PlanControlState, PlanControl SUCCESS.
Bytes dune_stream() {
  return data("dune-announce.imc") + data("dune-estimated-state-diving.imc") +
         data("dune-plan-control-state-executing.imc") + data("dune-plan-control-success-plan-loaded.imc");
}

std::vector<std::string> names(const std::vector<Packet>& packets) {
  std::vector<std::string> out;
  for (const Packet& p : packets) out.emplace_back(p.message.name());
  return out;
}

const std::vector<std::string> kDuneKinds{"Announce", "EstimatedState", "PlanControlState", "PlanControl"};

TEST_CASE("packets come out whole however the stream is cut") {
  const Bytes stream = dune_stream();
  for (const std::size_t piece : {std::size_t{1}, std::size_t{7}, std::size_t{20}, std::size_t{333}, stream.size()}) {
    StreamReader reader;
    std::vector<Packet> packets;
    for (std::size_t at = 0; at < stream.size(); at += piece) {
      const std::size_t n = std::min(piece, stream.size() - at);
      for (Packet& p : reader.feed(std::span(stream).subspan(at, n))) packets.push_back(std::move(p));
    }
    CHECK(names(packets) == kDuneKinds);
    CHECK(reader.skipped_bytes() == 0);
  }
}

TEST_CASE(
    "bytes before, between and inside packets are skipped up to the next sync number; unknown kinds are counted") {
  Bytes corrupted = data("dune-estimated-state-diving.imc");
  corrupted[30] ^= 0xFFu;  // a CRC mismatch
  Bytes unknown = data("dune-heartbeat.imc");
  unknown[2] = 0x39;  // mgid 57: not a kind auvplan knows
  unknown.resize(unknown.size() - 2);
  const std::uint16_t crc = crc16(unknown);  // sealed again: a whole packet, just of a kind auvplan does not know
  unknown.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
  unknown.push_back(static_cast<std::uint8_t>(crc >> 8));
  const Bytes garbage{0x01, 0x54, 0x02, 0xFE};
  const Bytes stream = garbage + data("dune-announce.imc") + corrupted + unknown + garbage +
                       data("dune-plan-control-state-executing.imc");
  StreamReader reader;
  const std::vector<Packet> packets = reader.feed(stream);
  CHECK(names(packets) == std::vector<std::string>{"Announce", "PlanControlState"});
  CHECK(reader.unknown_packets() == 1);
  CHECK(reader.skipped_bytes() == 2 * garbage.size() + corrupted.size());
}

}  // namespace
}  // namespace auvplan::imc
