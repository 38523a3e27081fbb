#pragma once
// The validator's lifted state: the set of true ground atoms and the exact value of every ground fluent.
#include <compare>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "verify/rational.hpp"

namespace auvplan::verify {

// A ground atom or a ground fluent head: a name applied to object names, printed "(auv_at wp0)".
struct GroundName {
  std::string name;
  std::vector<std::string> arguments;
  std::string to_string() const;
  friend auto operator<=>(const GroundName&, const GroundName&) = default;
  friend bool operator==(const GroundName&, const GroundName&) = default;
};

// A value type. A fluent absent from `fluents`, or mapped to nullopt, is undefined.
struct State {
  std::set<GroundName> atoms;
  std::map<GroundName, std::optional<Rational>> fluents;

  bool holds(const GroundName& atom) const { return atoms.contains(atom); }
  std::optional<Rational> value(const GroundName& fluent) const;
  // Atoms, then "(= (f a) v)" per defined fluent, one per line, sorted.
  std::string to_string() const;
  friend bool operator==(const State&, const State&) = default;
};

}  // namespace auvplan::verify
