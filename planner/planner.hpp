#pragma once
// The planner entry point: runs one algorithm, or the anytime schedule
//   greedy best-first (first plan) -> restarting weighted A* with decreasing weights, pruned by the incumbent ->
//   A* with an admissible heuristic pruned by the incumbent (each plan of the first two improved by local search),
// and reports every improved plan through the callback. A plan is flagged optimal only when a search with monotone
// costs exhausted the space under the incumbent's cost with admissible pruning (or, for non-monotone costs over a
// metric held entirely in the state, when every reachable state was enumerated).
#include <string>
#include <vector>

#include "planner/plan.hpp"

namespace auvplan::planner {

enum class Algorithm { Greedy, WeightedAStar, AStar, Anytime };

struct PlannerOptions {
  Algorithm algorithm = Algorithm::Anytime;
  std::string heuristic = "hadd";             // guides greedy and weighted A*; A* when algorithm == AStar
  std::string admissible_heuristic = "oc";    // the final, proving phase of Anytime
  std::string restart_heuristic;              // Anytime's restarting weighted A* phases ("" = heuristic)
  double weight = 2.0;                        // WeightedAStar
  std::vector<double> anytime_weights = {3.0, 1.5};
  // Each restart gives up after this many expansions (the proving phase follows): on small tasks a restart that
  // cannot find a better plan would otherwise exhaust the space with the cheap but weak guide.
  std::uint64_t restart_max_expansions = 5000;
  // Anytime: every plan a greedy or restart phase finds is first improved by plan-space local search
  // (plan_improvement.hpp) before the next phase is pruned by it.
  bool improve_plans = true;
  SearchLimits limits;
  PlanCallback on_plan;
};

// Throws model::InputError for an unknown heuristic or an inadmissible one where optimality is required.
SearchResult solve(const CompiledTask& task, const PlannerOptions& options);

}  // namespace auvplan::planner
