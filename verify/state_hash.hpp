#pragma once
// Hashes of validator states for the certificate checker's lookups (collisions only cost an exact comparison), and
// the exact comparison of two states' fluents with some functions left out.
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

inline std::uint64_t hash_combine(std::uint64_t h, std::uint64_t v) {
  return h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
}

inline std::uint64_t ground_name_hash(const GroundName& g) {
  std::uint64_t h = std::hash<std::string>{}(g.name);
  for (const auto& a : g.arguments) h = hash_combine(h, std::hash<std::string>{}(a));
  return h;
}

// Equal rationals have equal nearest doubles.
inline std::uint64_t rational_hash(const Rational& r) {
  return std::hash<double>{}(r.to_double());
}

inline std::uint64_t state_atoms_hash(const State& s) {
  std::uint64_t h = 0;
  for (const auto& atom : s.atoms) h = hash_combine(h, ground_name_hash(atom));
  return h;
}

// Whether the two states' fluents outside `left_out` are the same fluents with `same(fluent, a, b)` values.
template <typename Same>
bool same_fluents(const State& s, const State& t, const std::set<std::string>& left_out, Same same) {
  auto a = s.fluents.begin(), b = t.fluents.begin();
  for (;;) {
    while (a != s.fluents.end() && left_out.contains(a->first.name)) ++a;
    while (b != t.fluents.end() && left_out.contains(b->first.name)) ++b;
    if (a == s.fluents.end() || b == t.fluents.end()) return a == s.fluents.end() && b == t.fluents.end();
    if (!(a->first == b->first) || !same(a->first, a->second, b->second)) return false;
    ++a;
    ++b;
  }
}

}  // namespace auvplan::verify
