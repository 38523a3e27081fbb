#include "planner/state_registry.hpp"

#include <cstring>
#include <stdexcept>

namespace auvplan::planner {

namespace {
inline std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 32);
}
}  // namespace

StateRegistry::StateRegistry(int words, int slots) : words_(words), slots_(slots), table_(1024, kEmpty) {}

std::uint64_t StateRegistry::hash(const Word* bits, const double* values) const {
  std::uint64_t h = 0x12345678ULL;
  for (int i = 0; i < words_; ++i) h = mix(h, bits[i]);
  for (int i = 0; i < slots_; ++i) {
    std::uint64_t x;
    std::memcpy(&x, values + i, sizeof x);
    h = mix(h, x);
  }
  return h;
}

bool StateRegistry::equal(StateId id, const Word* bits, const double* values) const {
  const StateView s = get(id);
  return std::memcmp(s.bits, bits, sizeof(Word) * words_) == 0 &&
         (slots_ == 0 || std::memcmp(s.values, values, sizeof(double) * slots_) == 0);
}

void StateRegistry::grow() {
  std::vector<StateId> t(table_.size() * 2, kEmpty);
  const std::size_t mask = t.size() - 1;
  for (StateId id = 0; id < hashes_.size(); ++id) {
    std::size_t i = hashes_[id] & mask;
    while (t[i] != kEmpty) i = (i + 1) & mask;
    t[i] = id;
  }
  table_ = std::move(t);
}

std::pair<StateId, bool> StateRegistry::insert(const Word* bits, const double* values) {
  const std::uint64_t h = hash(bits, values);
  const std::size_t mask = table_.size() - 1;
  std::size_t i = h & mask;
  while (table_[i] != kEmpty) {
    const StateId id = table_[i];
    if (hashes_[id] == h && equal(id, bits, values)) return {id, false};
    i = (i + 1) & mask;
  }
  if (hashes_.size() >= kEmpty - 1) throw std::length_error("state registry full");
  const auto id = static_cast<StateId>(hashes_.size());
  table_[i] = id;
  hashes_.push_back(h);
  bits_.insert(bits_.end(), bits, bits + words_);
  if (slots_ > 0) values_.insert(values_.end(), values, values + slots_);
  if (hashes_.size() * 10 > table_.size() * 7) grow();
  return {id, true};
}

bool StateRegistry::contains(const Word* bits, const double* values) const {
  const std::uint64_t h = hash(bits, values);
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = h & mask; table_[i] != kEmpty; i = (i + 1) & mask) {
    const StateId id = table_[i];
    if (hashes_[id] == h && equal(id, bits, values)) return true;
  }
  return false;
}

MemoryUse StateRegistry::memory(std::size_t max_new) const {
  MemoryUse use = vector_use(bits_, max_new * words_, words_);
  use += vector_use(values_, max_new * slots_, slots_);
  use += vector_use(hashes_, max_new);
  // The table is filled when allocated: a growth (at a load above 0.7) holds the old one and the new, twice as large.
  use.held += table_.capacity() * sizeof(StateId);
  std::size_t before = table_.size(), after = table_.size();
  while ((hashes_.size() + max_new) * 10 > after * 7) {
    before = after;
    after *= 2;
  }
  if (after > table_.size()) use.growth += (before + after - table_.size()) * sizeof(StateId);
  return use;
}

}  // namespace auvplan::planner
