#pragma once
// Numeric dominance pruning (in the spirit of Torralba and Hoffmann's simulation-based dominance, restricted to the
// simplest relation a numeric task admits): each numeric state slot gets a direction,
//   Less  (a lower value is never worse: every condition is non-increasing in it, every cost non-decreasing),
//   More  (the mirror image), or Equal (no claim: the values must be the same),
// and a state t dominates s when both have the same propositions and Equal slots, every Less slot of t is <= s's,
// every More slot >= s's. The directions are kept only where each effect preserves the order (the new value of a
// Less/More slot is monotone in the right sense in every slot it reads, an Equal slot reads no ordered one), so by
// induction every plan from s is applicable from t, ends in a goal state from t and costs no more step by step.
// A search may therefore drop a state s dominated by a known state t with g(t) <= g(s) without losing any plan
// cheaper than the best one through t: optimality proofs stay sound (tests/planner/numeric_dominance_test.cpp checks
// them against search without pruning). The analysis reads the compiled programs only: the planner knows no AUVs;
// on the survey domain it finds total_uncertainty and total_data Less, total_width More.
#include <cstdint>
#include <string>
#include <vector>

#include "planner/compiled_task.hpp"

namespace auvplan::planner {

class NumericDominance {
 public:
  enum class Direction : std::uint8_t { Equal, Less, More };

  explicit NumericDominance(const CompiledTask& task);

  // False when no slot is ordered, or the costs are not monotone (g would not bound the rest of a plan's cost).
  bool enabled() const { return enabled_; }
  Direction direction(int slot) const { return directions_[static_cast<std::size_t>(slot)]; }
  // The ordered slots, by name, for the reports ("total_uncertainty less, total_width more").
  std::string describe(const CompiledTask& task) const;

  // Hash of what must be equal between a dominating and a dominated state (propositions, Equal slots).
  std::uint64_t key(const Word* bits, const double* values) const;
  // Whether t dominates s (the states' g-values are the caller's to compare).
  bool dominates(const Word* t_bits, const double* t_values, const Word* s_bits, const double* s_values) const;

 private:
  int words_ = 0;
  bool enabled_ = false;
  std::vector<Direction> directions_;
  std::vector<int> equal_slots_, ordered_slots_;
};

}  // namespace auvplan::planner
