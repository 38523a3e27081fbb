#pragma once
// The validator's lifted state: the set of true ground atoms and the exact value of every ground fluent.
#include <compare>
#include <map>
#include <memory>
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

// True atoms and fluent values.
struct Facts {
  std::set<GroundName> atoms;
  std::map<GroundName, std::optional<Rational>> fluents;
  friend bool operator==(const Facts&, const Facts&) = default;
};

// A value type. `atoms` and `fluents` hold what actions can change; `statics` (possibly null) what no action of the
// domain changes, shared by all the states of one replay so that a trace does not copy it per step. A fluent found
// in neither, or mapped to nullopt, is undefined. Read through holds() / value() / all().
struct State {
  std::set<GroundName> atoms;
  std::map<GroundName, std::optional<Rational>> fluents;
  std::shared_ptr<const Facts> statics;

  bool holds(const GroundName& atom) const;
  std::optional<Rational> value(const GroundName& fluent) const;
  // Everything, static and not, in one Facts.
  Facts all() const;
  // Atoms, then "(= (f a) v)" per defined fluent, one per line, sorted.
  std::string to_string() const;
  // Equal contents, however they are split between the state and its statics.
  friend bool operator==(const State& a, const State& b) { return a.all() == b.all(); }
};

}  // namespace auvplan::verify
