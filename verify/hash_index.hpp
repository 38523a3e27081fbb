#pragma once
// A multimap from 64-bit hashes to state numbers for the certificate checker, filled once and then only read: the
// entries are sorted by hash into one array and the distinct hashes go into an open-addressing table of ranges.
// Against an unordered_map of vectors (one node and one vector per hash) it needs no allocation per entry and reads
// one cache line per lookup, and then the values, which at a million states is most of the lookup time.
#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "verify/large_array.hpp"

namespace auvplan::verify {

class HashIndex {
 public:
  // Room for `n` add()s (a hint: more still fit).
  void reserve(std::size_t n) { entries_.reserve(n); }
  void add(std::uint64_t hash, std::uint32_t value) {
    if (!entries_.empty() && value < entries_.back().second) ascending_ = false;
    entries_.emplace_back(hash, value);
  }

  // After the last add(): builds the table.
  void freeze() {
    // Values added in ascending order (the checker's state numbers): sorting the pairs puts each hash's values in
    // the order added, without the buffer std::stable_sort allocates.
    if (ascending_) {
      std::sort(entries_.begin(), entries_.end());
    } else {
      std::stable_sort(entries_.begin(), entries_.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
    }
    values_.resize(entries_.size());
    std::size_t distinct = 0;
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      values_[i] = entries_[i].second;
      distinct += i == 0 || entries_[i].first != entries_[i - 1].first ? 1 : 0;
    }
    std::size_t capacity = 16;  // a slot per distinct hash, at most half full
    while (capacity < 2 * distinct) capacity *= 2;
    mask_ = capacity - 1;
    slots_.assign(capacity, Slot{});
    for (std::size_t i = 0; i < entries_.size();) {
      std::size_t j = i;
      while (j < entries_.size() && entries_[j].first == entries_[i].first) ++j;
      std::size_t slot = mix(entries_[i].first) & mask_;
      while (slots_[slot].end != 0) slot = (slot + 1) & mask_;
      slots_[slot] = Slot{entries_[i].first, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)};
      i = j;
    }
    entries_.clear();
    entries_.shrink_to_fit();
  }

  // After freeze(): reorders each hash's values by `less` (find() then returns them in that order).
  template <typename Less>
  void sort_each(Less less) {
    for (const Slot& s : slots_)
      if (s.end != 0) std::sort(values_.begin() + s.first, values_.begin() + s.end, less);
  }

  // Asks the processor to fetch the slot a find(hash) starts at.
  void prefetch(std::uint64_t hash) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[mix(hash) & mask_]);
  }

  // Every value, grouped by hash: find() returns a range of this array (for arrays laid out in the same order).
  const LargeVector<std::uint32_t>& values() const { return values_; }

  // The values added with `hash`, in the order added.
  std::span<const std::uint32_t> find(std::uint64_t hash) const {
    if (slots_.empty()) return {};
    for (std::size_t slot = mix(hash) & mask_; slots_[slot].end != 0; slot = (slot + 1) & mask_) {
      const Slot& s = slots_[slot];
      if (s.key == hash) return {values_.data() + s.first, static_cast<std::size_t>(s.end - s.first)};
    }
    return {};
  }

 private:
  // The slot from all bits of the hash (splitmix64's finaliser).
  static std::uint64_t mix(std::uint64_t h) {
    h ^= h >> 30;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 27;
    h *= 0x94d049bb133111ebULL;
    return h ^ (h >> 31);
  }

  LargeVector<std::pair<std::uint64_t, std::uint32_t>> entries_;
  // A distinct hash and its values [first, end) in values_; end 0: an empty slot. One cache line holds four.
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t first = 0;
    std::uint32_t end = 0;
  };
  LargeVector<Slot> slots_;
  LargeVector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  bool ascending_ = true;  // every add()'s value >= the one before
};

}  // namespace auvplan::verify
