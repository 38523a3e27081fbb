#pragma once
// Duplicate detection: every distinct search state (bitset words + numeric values) is stored once, packed in flat
// arrays, and identified by a dense 32-bit id. Open addressing over the ids; values compare bitwise.
#include <cstdint>
#include <utility>
#include <vector>

#include "planner/compiled_task.hpp"
#include "planner/plan.hpp"

namespace auvplan::planner {

using StateId = std::uint32_t;

struct StateView {
  const Word* bits;
  const double* values;
};

class StateRegistry {
public:
  StateRegistry(int words, int slots);

  // The id of the state, inserting it if new; second is true when inserted.
  std::pair<StateId, bool> insert(const Word* bits, const double* values);
  // Whether the state is stored (nothing inserted).
  bool contains(const Word* bits, const double* values) const;
  StateView get(StateId id) const {
    return {bits_.data() + static_cast<std::size_t>(id) * words_, values_.data() + static_cast<std::size_t>(id) * slots_};
  }
  std::size_t size() const { return hashes_.size(); }
  // The memory held (bytes): the capacity of its arrays.
  std::size_t bytes() const { return memory(0).held; }
  // That, and the growth of its arrays (plan.hpp) if at most `max_new` states are inserted before the next check.
  MemoryUse memory(std::size_t max_new) const;

private:
  std::uint64_t hash(const Word* bits, const double* values) const;
  bool equal(StateId id, const Word* bits, const double* values) const;
  void grow();

  int words_, slots_;
  std::vector<Word> bits_;
  std::vector<double> values_;
  std::vector<std::uint64_t> hashes_;
  std::vector<StateId> table_;  // kEmpty or an id
  static constexpr StateId kEmpty = 0xffffffffU;
};

}  // namespace auvplan::planner
