#pragma once
// Plans, search limits and results.
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

// A sequence of ground action ids (indices into GroundTask::actions) and its metric value (plan length without
// metric).
struct Plan {
  std::vector<int> actions;
  double cost = 0.0;
  friend bool operator==(const Plan&, const Plan&) = default;
};

using PlanCallback = std::function<void(const Plan&)>;

// The metric value of the plan, or nullopt if some action is inapplicable or the goal does not hold at the end.
std::optional<double> replay(const CompiledTask& task, std::span<const int> actions);

struct SearchLimits {
  double time_limit_s = std::numeric_limits<double>::infinity();
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();
  std::size_t memory_limit_bytes = std::size_t{2} << 30;  // closed + open lists: their capacity and next growth
  // Optional bound on the whole process (the caller's --memory-limit): `resident_bytes` reports the memory it holds
  // (RSS); a search stops while that plus its own next growth still fits under process_memory_limit_bytes. Without it
  // only the search's own lists are bounded, and the grounding, the heuristics and the caller's data are not counted.
  std::function<std::size_t()> resident_bytes;
  std::size_t process_memory_limit_bytes = std::numeric_limits<std::size_t>::max();
};

enum class SearchStatus { Solved, Unsolvable, Timeout, Memory, NodeLimit };
std::string_view to_string(SearchStatus s);

struct SearchResult {
  SearchStatus status = SearchStatus::Unsolvable;
  std::optional<Plan> plan;  // the best plan found (set iff status == Solved)
  bool optimal = false;      // the plan is proven optimal (search space exhausted under its cost)
  // Not optimal: the best lower bound on the metric of every plan that an admissible A* from the initial state
  // proved before it stopped (its least open g + h, capped by the plan's cost); nullopt when none ran.
  std::optional<double> lower_bound;
  // Why the search stopped (Solved when it ended normally: exhausted, or first plan wanted).
  SearchStatus stopped = SearchStatus::Solved;
  // PlannerOptions::fallback_plan reached the goal when replayed; the first plan was it (the first-plan search found
  // none in its share of the time).
  bool fallback_valid = false;
  bool fallback_used = false;
  std::uint64_t expanded = 0, generated = 0;
  std::uint64_t dominance_pruned = 0;  // states dropped or closed as dominated (numeric_dominance.hpp)
  std::size_t peak_bytes = 0;
  // The states the registries held at the memory check that saw the most (every phase's and engine's together), and
  // the registries' bytes then: memory per stored state.
  std::uint64_t states = 0;
  std::size_t state_bytes = 0;
  double time_s = 0.0;
};

// The memory of a search's containers: `held`, their capacity in bytes (an upper bound on what they keep resident),
// and `growth`, the most that their growth before the next memory check may add to the memory the process holds: the
// elements written, and for a container that may reallocate, its new buffer while the old one is still held (a full
// std::vector doubles: old + new is three times its capacity at the peak, the old one freed after).
struct MemoryUse {
  std::size_t held = 0, growth = 0;
  MemoryUse& operator+=(const MemoryUse& o) {
    held += o.held;
    growth += o.growth;
    return *this;
  }
};

// A vector of `size` elements of `element_bytes` in `capacity` that receives at most `max_new` more elements before
// the next check, in pieces of at most `piece` elements (an insert of a range): a full vector grows to twice its
// capacity (libstdc++: size + max(size, piece)), repeatedly if one doubling does not make room for all of them.
MemoryUse vector_use(std::size_t size, std::size_t capacity, std::size_t element_bytes, std::size_t max_new,
                     std::size_t piece = 1);
template <class T>
MemoryUse vector_use(const std::vector<T>& v, std::size_t max_new, std::size_t piece = 1) {
  return vector_use(v.size(), v.capacity(), sizeof(T), max_new, piece);
}

// The shared resource budget of one planner run (possibly several search phases).
class Budget {
 public:
  explicit Budget(const SearchLimits& limits);
  double elapsed_s() const;
  // An improvement phase of the anytime planner runs under a share of the time left (of the enclosing phase, if
  // any), so that the proving search keeps the rest: out_of_time() is true at the end of the phase (or of the run),
  // out_of_total_time() only at the end of the run. Without a time limit a phase is bounded only by its own work.
  // begin_phase returns the enclosing phase's deadline, which end_phase restores.
  using TimePoint = std::chrono::steady_clock::time_point;
  TimePoint begin_phase(double share_of_time_left);
  void end_phase(TimePoint enclosing) { phase_deadline_ = enclosing; }
  bool out_of_time() const { return std::chrono::steady_clock::now() >= std::min(deadline_, phase_deadline_); }
  bool out_of_total_time() const { return std::chrono::steady_clock::now() >= deadline_; }
  // Until the end of the phase (or of the run); +infinity without a time limit.
  double seconds_left() const;
  bool out_of_expansions() const { return expanded >= limits_.max_expansions; }
  // Whether the search's containers could pass the limits before the next check: what they hold plus their growth
  // against memory_limit_bytes, and the memory the process holds now plus that growth against the process bound.
  bool out_of_memory(const MemoryUse& use) const;
  std::uint64_t expanded = 0, generated = 0, dominance_pruned = 0;
  std::size_t peak_bytes = 0;
  // The most states the searches' registries held at a memory check, and their bytes then (SearchResult::states).
  void note_states(std::uint64_t stored, std::size_t bytes) {
    if (stored < states) return;
    states = stored;
    state_bytes = bytes;
  }
  std::uint64_t states = 0;
  std::size_t state_bytes = 0;

 private:
  SearchLimits limits_;
  std::chrono::steady_clock::time_point start_, deadline_;
  std::chrono::steady_clock::time_point phase_deadline_ = std::chrono::steady_clock::time_point::max();
};

// Scope of one improvement phase (Budget::begin_phase / end_phase).
class BudgetPhase {
 public:
  BudgetPhase(Budget& budget, double share_of_time_left)
      : budget_(budget), enclosing_(budget.begin_phase(share_of_time_left)) {}
  ~BudgetPhase() { budget_.end_phase(enclosing_); }
  BudgetPhase(const BudgetPhase&) = delete;
  BudgetPhase& operator=(const BudgetPhase&) = delete;

 private:
  Budget& budget_;
  Budget::TimePoint enclosing_;
};

}  // namespace auvplan::planner
