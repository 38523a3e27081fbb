#pragma once
// The planner entry point: runs one algorithm, or the anytime schedule
//   greedy best-first (first plan) -> a capped attempt of the final A* -> restarting weighted A* with decreasing
//   weights, pruned by the incumbent ->
//   large-neighbourhood search (capped searches below prefixes of the incumbent) ->
//   A* with an admissible heuristic pruned by the incumbent (each plan of the first three improved by local search),
// and reports every improved plan through the callback. A plan is flagged optimal only when a search with monotone
// costs exhausted the space under the incumbent's cost with admissible pruning (or, for non-monotone costs over a
// metric held entirely in the state, when every reachable state was enumerated).
#include <string>
#include <string_view>
#include <vector>

#include "planner/plan.hpp"
#include "planner/proof_log.hpp"

namespace auvplan::planner {

enum class Algorithm { Greedy, WeightedAStar, AStar, Anytime };

struct PlannerOptions {
  Algorithm algorithm = Algorithm::Anytime;
  std::string heuristic = "hadd";           // guides greedy and weighted A*; A* when algorithm == AStar
  std::string admissible_heuristic = "oc";  // the final, proving phase of Anytime
  std::string restart_heuristic;            // Anytime's restarting weighted A* phases ("" = heuristic)
  double weight = 2.0;                      // WeightedAStar
  std::vector<double> anytime_weights = {3.0, 1.5};
  // Each restart gives up after this many expansions (the proving phase follows): on small tasks a restart that
  // cannot find a better plan would otherwise exhaust the space with the cheap but weak guide.
  std::uint64_t restart_max_expansions = 5000;
  // Anytime: every plan a greedy or restart phase finds is first improved by plan-space local search
  // (plan_improvement.hpp) before the next phase is pruned by it.
  bool improve_plans = true;
  // Anytime: after the first (polished) plan and the blind proof below, the proving A* is tried with this many
  // expansions; most small tasks are proven optimal here, before the restarts spend their caps under an already
  // optimal incumbent.
  std::uint64_t early_proof_max_expansions = 1000;
  // Anytime, right after the first plan and before that oc proof: the same proof by blind A* (g pruning and
  // dominance only, a few microseconds per state), capped at this many expansions and a tenth of the time left.
  // Where dominance collapses the space (survey tasks: orders of the legs meet with comparable uncertainty and
  // credit) it proves in milliseconds what the LP-based heuristic needs a second for; elsewhere it costs its cap
  // (about 0.04 s on the 8-leg survey bench). 0: no such phase.
  std::uint64_t blind_proof_max_expansions = 20000;
  // Anytime, after the restarts: large-neighbourhood search around the incumbent. For k = n-1 down to 0, a search
  // from the state after the incumbent's first k steps (f = g + neighbourhood_weight * h, pruned by the incumbent,
  // capped at this many expansions; 0 = no such phase); a better plan is polished and the sweep restarts from its
  // end. Its k = 0 search exhausted proves the incumbent optimal.
  std::uint64_t neighbourhood_max_expansions = 1000;
  std::string neighbourhood_heuristic;  // "" = heuristic
  double neighbourhood_weight = 1.0;
  // Greedy, and Anytime's first phase (lazy_search.hpp): the eager greedy best-first search with `heuristic`, the
  // lazy one with preferred operators, or both sharing the time (the first plan of either). The lazy search uses
  // the "+1" variant of `heuristic` (hadd -> hadd1, hmrp -> hmrp1) when lazy_plus_one is set, else `heuristic`.
  enum class FirstPlan { Eager, Lazy, Portfolio };
  FirstPlan first_plan = FirstPlan::Portfolio;
  bool lazy_plus_one = true;
  bool preferred_operators = true;
  // The best-first phases drop states another known state dominates at no greater cost (numeric_dominance.hpp);
  // sound for the optimality proof. Off only to measure what it saves.
  bool dominance_pruning = true;
  // Anytime: a plan the caller knows before the search (ground action ids; a construction of its own, which need not
  // be good), taken as the first plan when the first-plan search has found none within
  // fallback_after_share of the schedule's time (or stopped at a limit before): the schedule then improves it as it
  // would the greedy's plan, and a limit that stops the run returns it rather than no plan. Used only if it replays
  // to the goal (replay()); with it the first-plan search ends at that share, without it at the limit.
  std::vector<int> fallback_plan;
  double fallback_after_share = 0.5;
  SearchLimits limits;
  PlanCallback on_plan;
  // AStar and Anytime: when set, a claim of optimality or unsolvability comes with the proof log of a blind A*
  // pruned by the claimed optimum (and dominance, when on; proof_log.hpp): the A* itself when it is blind, else a
  // second, certifying search after the schedule. ProofLog::complete stays false when that search was stopped by a
  // limit, or when the grounder alone proved the task unsolvable.
  ProofLog* proof_log = nullptr;
  // Anytime with a proof_log: this share of the time limit is kept for a blind A* pruned by the incumbent (and
  // dominance) that logs its expanded states, run when the schedule ends without a proof. Exhausted, it proves the
  // incumbent optimal (ProofLog::complete); stopped by the limit, its log supports the claim "no plan cheaper than
  // metric_value(ProofLog::stopped_bound_g)" (a checked lower bound). 0: no such search.
  double bound_search_share = 0.0;
  // Its heuristic (admissible): A* order and pruning. Only a blind one logs a complete proof when it exhausts the
  // space (the checker re-checks h = 0 pruning only); stopped, any admissible one logs the claim "bound", whose
  // frontier the checker justifies with its own goal bound (verify/certificate_goal_bound.hpp).
  std::string_view bound_search_heuristic = "goalrate";  // a name of make_heuristic (a literal)
};

// Throws model::InputError for an unknown heuristic or an inadmissible one where optimality is required.
SearchResult solve(const CompiledTask& task, const PlannerOptions& options);

}  // namespace auvplan::planner
