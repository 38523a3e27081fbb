#pragma once
// Duplicate detection: every distinct search state (bitset words + numeric values) is stored once, packed, and
// identified by a dense 32-bit id (in order of insertion). A state's row holds each of its bitset words and numeric
// values as a short code: its index in that word's or slot's dictionary of the 64-bit patterns seen there (a varint,
// 1-3 bytes), or where the dictionary is full, the pattern itself (9 bytes). Rows lie in blocks of at most 1 MiB, so
// the registry never reallocates what it stores. Open addressing over the ids; values compare bitwise (NaN equals
// itself).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "planner/chunked_vector.hpp"
#include "planner/compiled_task.hpp"
#include "planner/plan.hpp"

namespace auvplan::planner {

using StateId = std::uint32_t;

struct StateView {
  const Word* bits;
  const double* values;
};

// A state's own copy of its words and values (the registry decodes into one).
struct StateBuffer {
  std::vector<Word> bits;
  std::vector<double> values;
  StateView view() const { return {bits.data(), values.data()}; }
};

class StateRegistry {
 public:
  StateRegistry(int words, int slots);

  // The id of the state, inserting it if new; second is true when inserted.
  std::pair<StateId, bool> insert(const Word* bits, const double* values);
  // Whether the state is stored (nothing inserted).
  bool contains(const Word* bits, const double* values) const;
  // Decodes state `id` into `out` (sized here); the view points into `out`.
  StateView read(StateId id, StateBuffer& out) const;
  std::size_t size() const { return rows_.size(); }
  // The memory held (bytes): the capacity of its arrays.
  std::size_t bytes() const { return memory(0).held; }
  // That, and the growth of its arrays (plan.hpp) if at most `max_new` states are inserted before the next check.
  MemoryUse memory(std::size_t max_new) const;

  // Codes per word or slot; a full dictionary leaves new patterns as they are (exposed for the tests).
  static constexpr std::uint32_t kMaxCodes = 1U << 16;

 private:
  // One word's or slot's distinct values (bit patterns) in order of first appearance.
  struct Dictionary {
    std::vector<std::uint64_t> values;  // by code
    std::vector<std::uint32_t> table;   // open addressing: code + 1, or 0 (empty); a power of two, load <= 1/2
    // The value's code, added if new; kMaxCodes when it is new and the dictionary full.
    std::uint32_t code(std::uint64_t value);
    MemoryUse memory(std::size_t max_new) const;
  };
  std::uint64_t hash(const Word* bits, const double* values) const;
  bool equal(StateId id, const Word* bits, const double* values) const;
  // Reads the code of element `k` (a word, then the slots) at `p` into `x`; the position after it.
  const std::uint8_t* decode(int k, const std::uint8_t* p, std::uint64_t& x) const;
  // The table position of the state: its entry, or the empty entry where it goes.
  std::size_t find(std::uint64_t h, const Word* bits, const double* values) const;
  const std::uint8_t* row(StateId id) const {
    const std::uint64_t r = rows_[id];
    return blocks_[r >> 32].data() + (r & 0xffffffffU);
  }
  std::size_t block_capacity(std::size_t index) const;
  void grow_table();

  int words_, slots_;
  std::size_t max_row_;                            // bytes of the longest row: 9 a word or value
  std::vector<Dictionary> dictionaries_;           // the words', then the slots'
  std::vector<std::vector<std::uint8_t>> blocks_;  // rows, each within one block (reserved: never reallocated)
  ChunkedVector<std::uint64_t> rows_;              // per id: (block << 32) | offset of its row
  std::vector<std::uint64_t> table_;               // per entry: (low 32 bits of the hash << 32) | id, or kEmpty
  std::vector<std::uint8_t> scratch_;              // a row being encoded
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr StateId kNoId = 0xffffffffU;
};

// The last decoded states, direct-mapped by id (`Slots` a power of two): decoding a state each time it is needed
// costs more than what the searches do with it (the successors of one parent, a dominance window's comparisons).
template <std::size_t Slots>
class DecodedStateCache {
  static_assert(Slots > 0 && (Slots & (Slots - 1)) == 0);

 public:
  StateView get(const StateRegistry& registry, StateId id) {
    const std::size_t slot = id & (Slots - 1);
    if (ids_[slot] != id) {
      registry.read(id, states_[slot]);
      ids_[slot] = id;
    }
    return states_[slot].view();
  }

 private:
  std::vector<StateId> ids_ = std::vector<StateId>(Slots, 0xffffffffU);
  std::vector<StateBuffer> states_ = std::vector<StateBuffer>(Slots);
};

}  // namespace auvplan::planner
