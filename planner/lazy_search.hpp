#pragma once
// Greedy best-first searches for a first plan, and a portfolio of two of them that share the CPU.
// - Lazy (deferred evaluation) with preferred operators, as in Fast Downward's lazy_greedy / LAMA's first
//   iteration: a successor is queued with its parent's h and only generated and evaluated when it is taken from the
//   queue, so an expansion costs one heuristic evaluation however many actions apply. Successors reached by a
//   preferred operator (an action of the heuristic's relaxed plan applicable in the parent,
//   Heuristic::relaxed_plan_actions) are also queued in a second list; the lists alternate, and the preferred one
//   gets `boost` extra turns whenever a better h is reached. Among equal keys the successors of the newest state
//   come first (in the order of their action ids); successors already visited are not queued.
// - Eager: every successor is evaluated when generated and queued with its own h (newest first among equals); the
//   same order as best_first_search with weights (0, 1).
// Both skip duplicate states (no reopening), recognise a goal when its state is generated and stop at the first plan;
// both are complete, so an exhausted search proves the task unsolvable (a state is pruned only when the relaxation
// proves the goal unreachable from it).
// greedy_portfolio runs an eager and a lazy search in turns, always advancing the one that has used less time so
// far, until one finds a plan: the two fail on different tasks (the eager one where h improves on few successors of
// a node, the lazy one where the branching factor times the cost of h is large), and the portfolio is at most about
// twice as slow as the better of them.
#include <cstdint>
#include <limits>

#include "planner/best_first_search.hpp"

namespace auvplan::planner {

struct GreedyOptions {
  bool preferred_operators = true;  // lazy search; ignored when its heuristic has no relaxed plan
  int boost = 1000;
  std::uint64_t max_expansions = std::numeric_limits<std::uint64_t>::max();  // over both searches
};

// Each ends with FirstPlan (out.best set), Exhausted (unsolvable), Timeout, Memory or NodeLimit.
BestFirstOutcome lazy_greedy_search(const CompiledTask& task, Heuristic& heuristic, const GreedyOptions& options,
                                    Budget& budget, const PlanCallback& on_plan);
BestFirstOutcome eager_greedy_search(const CompiledTask& task, Heuristic& heuristic, const GreedyOptions& options,
                                     Budget& budget, const PlanCallback& on_plan);
// `eager` and `lazy` may be the same object.
BestFirstOutcome greedy_portfolio(const CompiledTask& task, Heuristic& eager, Heuristic& lazy,
                                  const GreedyOptions& options, Budget& budget, const PlanCallback& on_plan);

}  // namespace auvplan::planner
