#include "verify/state.hpp"

namespace auvplan::verify {

std::string GroundName::to_string() const {
  std::string s = "(" + name;
  for (const auto& a : arguments) s += " " + a;
  return s + ")";
}

bool State::holds(const GroundName& atom) const {
  return atoms.contains(atom) || (statics && statics->atoms.contains(atom));
}

std::optional<Rational> State::value(const GroundName& fluent) const {
  if (const auto it = fluents.find(fluent); it != fluents.end()) return it->second;
  if (statics) {
    if (const auto it = statics->fluents.find(fluent); it != statics->fluents.end()) return it->second;
  }
  return std::nullopt;
}

Facts State::all() const {
  Facts f;
  if (statics) f = *statics;
  f.atoms.insert(atoms.begin(), atoms.end());
  for (const auto& [fluent, value] : fluents) f.fluents[fluent] = value;
  return f;
}

std::string State::to_string() const {
  const Facts f = all();
  std::string s;
  for (const auto& atom : f.atoms) s += atom.to_string() + "\n";
  for (const auto& [fluent, value] : f.fluents) {
    if (value) s += "(= " + fluent.to_string() + " " + value->to_string() + ")\n";
  }
  return s;
}

}  // namespace auvplan::verify
