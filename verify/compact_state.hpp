#pragma once
// Validator states stored compactly for the certificate checker: atoms and fluent names interned as numbers, so a
// certificate of a million states holds a few hundred bytes per state instead of the validator's sets of names.
// Equal states have equal compact forms: atoms and fluents are listed by ascending id.
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "verify/approx_order.hpp"
#include "verify/rational.hpp"
#include "verify/state.hpp"

namespace auvplan::verify {

struct CompactState {
  std::vector<std::uint32_t> atoms;             // the true non-static atoms' ids, ascending
  std::vector<std::uint32_t> fluents;           // the non-static fluents' ids, ascending
  std::vector<std::optional<Rational>> values;  // their values
  std::vector<double> approx;                   // their doubles (approx_order.hpp), NaN for undefined
  // The doubles follow from the values (and NaN != NaN), so they are left out.
  friend bool operator==(const CompactState& a, const CompactState& b) {
    return a.atoms == b.atoms && a.fluents == b.fluents && a.values == b.values;
  }
};

class StateInterner {
 public:
  // The statics every expanded state shares (those of the initial state).
  explicit StateInterner(std::shared_ptr<const Facts> statics) : statics_(std::move(statics)) {}
  CompactState compact(const State& s);
  State expand(const CompactState& c) const;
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
