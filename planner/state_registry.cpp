#include "planner/state_registry.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "planner/varint.hpp"

namespace auvplan::planner {

namespace {
inline std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 32);
}

constexpr std::size_t kFirstBlock = 4096, kLastBlock = std::size_t{1} << 20;  // bytes of the rows' blocks
constexpr std::size_t kValueBytes = 1 + sizeof(double);                       // a value stored as it is

// A row's value: its dictionary index + 1 as a varint, or 0 (the escape) and the value as it is.
inline std::uint64_t bits_of(double v) {
  std::uint64_t x;
  std::memcpy(&x, &v, sizeof x);
  return x;
}
}  // namespace

std::uint32_t StateRegistry::Dictionary::code(std::uint64_t value) {
  if (table.empty()) table.assign(16, 0);
  std::size_t mask = table.size() - 1, i = mix(0, value) & mask;
  for (; table[i] != 0; i = (i + 1) & mask)
    if (values[table[i] - 1] == value) return table[i] - 1;
  if (values.size() >= kMaxCodes) return kMaxCodes;
  const auto c = static_cast<std::uint32_t>(values.size());
  values.push_back(value);
  table[i] = c + 1;
  if (values.size() * 2 > table.size()) {
    std::vector<std::uint32_t> t(table.size() * 2, 0);
    mask = t.size() - 1;
    for (std::uint32_t k = 0; k < values.size(); ++k) {
      std::size_t j = mix(0, values[k]) & mask;
      while (t[j] != 0) j = (j + 1) & mask;
      t[j] = k + 1;
    }
    table = std::move(t);
  }
  return c;
}

MemoryUse StateRegistry::Dictionary::memory(std::size_t max_new) const {
  const std::size_t n = std::min<std::size_t>(max_new, kMaxCodes - values.size());
  MemoryUse use = vector_use(values, n);
  use.held += table.capacity() * sizeof(std::uint32_t);
  // The table is filled when allocated (16 entries at the first value): a growth holds the old one and the new.
  const std::size_t size = table.size();
  std::size_t before = size, after = size;
  if (n > 0 && after == 0) after = 16;
  while ((values.size() + n) * 2 > after) {
    before = after;
    after *= 2;
  }
  if (after > size) use.growth += (before + after - size) * sizeof(std::uint32_t);
  return use;
}

StateRegistry::StateRegistry(int words, int slots)
    : words_(words),
      slots_(slots),
      max_row_(kValueBytes * static_cast<std::size_t>(words + slots)),
      dictionaries_(static_cast<std::size_t>(words + slots)),
      table_(1024, kEmpty),
      scratch_(max_row_) {}

std::size_t StateRegistry::block_capacity(std::size_t index) const {
  const std::size_t grown = index >= 8 ? kLastBlock : std::min(kFirstBlock << index, kLastBlock);
  return std::max({grown, max_row_, std::size_t{1}});
}

std::uint64_t StateRegistry::hash(const Word* bits, const double* values) const {
  std::uint64_t h = 0x12345678ULL;
  for (int i = 0; i < words_; ++i) h = mix(h, bits[i]);
  for (int i = 0; i < slots_; ++i) h = mix(h, bits_of(values[i]));
  return h;
}

const std::uint8_t* StateRegistry::decode(int k, const std::uint8_t* p, std::uint64_t& x) const {
  std::uint32_t c;
  p = get_varint(p, c);
  if (c == 0) {
    std::memcpy(&x, p, sizeof x);
    return p + sizeof x;
  }
  x = dictionaries_[static_cast<std::size_t>(k)].values[c - 1];
  return p;
}

bool StateRegistry::equal(StateId id, const Word* bits, const double* values) const {
  const std::uint8_t* p = row(id);
  std::uint64_t x;
  for (int i = 0; i < words_; ++i) {
    p = decode(i, p, x);
    if (x != bits[i]) return false;
  }
  for (int i = 0; i < slots_; ++i) {
    p = decode(words_ + i, p, x);
    if (x != bits_of(values[i])) return false;
  }
  return true;
}

StateView StateRegistry::read(StateId id, StateBuffer& out) const {
  out.bits.resize(static_cast<std::size_t>(words_));
  out.values.resize(static_cast<std::size_t>(slots_));
  const std::uint8_t* p = row(id);
  std::uint64_t x;
  for (int i = 0; i < words_; ++i) {
    p = decode(i, p, x);
    out.bits[static_cast<std::size_t>(i)] = x;
  }
  for (int i = 0; i < slots_; ++i) {
    p = decode(words_ + i, p, x);
    std::memcpy(&out.values[static_cast<std::size_t>(i)], &x, sizeof x);
  }
  return out.view();
}

std::size_t StateRegistry::find(std::uint64_t h, const Word* bits, const double* values) const {
  const std::uint64_t h32 = h & 0xffffffffU;
  const std::size_t mask = table_.size() - 1;
  std::size_t i = h32 & mask;
  for (; table_[i] != kEmpty; i = (i + 1) & mask) {
    const std::uint64_t e = table_[i];
    if ((e >> 32) == h32 && equal(static_cast<StateId>(e & 0xffffffffU), bits, values)) return i;
  }
  return i;
}

void StateRegistry::grow_table() {
  std::vector<std::uint64_t> t(table_.size() * 2, kEmpty);
  const std::size_t mask = t.size() - 1;
  for (const std::uint64_t e : table_) {
    if (e == kEmpty) continue;
    std::size_t i = (e >> 32) & mask;
    while (t[i] != kEmpty) i = (i + 1) & mask;
    t[i] = e;
  }
  table_ = std::move(t);
}

std::pair<StateId, bool> StateRegistry::insert(const Word* bits, const double* values) {
  const std::uint64_t h = hash(bits, values);
  const std::size_t i = find(h, bits, values);
  if (table_[i] != kEmpty) return {static_cast<StateId>(table_[i] & 0xffffffffU), false};
  if (rows_.size() >= kNoId) throw std::length_error("state registry full");
  // Encode the row, then place it in the last block, or a new one where it does not fit.
  std::uint8_t* p = scratch_.data();
  for (int k = 0; k < words_ + slots_; ++k) {
    const std::uint64_t x = k < words_ ? bits[k] : bits_of(values[k - words_]);
    const std::uint32_t c = dictionaries_[static_cast<std::size_t>(k)].code(x);
    if (c < kMaxCodes) {
      p = put_varint(p, c + 1);
    } else {
      *p++ = 0;
      std::memcpy(p, &x, sizeof x);
      p += sizeof x;
    }
  }
  const auto length = static_cast<std::size_t>(p - scratch_.data());
  if (blocks_.empty() || blocks_.back().capacity() - blocks_.back().size() < length) {
    blocks_.emplace_back();
    blocks_.back().reserve(block_capacity(blocks_.size() - 1));
  }
  std::vector<std::uint8_t>& block = blocks_.back();
  rows_.push_back((static_cast<std::uint64_t>(blocks_.size() - 1) << 32) | block.size());
  block.insert(block.end(), scratch_.data(), p);
  const auto id = static_cast<StateId>(rows_.size() - 1);
  table_[i] = ((h & 0xffffffffU) << 32) | id;
  if (rows_.size() * 10 > table_.size() * 7) grow_table();
  return {id, true};
}

bool StateRegistry::contains(const Word* bits, const double* values) const {
  return table_[find(hash(bits, values), bits, values)] != kEmpty;
}

MemoryUse StateRegistry::memory(std::size_t max_new) const {
  MemoryUse use = rows_.memory(max_new);
  for (const Dictionary& d : dictionaries_) use += d.memory(max_new);
  use.held += dictionaries_.capacity() * sizeof(Dictionary) + scratch_.capacity();
  // The rows' blocks: at least (room / longest row) more fit in the last one, then new blocks, reserved in full.
  for (const auto& block : blocks_) use.held += block.capacity();
  use.held += blocks_.capacity() * sizeof(std::vector<std::uint8_t>);
  const std::size_t longest = std::max<std::size_t>(max_row_, 1);
  std::size_t left = max_new, new_blocks = 0;
  if (!blocks_.empty()) left -= std::min(left, (blocks_.back().capacity() - blocks_.back().size()) / longest);
  while (left > 0) {
    const std::size_t capacity = block_capacity(blocks_.size() + new_blocks);
    use.growth += capacity;
    left -= std::min(left, capacity / longest);
    ++new_blocks;
  }
  use.growth += vector_use(blocks_, new_blocks).growth;
  // The table is filled when allocated: a growth (at a load above 0.7) holds the old one and the new, twice as large.
  use.held += table_.capacity() * sizeof(std::uint64_t);
  std::size_t before = table_.size(), after = table_.size();
  while ((rows_.size() + max_new) * 10 > after * 7) {
    before = after;
    after *= 2;
  }
  if (after > table_.size()) use.growth += (before + after - table_.size()) * sizeof(std::uint64_t);
  return use;
}

}  // namespace auvplan::planner
