#pragma once
// Validator states stored compactly for the certificate checker: atoms and fluent names interned as numbers, so a
// certificate of a million states holds a few hundred bytes per state instead of the validator's sets of names.
// Equal states have equal compact forms: atoms and fluents are listed by ascending id. A StateStore keeps many of
// them in a few flat arrays (no allocation per state); CompactStateRef reads one of either kind.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "verify/approx_order.hpp"
#include "verify/large_array.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

// A read-only view of one compact state (a CompactState's or a StateStore's entries); valid while they are.
struct CompactStateRef {
  std::span<const std::uint32_t> atoms;
  std::span<const std::uint32_t> fluents;
  std::span<const std::optional<Rational>> values;
  std::span<const double> approx;
};

struct CompactState {
  std::vector<std::uint32_t> atoms;             // the true non-static atoms' ids, ascending
  std::vector<std::uint32_t> fluents;           // the non-static fluents' ids, ascending
  std::vector<std::optional<Rational>> values;  // their values
  std::vector<double> approx;                   // their doubles (approx_order.hpp), NaN for undefined
  CompactStateRef ref() const { return {atoms, fluents, values, approx}; }
  // A copy of `s`, reusing this state's storage.
  void assign(const CompactStateRef& s) {
    atoms.assign(s.atoms.begin(), s.atoms.end());
    fluents.assign(s.fluents.begin(), s.fluents.end());
    values.assign(s.values.begin(), s.values.end());
    approx.assign(s.approx.begin(), s.approx.end());
  }
  // The doubles follow from the values (and NaN != NaN), so they are left out (same_state, below).
  friend bool operator==(const CompactState& a, const CompactState& b);
};

// Compact states appended one after another into flat arrays, read back by number: against a vector of
// CompactStates (four heap blocks a state) no allocation per state, about half the memory at a million states.
class StateStore {
 public:
  // Room for `states` states of `atoms` atoms and `fluents` fluents each (a hint: more still fit).
  void reserve(std::size_t states, std::size_t atoms, std::size_t fluents);
  // Appends a copy of `s` as state number size(); invalidates the refs operator[] returned.
  void add(const CompactStateRef& s);
  std::size_t size() const { return atom_end_.size(); }
  CompactStateRef operator[](std::size_t i) const {
    const std::size_t a = i == 0 ? 0 : atom_end_[i - 1], f = i == 0 ? 0 : fluent_end_[i - 1];
    const std::size_t fn = fluent_end_[i] - f;
    return {{atoms_.data() + a, atom_end_[i] - a},
            {fluents_.data() + f, fn},
            {values_.data() + f, fn},
            {approx_.data() + f, fn}};
  }

 private:
  LargeVector<std::uint32_t> atoms_, fluents_;
  LargeVector<std::optional<Rational>> values_;
  LargeVector<double> approx_;
  LargeVector<std::uint64_t> atom_end_, fluent_end_;  // per state, the end of its entries
};

// Exact equality of two compact states (their doubles follow from the values).
inline bool same_state(const CompactStateRef& a, const CompactStateRef& b) {
  return std::ranges::equal(a.atoms, b.atoms) && std::ranges::equal(a.fluents, b.fluents) &&
         std::ranges::equal(a.values, b.values);
}

inline bool operator==(const CompactState& a, const CompactState& b) {
  return same_state(a.ref(), b.ref());
}

class StateInterner {
 public:
  // The statics every expanded state shares (those of the initial state).
  explicit StateInterner(std::shared_ptr<const Facts> statics) : statics_(std::move(statics)) {}
  CompactState compact(const State& s);
  State expand(const CompactStateRef& c) const;
  const GroundName& fluent(std::uint32_t id) const { return fluent_names_[id]; }
  std::size_t fluent_count() const { return fluent_names_.size(); }
  std::size_t atom_count() const { return atom_names_.size(); }
  // The id of an atom or a fluent, interned on first use.
  std::uint32_t atom_id(const GroundName& atom) { return id(atom, atom_ids_, atom_names_); }
  std::uint32_t fluent_id(const GroundName& fluent) { return id(fluent, fluent_ids_, fluent_names_); }

 private:
  struct NameHash {
    std::size_t operator()(const GroundName& g) const;
  };
  std::uint32_t id(const GroundName& name, std::unordered_map<GroundName, std::uint32_t, NameHash>& ids,
                   std::vector<GroundName>& names);
  std::unordered_map<GroundName, std::uint32_t, NameHash> atom_ids_, fluent_ids_;
  std::vector<GroundName> atom_names_, fluent_names_;
  std::shared_ptr<const Facts> statics_;
};

}  // namespace auvplan::verify
