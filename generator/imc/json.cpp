#include "generator/imc/json.hpp"

#include <charconv>
#include <cstdlib>
#include <string>
#include <type_traits>

#include "generator/imc/field_traits.hpp"

namespace auvplan::imc {
namespace {

using nlohmann::json;

using detail::IsVector;
using detail::Unsupported;

// A float as the shortest decimal that reads back as the same float (0.1f -> 0.1, not 0.10000000149011612).
double shortest(float v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text - 1, v).ptr;
  *end = '\0';
  return std::strtod(text, nullptr);
}

template <class E>
json enum_json(E v) {
  using U = std::underlying_type_t<E>;
  const auto& names = EnumInfo<E>::names;
  if constexpr (EnumInfo<E>::bitfield) {
    std::string text;
    U rest = static_cast<U>(v);
    for (const auto& [flag, name] : names) {
      if ((rest & static_cast<U>(flag)) == 0) continue;
      text += (text.empty() ? "" : "|") + std::string(name);
      rest = static_cast<U>(rest & ~static_cast<U>(flag));
    }
    if (rest != 0) text += (text.empty() ? "" : "|") + std::to_string(rest);
    return text;
  } else {
    for (const auto& [value, name] : names) {
      if (value == v) return std::string(name);
    }
    return static_cast<unsigned>(static_cast<U>(v));  // a value outside IMC's table, as it came
  }
}

template <class M>
json object(const M& m);

template <class T>
json value(const T& v) {
  if constexpr (std::is_enum_v<T>) {
    return enum_json(v);
  } else if constexpr (std::is_same_v<T, float>) {
    return shortest(v);
  } else if constexpr (std::is_arithmetic_v<T> || std::is_same_v<T, std::string>) {
    return v;
  } else if constexpr (std::is_same_v<T, InlineMessage>) {
    return v.has_value() ? to_json(*v) : json(nullptr);
  } else if constexpr (IsVector<T>::value) {
    json a = json::array();
    for (const auto& e : v) {
      if constexpr (std::is_same_v<typename T::value_type, Message>) {
        a.push_back(to_json(e));
      } else {
        a.push_back(object(e));
      }
    }
    return a;
  } else {
    static_assert(Unsupported<T>::value, "a field type the JSON form does not know");
  }
}

template <class M>
json object(const M& m) {
  json o{{"abbrev", std::string(M::kName)}};
  M::visit_fields(m, [&](std::string_view name, const auto& field) { o[std::string(name)] = value(field); });
  return o;
}

}  // namespace

json to_json(const Message& message) {
  return std::visit([](const auto& m) { return object(m); }, message.value);
}

}  // namespace auvplan::imc
