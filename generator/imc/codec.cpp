#include "generator/imc/codec.hpp"

#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>

#include "generator/imc/crc16.hpp"
#include "generator/imc/error.hpp"
#include "generator/imc/field_traits.hpp"
#include "generator/imc/wire.hpp"

namespace auvplan::imc {
namespace {

using detail::IsVector;
using detail::Unsupported;

std::string hex(unsigned v) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%04X", v);
  return text;
}

std::string describe(std::uint16_t id) {
  const std::string_view name = message_name(id);
  return name.empty() ? "unknown message id " + std::to_string(id)
                      : std::string(name) + " (" + std::to_string(id) + ")";
}

// ---- encoding --------------------------------------------------------------------------------------------------

void put_message(ByteWriter& w, const Message& m);

template <class M>
void put_fields(ByteWriter& w, const M& m);

template <class T>
void put(ByteWriter& w, const T& v) {
  if constexpr (std::is_enum_v<T>) {
    put(w, static_cast<std::underlying_type_t<T>>(v));
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    w.u8(v);
  } else if constexpr (std::is_same_v<T, std::uint16_t>) {
    w.u16(v);
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    w.i32(v);
  } else if constexpr (std::is_same_v<T, float>) {
    w.f32(v);
  } else if constexpr (std::is_same_v<T, double>) {
    w.f64(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    w.plaintext(v);
  } else if constexpr (std::is_same_v<T, InlineMessage>) {
    if (v.has_value()) {
      put_message(w, *v);
    } else {
      w.u16(kNullId);
    }
  } else if constexpr (IsVector<T>::value) {
    using E = typename T::value_type;
    w.count(v.size(), "a message list");
    for (const E& e : v) {
      if constexpr (std::is_same_v<E, Message>) {
        put_message(w, e);
      } else {
        w.u16(E::kId);
        put_fields(w, e);
      }
    }
  } else {
    static_assert(Unsupported<T>::value, "a field type IMC's codec does not know");
  }
}

template <class M>
void put_fields(ByteWriter& w, const M& m) {
  M::visit_fields(m, [&](std::string_view, const auto& field) { put(w, field); });
}

void put_message(ByteWriter& w, const Message& m) {
  w.u16(m.id());
  std::visit([&](const auto& x) { put_fields(w, x); }, m.value);
}

// ---- decoding --------------------------------------------------------------------------------------------------

Message get_message(ByteReader& r, std::uint16_t id, int depth);

template <class M>
void get_fields(ByteReader& r, M& m, int depth);

template <class T>
void get(ByteReader& r, T& v, int depth) {
  if constexpr (std::is_enum_v<T>) {
    std::underlying_type_t<T> raw{};
    get(r, raw, depth);
    v = static_cast<T>(raw);
  } else if constexpr (std::is_same_v<T, std::uint8_t>) {
    v = r.u8();
  } else if constexpr (std::is_same_v<T, std::uint16_t>) {
    v = r.u16();
  } else if constexpr (std::is_same_v<T, std::int32_t>) {
    v = r.i32();
  } else if constexpr (std::is_same_v<T, float>) {
    v = r.f32();
  } else if constexpr (std::is_same_v<T, double>) {
    v = r.f64();
  } else if constexpr (std::is_same_v<T, std::string>) {
    v = r.plaintext();
  } else if constexpr (std::is_same_v<T, InlineMessage>) {
    const std::uint16_t id = r.u16();
    v = id == kNullId ? InlineMessage() : InlineMessage(get_message(r, id, depth + 1));
  } else if constexpr (IsVector<T>::value) {
    using E = typename T::value_type;
    const std::uint16_t n = r.u16();
    v.clear();
    for (std::uint16_t i = 0; i < n; ++i) {
      try {
        const std::uint16_t id = r.u16();
        if constexpr (std::is_same_v<E, Message>) {
          if (id == kNullId) throw DecodeError("a null message (0xFFFF) in a message list");
          v.push_back(get_message(r, id, depth + 1));
        } else {
          if (id != E::kId) throw DecodeError("a list of " + std::string(E::kName) + " holds " + describe(id));
          if (depth + 1 > kMaxNesting) throw DecodeError("messages nested deeper than " + std::to_string(kMaxNesting));
          E e;
          get_fields(r, e, depth + 1);
          v.push_back(std::move(e));
        }
      } catch (const DecodeError& e) {
        throw DecodeError("element " + std::to_string(i) + " of " + std::to_string(n) + ": " + e.what());
      }
    }
  } else {
    static_assert(Unsupported<T>::value, "a field type IMC's codec does not know");
  }
}

template <class M>
void get_fields(ByteReader& r, M& m, int depth) {
  M::visit_fields(m, [&](std::string_view name, auto& field) {
    try {
      get(r, field, depth);
    } catch (const DecodeError& e) {
      throw DecodeError(std::string(M::kName) + "." + std::string(name) + ": " + e.what());
    }
  });
}

Message get_message(ByteReader& r, std::uint16_t id, int depth) {
  if (depth > kMaxNesting) throw DecodeError("messages nested deeper than " + std::to_string(kMaxNesting));
  std::optional<Message> out;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    const auto one = [&]<class M>(M*) {
      if (out || M::kId != id) return;
      M m;
      get_fields(r, m, depth);
      out.emplace(std::move(m));
    };
    (one(static_cast<std::variant_alternative_t<I, MessageVariant>*>(nullptr)), ...);
  }
  (std::make_index_sequence<std::variant_size_v<MessageVariant>>{});
  if (!out) throw DecodeError("unknown message id " + std::to_string(id) + " (not a message auvplan decodes)");
  return std::move(*out);
}

Header read_header(ByteReader& r) {
  Header h;
  h.mgid = r.u16();
  h.size = r.u16();
  h.timestamp = r.f64();
  h.src = r.u16();
  h.src_ent = r.u8();
  h.dst = r.u16();
  h.dst_ent = r.u8();
  return h;
}

void check_sync(std::uint16_t sync) {
  if (sync == 0x54FE) throw DecodeError("IMC: a big-endian packet (sync 0x54FE): auvplan reads little-endian IMC only");
  if (sync != kSync) throw DecodeError("IMC: bad sync number " + hex(sync) + " (IMC's is 0xFE54)");
}

}  // namespace

std::vector<std::uint8_t> encode_payload(const Message& message) {
  ByteWriter w;
  std::visit([&](const auto& x) { put_fields(w, x); }, message.value);
  if (w.size() > 0xFFFFu) {
    throw EncodeError("IMC: the " + std::string(message.name()) + " payload has " + std::to_string(w.size()) +
                      " bytes, more than the 65535 one message can hold");
  }
  return w.take();
}

std::vector<std::uint8_t> encode(const Message& message, const Header& header) {
  const std::vector<std::uint8_t> payload = encode_payload(message);
  ByteWriter w;
  w.u16(kSync);
  w.u16(message.id());
  w.u16(static_cast<std::uint16_t>(payload.size()));
  w.f64(header.timestamp);
  w.u16(header.src);
  w.u8(header.src_ent);
  w.u16(header.dst);
  w.u8(header.dst_ent);
  std::vector<std::uint8_t> bytes = w.take();
  bytes.insert(bytes.end(), payload.begin(), payload.end());
  const std::uint16_t crc = crc16(bytes);
  bytes.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
  bytes.push_back(static_cast<std::uint8_t>(crc >> 8));
  return bytes;
}

std::optional<std::size_t> frame_length(std::span<const std::uint8_t> bytes) {
  if (bytes.size() >= 2) check_sync(static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8)));
  if (bytes.size() < kHeaderSize) return std::nullopt;
  const std::size_t size = static_cast<std::size_t>(bytes[4] | (bytes[5] << 8));
  return kHeaderSize + size + kFooterSize;
}

Frame read_frame(std::span<const std::uint8_t> bytes) {
  const std::optional<std::size_t> length = frame_length(bytes);
  if (!length) {
    throw DecodeError("IMC: truncated: a header has 20 bytes, " + std::to_string(bytes.size()) + " given");
  }
  ByteReader r(bytes);
  (void)r.u16();  // the sync number, checked
  Frame f;
  f.header = read_header(r);
  f.length = *length;
  if (bytes.size() < f.length) {
    throw DecodeError("IMC: truncated: " + describe(f.header.mgid) + " of " + std::to_string(f.header.size) +
                      " payload bytes needs " + std::to_string(f.length) + " bytes, " + std::to_string(bytes.size()) +
                      " given");
  }
  f.payload = bytes.subspan(kHeaderSize, f.header.size);
  const std::uint16_t computed = crc16(bytes.first(kHeaderSize + f.header.size));
  const std::size_t at = kHeaderSize + f.header.size;
  const auto stored = static_cast<std::uint16_t>(bytes[at] | (bytes[at + 1] << 8));
  if (computed != stored) {
    throw DecodeError("IMC: CRC mismatch in " + describe(f.header.mgid) + ": computed " + hex(computed) + ", stored " +
                      hex(stored));
  }
  return f;
}

std::vector<Frame> split_frames(std::span<const std::uint8_t> bytes) {
  std::vector<Frame> frames;
  std::size_t at = 0;
  while (at < bytes.size()) {
    try {
      frames.push_back(read_frame(bytes.subspan(at)));
    } catch (const DecodeError& e) {
      throw DecodeError("at byte " + std::to_string(at) + ": " + e.what());
    }
    at += frames.back().length;
  }
  return frames;
}

Message decode_payload(std::uint16_t id, std::span<const std::uint8_t> payload) {
  ByteReader r(payload);
  Message m;
  try {
    m = get_message(r, id, 0);
  } catch (const DecodeError& e) {
    throw DecodeError("IMC: " + std::string(e.what()));
  }
  if (r.remaining() != 0) {
    throw DecodeError("IMC: " + describe(id) + ": " + std::to_string(r.remaining()) +
                      " payload bytes after its last field");
  }
  return m;
}

Packet decode(std::span<const std::uint8_t> bytes) {
  const Frame f = read_frame(bytes);
  if (f.length != bytes.size()) {
    throw DecodeError("IMC: " + std::to_string(bytes.size() - f.length) + " bytes after the packet's CRC");
  }
  return {f.header, decode_payload(f.header.mgid, f.payload)};
}

}  // namespace auvplan::imc
