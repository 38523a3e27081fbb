#pragma once
// Terms and typed parameters: the arguments of atoms and fluents.
#include <string>
#include <vector>

namespace auvplan::model {

// A variable ("?from", always with its '?') or an object/constant name ("wp0"). Names are lower case.
struct Term {
  std::string name;
  bool is_variable() const { return !name.empty() && name.front() == '?'; }
  friend bool operator==(const Term&, const Term&) = default;
};

inline Term var(std::string name) { return Term{std::move(name)}; }

// A typed name: a parameter "?from - waypoint", an object "wp0 - waypoint", or "(either a b)" with several types.
struct TypedName {
  std::string name;
  std::vector<std::string> types{"object"};
  friend bool operator==(const TypedName&, const TypedName&) = default;
};

}  // namespace auvplan::model
