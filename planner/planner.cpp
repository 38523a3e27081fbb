#include "planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "model/error.hpp"
#include "planner/best_first_search.hpp"
#include "planner/lazy_search.hpp"
#include "planner/numeric_dominance.hpp"
#include "planner/plan_improvement.hpp"

namespace auvplan::planner {

namespace {

SearchStatus status_of(BestFirstOutcome::End end) {
  switch (end) {
    case BestFirstOutcome::End::Timeout:
      return SearchStatus::Timeout;
    case BestFirstOutcome::End::Memory:
      return SearchStatus::Memory;
    case BestFirstOutcome::End::NodeLimit:
      return SearchStatus::NodeLimit;
    case BestFirstOutcome::End::Exhausted:
    case BestFirstOutcome::End::FirstPlan:
      break;
  }
  return SearchStatus::Solved;
}

bool metric_in_state(const CompiledTask& task) {
  const auto& p = task.cost_model().projected;
  return std::none_of(p.begin(), p.end(), [](bool b) { return b; });
}

}  // namespace

SearchResult solve(const CompiledTask& task, const PlannerOptions& options) {
  Budget budget(options.limits);
  SearchResult result;
  // The fallback plan (PlannerOptions::fallback_plan), if it reaches the goal; only Anytime uses it.
  std::optional<Plan> fallback;
  if (!options.fallback_plan.empty()) {
    if (const auto cost = replay(task, options.fallback_plan)) {
      result.fallback_valid = true;
      if (options.algorithm == Algorithm::Anytime) fallback = Plan{options.fallback_plan, *cost};
    }
  }
  auto adopt_fallback = [&] {
    result.plan = fallback;
    result.fallback_used = true;
    if (options.on_plan) options.on_plan(*fallback);
  };
  auto finish = [&] {
    // Stopped by a limit before any plan (building the heuristics, or the first-plan search): the fallback.
    if (!result.plan && fallback && result.stopped != SearchStatus::Solved) adopt_fallback();
    result.expanded = budget.expanded;
    result.generated = budget.generated;
    result.dominance_pruned = budget.dominance_pruned;
    result.peak_bytes = budget.peak_bytes;
    result.states = budget.states;
    result.state_bytes = budget.state_bytes;
    result.time_s = budget.elapsed_s();
    if (result.plan) {
      result.status = SearchStatus::Solved;
    } else {
      result.status = result.stopped == SearchStatus::Solved ? SearchStatus::Unsolvable : result.stopped;
    }
    return result;
  };
  const bool monotone = task.monotone_cost();
  if (options.proof_log) *options.proof_log = ProofLog{};  // nothing from an earlier run
  // Building the heuristics' tables takes seconds on a task of millions of actions: it stops at the time limit, or
  // when the process holds more than its memory bound (read every 16th poll), as the search would.
  SearchStatus interrupted_by = SearchStatus::Solved;
  unsigned polls = 0;
  const Interrupt interrupt = [&] {
    if (budget.out_of_total_time()) {
      interrupted_by = SearchStatus::Timeout;
    } else if ((++polls & 15U) == 0 && budget.out_of_memory({})) {
      interrupted_by = SearchStatus::Memory;
    }
    return interrupted_by != SearchStatus::Solved;
  };
  auto build = [&](const std::string& name) {
    std::unique_ptr<Heuristic> h = make_heuristic(name, task, interrupt);
    h->set_time_left([&budget] { return budget.seconds_left(); });
    return h;
  };
  std::unique_ptr<Heuristic> guide, proving, restarting, neighbourhood, lazy_guide, blind;
  try {
    guide = build(options.heuristic);
    if (options.algorithm == Algorithm::AStar && !guide->admissible())
      throw model::InputError("optimal search needs an admissible heuristic; '" + options.heuristic + "' is not");
    if (options.algorithm == Algorithm::Anytime) {
      // The proving heuristic is built when a phase first needs it: where the blind proof settles a task, oc's LP
      // (tens of milliseconds on a few hundred actions) is never built.
      if (!heuristic_admissible(options.admissible_heuristic))
        throw model::InputError("the proving phase needs an admissible heuristic; '" + options.admissible_heuristic +
                                "' is not");
      if (!options.restart_heuristic.empty() && !options.anytime_weights.empty() &&
          options.restart_heuristic != options.admissible_heuristic)
        restarting = build(options.restart_heuristic);
      if (!options.neighbourhood_heuristic.empty() && options.neighbourhood_heuristic != options.admissible_heuristic)
        neighbourhood = build(options.neighbourhood_heuristic);
      if (options.blind_proof_max_expansions > 0) blind = build("blind");
    }
  } catch (const Interrupted&) {
    result.stopped = interrupted_by;
    return finish();
  }
  if (budget.out_of_time()) {
    result.stopped = SearchStatus::Timeout;
    return finish();
  }
  // Unsolvable even in the relaxation, or proven so by the grounder (with a proof log: after the certifying search).
  const bool relaxed_unsolvable = !task.goal_relaxed_reachable() || !task.ground().unsolvable.empty();
  if (relaxed_unsolvable && !options.proof_log) return finish();

  // The proving heuristic on first use; nullptr when building it was interrupted (result.stopped says why).
  auto proving_heuristic = [&]() -> Heuristic* {
    if (!proving) {
      try {
        proving = build(options.admissible_heuristic);
      } catch (const Interrupted&) {
        result.stopped = interrupted_by;
        return nullptr;
      }
    }
    return proving.get();
  };

  // Numeric dominance (numeric_dominance.hpp) for the best-first phases: one analysis of the compiled programs.
  std::optional<NumericDominance> dominance;
  if (options.dominance_pruning) dominance.emplace(task);
  const NumericDominance* dominance_used = dominance && dominance->enabled() ? &*dominance : nullptr;

  // The best lower bound a stopped A* proved: the optimum is >= min(incumbent, metric_value(its least open f)).
  const bool minimising = !task.cost_model().has_metric || task.cost_model().minimize;
  auto record_bound = [&](const BestFirstOutcome& out) {
    if (!out.lower_bound_g || !minimising) return;
    double bound = task.metric_value(*out.lower_bound_g);
    if (result.plan) bound = std::min(bound, result.plan->cost);
    if (!result.lower_bound || bound > *result.lower_bound) result.lower_bound = bound;
  };

  auto improve = [&](const Plan& p) {
    result.plan = p;
    if (options.on_plan) options.on_plan(p);
  };
  using End = BestFirstOutcome::End;
  // A logging A* pruned by g + h under the incumbent: the certifying and the bounding searches.
  auto logged_search = [&](Heuristic& h) {
    BestFirstOptions o;
    if (result.plan) o.incumbent = result.plan->cost;
    o.prune_with_h = true;
    o.dominance = dominance_used;
    o.proof_log = options.proof_log;
    const double start = budget.elapsed_s();
    const auto out = best_first_search(task, h, o, budget, improve);
    options.proof_log->certifying_search = true;
    options.proof_log->search_time_s = budget.elapsed_s() - start;
    return out;
  };
  // The certifying search (PlannerOptions::proof_log): blind A*, pruned by the claimed optimum.
  auto certify = [&] {
    if (!options.proof_log || options.proof_log->complete) return;
    if (options.algorithm != Algorithm::AStar && options.algorithm != Algorithm::Anytime) return;
    if (!task.ground().unsolvable.empty() || !monotone || result.stopped != SearchStatus::Solved) return;
    if (result.plan && !result.optimal) return;
    BlindHeuristic blind_h;
    const auto out = logged_search(blind_h);
    // A limit stops only the certificate: the proving search's verdict stands.
    if (out.end != End::Exhausted) options.proof_log->stopped_by = to_string(status_of(out.end));
    if (out.end == End::Exhausted && result.plan) result.optimal = true;  // a cheaper plan found here is optimal
  };
  // The bounding search (PlannerOptions::bound_search_share): the schedule ended unproven; blind A* in the time kept
  // for it, logging where it stops.
  auto bound_search = [&] {
    if (!options.proof_log || options.proof_log->complete || options.bound_search_share <= 0.0) return;
    if (options.algorithm != Algorithm::Anytime || !task.ground().unsolvable.empty() || !monotone || !minimising)
      return;
    if (!heuristic_admissible(options.bound_search_heuristic)) return;
    if (result.optimal || (!result.plan && result.stopped == SearchStatus::Solved)) return;  // proven already
    if (result.stopped == SearchStatus::Memory || budget.out_of_total_time() || budget.out_of_expansions()) return;
    std::unique_ptr<Heuristic> h;
    try {
      h = build(std::string(options.bound_search_heuristic));
    } catch (const Interrupted&) {
      options.proof_log->stopped_by = to_string(interrupted_by);
      return;
    }
    const auto out = logged_search(*h);
    record_bound(out);
    if (out.end == End::Exhausted && !options.proof_log->complete) {
      // Exhausted under pruning by g + h: optimal, its log supports the claim "bound" (the checker's own h).
      if (result.plan) result.optimal = true;
      result.stopped = SearchStatus::Solved;
      return;
    }
    if (out.end == End::Exhausted) {
      if (result.plan) result.optimal = true;
      result.stopped = SearchStatus::Solved;  // exhausted: optimal, or (without a plan) unsolvable
    } else {
      options.proof_log->stopped_by = to_string(status_of(out.end));
    }
  };
  if (relaxed_unsolvable) {
    certify();
    return finish();
  }

  // One search phase, pruned by the incumbent. When it exhausts its space with a plan in hand, every path cheaper
  // than the incumbent was considered (monotone costs: pruning by g, or by g + h with an admissible h), so the
  // incumbent is optimal; without a plan the task is unsolvable.
  auto phase = [&](Heuristic& h, double gw, double hw, bool first_only, bool admissible_pruning,
                   std::uint64_t cap = std::numeric_limits<std::uint64_t>::max(), ProofLog* log = nullptr) {
    BestFirstOptions o;
    o.proof_log = log;
    o.max_expansions = cap;
    o.g_weight = gw;
    o.h_weight = hw;
    o.stop_at_first = first_only;
    if (result.plan) o.incumbent = result.plan->cost;
    o.prune_with_h = admissible_pruning;
    o.dominance = dominance_used;
    const auto out = best_first_search(task, h, o, budget, improve);
    record_bound(out);
    result.stopped = status_of(out.end);
    if (out.end == End::Exhausted && result.plan) result.optimal = monotone || metric_in_state(task);
    return out.end;
  };

  // The first plan: greedy best-first, lazy (with preferred operators; the "+1" variant of the guide) or eager.
  if (options.first_plan != PlannerOptions::FirstPlan::Eager && options.lazy_plus_one &&
      (options.heuristic == "hadd" || options.heuristic == "hmrp")) {
    try {
      lazy_guide = build(options.heuristic + "1");
    } catch (const Interrupted&) {
      result.stopped = interrupted_by;
      return finish();
    }
  }
  if (budget.out_of_time()) {
    result.stopped = SearchStatus::Timeout;
    return finish();
  }
  auto first_plan = [&] {
    if (options.first_plan == PlannerOptions::FirstPlan::Eager) return phase(*guide, 0.0, 1.0, true, false);
    GreedyOptions o;
    o.preferred_operators = options.preferred_operators;
    Heuristic& lazy = lazy_guide ? *lazy_guide : *guide;
    const auto out = options.first_plan == PlannerOptions::FirstPlan::Lazy
                         ? lazy_greedy_search(task, lazy, o, budget, improve)
                         : greedy_portfolio(task, *guide, lazy, o, budget, improve);
    result.stopped = status_of(out.end);
    return out.end;
  };

  // The improvement phases (plan-space local search and the neighbourhood search) get shares of the time left, so
  // that on long plans they cannot starve the proving search (farmland pfile1's 341-step plan: local search alone
  // used a whole 5 s limit that the proving A* needs 0.03 s of).
  constexpr double kPolishShare = 0.1, kNeighbourhoodShare = 0.5, kBlindProofShare = 0.1;
  auto polish = [&] {
    if (!options.improve_plans || !result.plan) return;
    const Plan start = *result.plan;  // `improve` replaces result.plan
    const BudgetPhase share(budget, kPolishShare);
    improve_plan(task, start, budget, improve);
  };

  switch (options.algorithm) {
    case Algorithm::Greedy:
      first_plan();
      break;
    case Algorithm::WeightedAStar:
      phase(*guide, 1.0, options.weight, false, false);
      break;
    case Algorithm::AStar: {
      // A blind A* logs its own proof; any other is followed by the certifying search.
      const bool logs_itself = guide->name() == "blind";
      const double start = budget.elapsed_s();
      phase(*guide, 1.0, 1.0, false, true, std::numeric_limits<std::uint64_t>::max(),
            logs_itself ? options.proof_log : nullptr);
      if (logs_itself && options.proof_log) options.proof_log->search_time_s = budget.elapsed_s() - start;
      certify();
      break;
    }
    case Algorithm::Anytime: {
      // With a bounding search to follow, the schedule runs under the rest of the time.
      std::optional<BudgetPhase> schedule;
      if (options.proof_log && options.bound_search_share > 0.0 && std::isfinite(options.limits.time_limit_s))
        schedule.emplace(budget, 1.0 - std::min(options.bound_search_share, 1.0));
      // With a fallback plan, the first-plan search has a share of the time; if it ends there (or at a limit)
      // without a plan, the fallback is the first plan.
      std::optional<BudgetPhase> share;
      if (fallback) share.emplace(budget, std::clamp(options.fallback_after_share, 0.0, 1.0));
      const End first = first_plan();
      share.reset();
      if (first != End::FirstPlan) {
        if (!fallback || first == End::Exhausted) break;  // exhausted: unsolvable (cannot be with a fallback)
        adopt_fallback();
        if (first == End::Memory || budget.out_of_total_time() || budget.out_of_expansions()) break;
        result.stopped = SearchStatus::Solved;  // only the first-plan search's share: on with the fallback
      }
      polish();
      if (monotone && options.blind_proof_max_expansions > 0) {
        End end = End::NodeLimit;
        {
          const BudgetPhase share(budget, kBlindProofShare);
          end = phase(*blind, 1.0, 1.0, false, true, options.blind_proof_max_expansions);
        }
        if (end == End::Exhausted || end == End::Memory || budget.out_of_total_time() || budget.out_of_expansions())
          break;                                // proven optimal, or out of budget
        result.stopped = SearchStatus::Solved;  // only its cap or its share of the time: on to the restarts
      }
      if (monotone && options.early_proof_max_expansions > 0) {
        if (!proving_heuristic()) break;
        const End end = phase(*proving, 1.0, 1.0, false, true, options.early_proof_max_expansions);
        if (end != End::NodeLimit || budget.out_of_expansions()) break;  // proven optimal, or out of budget
        result.stopped = SearchStatus::Solved;
      }
      if (monotone) {
        // Restarting weighted A*: each restart stops at its first (necessarily better) plan.
        bool stop = false;
        if (options.restart_heuristic == options.admissible_heuristic && !proving_heuristic()) break;
        for (double w : options.anytime_weights) {
          Heuristic& h = options.restart_heuristic.empty()                           ? *guide
                         : options.restart_heuristic == options.admissible_heuristic ? *proving
                                                                                     : *restarting;
          const End end = phase(h, 1.0, w, true, false, options.restart_max_expansions);
          if (end == End::NodeLimit && !budget.out_of_expansions()) {
            result.stopped = SearchStatus::Solved;  // only this restart's cap: go on to the proving phase
            break;
          }
          if (end != End::FirstPlan) {
            stop = true;  // out of budget, or exhausted (then optimal)
            break;
          }
          polish();
        }
        if (stop) break;
      }
      if (monotone && options.neighbourhood_max_expansions > 0 && result.plan) {
        if (options.neighbourhood_heuristic == options.admissible_heuristic && !proving_heuristic()) break;
        Heuristic& h = options.neighbourhood_heuristic.empty()                           ? *guide
                       : options.neighbourhood_heuristic == options.admissible_heuristic ? *proving
                                                                                         : *neighbourhood;
        bool stop = false, proven = false, share_used = false;
        const BudgetPhase share(budget, kNeighbourhoodShare);
        for (std::size_t k = result.plan->actions.size(); k > 0 && !stop && !share_used;) {
          --k;
          BestFirstOptions o;
          o.max_expansions = options.neighbourhood_max_expansions;
          o.g_weight = 1.0;
          o.h_weight = options.neighbourhood_weight;
          o.incumbent = result.plan->cost;
          o.prune_with_h = h.admissible() && options.neighbourhood_weight == 1.0;
          o.prefix.assign(result.plan->actions.begin(), result.plan->actions.begin() + static_cast<std::ptrdiff_t>(k));
          o.dominance = dominance_used;
          const auto out = best_first_search(task, h, o, budget, improve);
          if (out.end == End::Timeout && !budget.out_of_total_time()) {
            share_used = true;  // the phase's share of the time is used up: on to the proving search
          } else if (out.end == End::Timeout || out.end == End::Memory ||
                     (out.end == End::NodeLimit && budget.out_of_expansions())) {
            result.stopped = status_of(out.end);
            stop = true;
          } else if (k == 0 && out.end == End::Exhausted) {
            proven = true;  // every plan cheaper than the incumbent was looked for (g pruning at least)
          } else if (out.best) {
            if (budget.out_of_time()) break;  // found as the share ran out
            polish();
            k = result.plan->actions.size();
          }
        }
        if (stop) break;
        if (proven) {
          result.optimal = true;
          break;
        }
      }
      if (!proving_heuristic()) break;
      phase(*proving, 1.0, 1.0, false, true);
      break;
    }
  }
  if (options.algorithm == Algorithm::Anytime) {
    certify();
    bound_search();
  }
  return finish();
}

}  // namespace auvplan::planner
