#pragma once
// One best-first search over the compiled task: f = g_weight * g + h_weight * h. Greedy best-first is
// (0, 1), weighted A* (1, w), A* (1, 1). Duplicate states are detected; a cheaper path to a known state updates it
// and reopens it (when costs are monotone). Goal states are recognised when generated; every plan cheaper than the
// incumbent is reported through the callback. With monotone costs, paths with g (+ h when the heuristic is
// admissible) >= the incumbent cost are pruned, so an exhausted search proves the incumbent optimal.
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "planner/heuristic.hpp"
#include "planner/numeric_dominance.hpp"
#include "planner/plan.hpp"
#include "planner/proof_log.hpp"

namespace auvplan::planner {

struct BestFirstOptions {
  double g_weight = 1.0;
  double h_weight = 1.0;
  bool stop_at_first = false;
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();  // this search's own cap (NodeLimit)
  std::optional<double> incumbent;  // metric value of the best known plan: only better plans are wanted
  bool prune_with_h = false;        // also prune g + h >= bound (only sound for an admissible heuristic)
  // Search from the state these steps reach from the initial state (their cost counted in g); every plan found
  // starts with them. Exhausting such a search proves nothing about the task, only about plans with this prefix.
  std::vector<int> prefix;
  // When set (and enabled), a new state dominated by a known one with no greater g is not kept, and a new state
  // closes the open states it dominates (numeric_dominance.hpp): sound for the optimality proof.
  const NumericDominance* dominance = nullptr;
  // How many of the latest states with the same key a new state is compared with (the check is optional: fewer
  // comparisons only prune less).
  std::size_t dominance_window = 64;
  // When set: at exhaustion, the expanded states for an optimality certificate (proof_log.hpp). Only a blind search
  // from the initial state logs (complete = true); dominance pruning is allowed (the checker justifies each pruned
  // state by a dominating expanded one). The log costs nothing during the search: it is read from the search's own
  // nodes at the end.
  ProofLog* proof_log = nullptr;
};

struct BestFirstOutcome {
  enum class End { Exhausted, FirstPlan, Timeout, Memory, NodeLimit };
  End end = End::Exhausted;
  std::optional<Plan> best;  // the best plan this search found (cost < the initial bound)
  // A* from the initial state with an admissible heuristic and monotone costs, stopped before it exhausted its space
  // (a limit or its cap): a lower bound, in g, on every plan cheaper than the incumbent: the least g + h in the open
  // list (and of the state whose expansion the limit interrupted). The optimum is >= min(incumbent, this).
  std::optional<double> lower_bound_g;
};

BestFirstOutcome best_first_search(const CompiledTask& task, Heuristic& heuristic, const BestFirstOptions& options,
                                   Budget& budget, const PlanCallback& on_plan);

}  // namespace auvplan::planner
