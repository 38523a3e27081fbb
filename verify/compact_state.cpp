#include "verify/compact_state.hpp"

#include <algorithm>
#include <utility>

#include "verify/state_hash.hpp"

namespace auvplan::verify {

std::size_t StateInterner::NameHash::operator()(const GroundName& g) const {
  return ground_name_hash(g);
}

std::uint32_t StateInterner::id(const GroundName& name, std::unordered_map<GroundName, std::uint32_t, NameHash>& ids,
                                std::vector<GroundName>& names) {
  const auto [it, inserted] = ids.try_emplace(name, static_cast<std::uint32_t>(names.size()));
  if (inserted) names.push_back(name);
  return it->second;
}

CompactState StateInterner::compact(const State& s) {
  CompactState c;
  c.atoms.reserve(s.atoms.size());
  for (const auto& atom : s.atoms) c.atoms.push_back(id(atom, atom_ids_, atom_names_));
  std::sort(c.atoms.begin(), c.atoms.end());
  std::vector<std::pair<std::uint32_t, const std::optional<Rational>*>> fluents;
  fluents.reserve(s.fluents.size());
  for (const auto& [fluent, value] : s.fluents) fluents.emplace_back(id(fluent, fluent_ids_, fluent_names_), &value);
  std::sort(fluents.begin(), fluents.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  c.fluents.reserve(fluents.size());
  c.values.reserve(fluents.size());
  c.approx.reserve(fluents.size());
  for (const auto& [fluent, value] : fluents) {
    c.fluents.push_back(fluent);
    c.values.push_back(*value);
    c.approx.push_back(verify::approx(*value));
  }
  return c;
}

State StateInterner::expand(const CompactStateRef& c) const {
  State s;
  for (std::uint32_t a : c.atoms) s.atoms.insert(atom_names_[a]);
  for (std::size_t k = 0; k < c.fluents.size(); ++k) s.fluents.emplace(fluent_names_[c.fluents[k]], c.values[k]);
  s.statics = statics_;
  return s;
}

void StateStore::reserve(std::size_t states, std::size_t atoms, std::size_t fluents) {
  atoms_.reserve(states * atoms);
  fluents_.reserve(states * fluents);
  values_.reserve(states * fluents);
  approx_.reserve(states * fluents);
  atom_end_.reserve(states);
  fluent_end_.reserve(states);
}

void StateStore::add(const CompactStateRef& s) {
  atoms_.insert(atoms_.end(), s.atoms.begin(), s.atoms.end());
  fluents_.insert(fluents_.end(), s.fluents.begin(), s.fluents.end());
  values_.insert(values_.end(), s.values.begin(), s.values.end());
  approx_.insert(approx_.end(), s.approx.begin(), s.approx.end());
  atom_end_.push_back(atoms_.size());
  fluent_end_.push_back(fluents_.size());
}

}  // namespace auvplan::verify
