#include "verify/state.hpp"

namespace auvplan::verify {

std::string GroundName::to_string() const {
  std::string s = "(" + name;
  for (const auto& a : arguments) s += " " + a;
  return s + ")";
}

std::optional<Rational> State::value(const GroundName& fluent) const {
  const auto it = fluents.find(fluent);
  return it == fluents.end() ? std::nullopt : it->second;
}

std::string State::to_string() const {
  std::string s;
  for (const auto& atom : atoms) s += atom.to_string() + "\n";
  for (const auto& [fluent, value] : fluents) {
    if (value) s += "(= " + fluent.to_string() + " " + value->to_string() + ")\n";
  }
  return s;
}

}  // namespace auvplan::verify
