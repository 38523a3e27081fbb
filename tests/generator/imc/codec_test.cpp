#include "generator/imc/codec.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "generator/imc/crc16.hpp"
#include "generator/imc/error.hpp"
#include "sample_messages.hpp"

namespace auvplan::imc {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A packet around any payload, with a correct CRC: for feeding the decoder payloads no encoder would write.
Bytes packet(std::uint16_t mgid, const Bytes& payload) {
  Bytes b{0x54,
          0xFE,
          static_cast<std::uint8_t>(mgid & 0xFF),
          static_cast<std::uint8_t>(mgid >> 8),
          static_cast<std::uint8_t>(payload.size() & 0xFF),
          static_cast<std::uint8_t>(payload.size() >> 8)};
  b.insert(b.end(), 8, 0);  // timestamp 0
  b.insert(b.end(), 6, 0xFF);
  b.insert(b.end(), payload.begin(), payload.end());
  const std::uint16_t c = crc16(b);
  b.push_back(static_cast<std::uint8_t>(c & 0xFF));
  b.push_back(static_cast<std::uint8_t>(c >> 8));
  return b;
}

TEST_CASE("every message kind round-trips through its bytes, header included") {
  const std::vector<Message> all = testing::sample_messages();
  std::set<std::uint16_t> kinds;
  for (const Message& m : all) {
    const std::string name(m.name());
    CAPTURE(name);
    Header h;
    h.timestamp = 1797800000.125;
    h.src = 0x4001;
    h.src_ent = 3;
    h.dst = 0x001F;
    h.dst_ent = 0xFF;
    const Bytes bytes = encode(m, h);
    const Packet p = decode(bytes);
    CHECK(p.message == m);
    CHECK(p.header.mgid == m.id());
    CHECK(p.header.size == bytes.size() - kHeaderSize - kFooterSize);
    CHECK(p.header.timestamp == h.timestamp);
    CHECK(p.header.src == 0x4001);
    CHECK(p.header.src_ent == 3);
    CHECK(p.header.dst == 0x001F);
    CHECK(p.header.dst_ent == 0xFF);
    CHECK(encode(p.message, p.header) == bytes);
    kinds.insert(m.id());
  }
  CHECK(kinds.size() == std::variant_size_v<MessageVariant>);  // the samples cover every kind
}

TEST_CASE("a Heartbeat packet, byte by byte: header, empty payload, CRC") {
  const Bytes expected{0x54, 0xFE, 0x96, 0x00, 0x00, 0x00, 0,    0,    0,    0,   0, 0,
                       0,    0,    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xE8, 0x0F};  // CRC 0x0FE8, see crc16_test.cpp
  CHECK(encode(Heartbeat{}) == expected);
  CHECK(decode(expected).message == Message(Heartbeat{}));
}

TEST_CASE("field order and types as IMC.xml defines them: a PopUp payload by hand") {
  PopUp p;
  p.timeout = 0x0102;
  p.lat = 1.0;
  p.lon = -1.0;
  p.z = 2.0f;
  p.z_units = ZUnits::Depth;
  p.speed = 1.0f;
  p.duration = 30;
  p.radius = 0.5f;
  p.flags = PopUpFlags::WaitAtSurface | PopUpFlags::CurrentPosition;
  p.custom = "a";
  const Bytes expected{0x02, 0x01,                                // timeout uint16_t
                       0,    0,    0,    0,    0, 0, 0xF0, 0x3F,  // lat fp64_t 1.0
                       0,    0,    0,    0,    0, 0, 0xF0, 0xBF,  // lon fp64_t -1.0
                       0,    0,    0,    0x40,                    // z fp32_t 2.0
                       1,                                         // z_units DEPTH
                       0,    0,    0x80, 0x3F,                    // speed fp32_t 1.0
                       0,                                         // speed_units METERS_PS
                       30,   0,                                   // duration uint16_t
                       0,    0,    0,    0x3F,                    // radius fp32_t 0.5
                       0x03,                                      // flags CURR_POS | WAIT_AT_SURFACE
                       1,    0,    'a'};                          // custom plaintext
  CHECK(encode_payload(p) == expected);
}

TEST_CASE("an inline message is its id and payload, 0xFFFF for none; a list is a uint16_t count of them") {
  PlanControl none;
  none.type = PlanControlType::Success;
  none.op = PlanControlOp::Start;
  none.request_id = 2;
  CHECK(encode_payload(none) == Bytes{1, 0, 2, 0, 0, 0, 0, 0, 0xFF, 0xFF, 0, 0});
  PlanControl with = none;
  with.arg = Message(PathPoint{1.0f, 0.0f, 0.0f});
  CHECK(encode_payload(with) ==
        Bytes{1, 0, 2, 0, 0, 0, 0, 0, 0xCA, 0x01, 0, 0, 0x80, 0x3F, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  SetEntityParameters s{"S", {{"a", "1"}, {"b", ""}}};
  CHECK(encode_payload(s) ==
        Bytes{1, 0, 'S', 2, 0, 0x21, 0x03, 1, 0, 'a', 1, 0, '1', 0x21, 0x03, 1, 0, 'b', 0, 0});  // 801 = 0x0321
}

TEST_CASE("malformed packets are DecodeErrors that say what is wrong") {
  const Bytes good = encode(testing::sample_follow_path());
  REQUIRE_NOTHROW(decode(good));

  SUBCASE("truncated header") {
    CHECK_THROWS_WITH_AS(decode(Bytes(good.begin(), good.begin() + 10)),
                         "IMC: truncated: a header has 20 bytes, 10 given", DecodeError);
    CHECK_THROWS_AS(decode(Bytes{}), DecodeError);
  }
  SUBCASE("truncated payload or footer") {
    for (const std::size_t cut : {std::size_t{21}, good.size() / 2, good.size() - 1}) {
      CHECK_THROWS_AS(decode(Bytes(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut))), DecodeError);
    }
  }
  SUBCASE("bad sync, and a big-endian sync refused by name") {
    Bytes b = good;
    b[0] = 0x55;
    CHECK_THROWS_WITH_AS(decode(b), "IMC: bad sync number 0xFE55 (IMC's is 0xFE54)", DecodeError);
    b[0] = 0xFE;
    b[1] = 0x54;
    CHECK_THROWS_WITH_AS(decode(b), doctest::Contains("big-endian"), DecodeError);
  }
  SUBCASE("bad CRC: one flipped payload bit, or a flipped footer") {
    Bytes b = good;
    b[30] ^= 0x01;
    CHECK_THROWS_WITH_AS(decode(b), doctest::Contains("CRC mismatch in FollowPath (457)"), DecodeError);
    Bytes f = good;
    f.back() ^= 0xFF;
    CHECK_THROWS_AS(decode(f), DecodeError);
  }
  SUBCASE("an unknown message id, correctly framed") {
    CHECK_THROWS_WITH_AS(decode(packet(9999, {1, 2, 3})), doctest::Contains("unknown message id 9999"), DecodeError);
  }
  SUBCASE("a text longer than the payload") {
    CHECK_THROWS_WITH_AS(decode(packet(EntityParameter::kId, {0xFF, 0x7F, 'a'})),
                         doctest::Contains("EntityParameter.name: truncated"), DecodeError);
  }
  SUBCASE("a list count beyond the payload, with where it failed") {
    // FollowPath up to its points, then a count of 60000 PathPoints and one of them.
    Bytes payload = encode_payload(testing::sample_follow_path());
    payload.resize(2 + 8 + 8 + 4 + 1 + 4 + 1);
    payload.insert(payload.end(), {0x60, 0xEA, 0xCA, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
    CHECK_THROWS_WITH_AS(decode(packet(FollowPath::kId, payload)),
                         doctest::Contains("FollowPath.points: element 1 of 60000: truncated"), DecodeError);
  }
  SUBCASE("bytes left after the last field, and after the packet") {
    Bytes payload = encode_payload(EntityParameter{"a", "b"});
    payload.push_back(0);
    CHECK_THROWS_WITH_AS(decode(packet(EntityParameter::kId, payload)),
                         doctest::Contains("1 payload bytes after its last field"), DecodeError);
    Bytes twice = good;
    twice.push_back(0x54);
    CHECK_THROWS_WITH_AS(decode(twice), "IMC: 1 bytes after the packet's CRC", DecodeError);
  }
  SUBCASE("a typed list holding another message, a null in an untyped list") {
    // SetEntityParameters whose params list holds a PathPoint (458 = 0x01CA).
    CHECK_THROWS_WITH_AS(
        decode(packet(SetEntityParameters::kId, {0, 0, 1, 0, 0xCA, 0x01, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0})),
        doctest::Contains("a list of EntityParameter holds PathPoint (458)"), DecodeError);
    // PlanTransition whose actions list holds 0xFFFF.
    CHECK_THROWS_WITH_AS(decode(packet(PlanTransition::kId, {0, 0, 0, 0, 0, 0, 1, 0, 0xFF, 0xFF})),
                         doctest::Contains("a null message"), DecodeError);
  }
  SUBCASE("inline messages nested deeper than the limit") {
    // PlanControl{arg = PlanControl{arg = ...}}: 40 levels.
    Message m = PlanControl{};
    for (int i = 0; i < 40; ++i) {
      PlanControl outer;
      outer.arg = m;
      m = outer;
    }
    CHECK_THROWS_WITH_AS(decode(encode(m)), doctest::Contains("nested deeper than 16"), DecodeError);
    Message ok = PlanControl{};
    for (int i = 0; i < kMaxNesting; ++i) {
      PlanControl outer;
      outer.arg = ok;
      ok = outer;
    }
    CHECK(decode(encode(ok)).message == ok);
  }
}

TEST_CASE("a payload beyond 65535 bytes is an EncodeError, not a wrapped size") {
  FollowPath f = testing::sample_follow_path();
  f.points.assign(5000, PathPoint{1.0f, 2.0f, 3.0f});  // 5000 x 14 bytes
  CHECK_THROWS_WITH_AS(encode(f), doctest::Contains("more than the 65535 one message can hold"), EncodeError);
  f.points.resize(4600);  // 64400 bytes of points and the fields before them fit
  CHECK(decode(encode(f)).message == Message(f));
}

TEST_CASE("a stream of packets splits into frames; frame_length knows a packet's length from its header") {
  Bytes stream = encode(Heartbeat{});
  const Bytes second = encode(testing::sample_popup());
  stream.insert(stream.end(), second.begin(), second.end());
  const std::vector<Frame> frames = split_frames(stream);
  REQUIRE(frames.size() == 2);
  CHECK(frames[0].header.mgid == Heartbeat::kId);
  CHECK(frames[1].length == second.size());
  CHECK(decode_payload(frames[1].header.mgid, frames[1].payload) == Message(testing::sample_popup()));
  CHECK_FALSE(frame_length(std::span(stream).first(19)).has_value());
  CHECK(frame_length(std::span(stream).subspan(frames[0].length)) == second.size());
  const Bytes torn(stream.begin(), stream.end() - 1);
  CHECK_THROWS_WITH_AS(split_frames(torn), doctest::Contains("at byte 22: IMC: truncated"), DecodeError);
}

}  // namespace
}  // namespace auvplan::imc
