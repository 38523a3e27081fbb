// Property test of the promise (issue 7): on many randomly generated small survey problems and on small IPC 2023
// instances, every plan the planner reports (each improvement and the final one) is valid for the exact lifted
// validator with the planner's cost; every optimality claim equals the optimum of an exhaustive uniform-cost search
// over the compiled task's state space (written here, independent of the planner's search code); every
// "unsolvable" claim is confirmed by the same search exhausting the space; no plan is missed (a solvable problem is
// never called unsolvable). On the survey problems of up to 2 legs, a second exhaustive search on the lifted problem
// (every schema instance, each prefix judged by the exact validator: no grounding) confirms the verdicts and optima.
// The counts are exact for the fixed seed (docs/reliability.md).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <queue>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "planner/state_registry.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
namespace fs = std::filesystem;

namespace {

// Portable draws (std::uniform_int_distribution differs between standard libraries; mt19937's output does not).
int pick(std::mt19937& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint32_t>(hi - lo + 1));
}
bool chance(std::mt19937& rng, int percent) { return pick(rng, 1, 100) <= percent; }
model::Number cents(long long c) {
  return model::Number::parse(std::to_string(c / 100) + "." + (c % 100 < 10 ? "0" : "") + std::to_string(c % 100));
}

// A random survey of 1-3 legs (waypoints l<i>a, l<i>b) after a start. Why the first version of this test made 60
// unsolvable problems: its area width was k * 80 m with k >= the number of legs, while a leg covers at most
// sonar_range - uncertainty < 60 m. Here the width is a fraction f in [0.30, 1.00] of legs * sonar_range, the
// uncertainty growths are small against the sonar range (40-100 m), and the transit graph is dense, so most
// problems are solvable; the unsolvable ones come from f near 1 (the uncertainty eats the margin), a missing
// transit, a data threshold that forces a hand-over where no communication or GPS transit is, and (domain option
// deadlock_free) the lost final hand-over of table 6-2 problem 4 (a transit may only go to a leg still to survey).
model::SurveyProblemData random_survey(std::mt19937& rng, int index) {
  model::SurveyProblemData d;
  d.name = "random" + std::to_string(index);
  const int legs = pick(rng, 1, 3);
  d.waypoints = {"start"};
  for (int l = 0; l < legs; ++l) {
    const std::string a = "l" + std::to_string(l) + "a", b = "l" + std::to_string(l) + "b";
    d.waypoints.push_back(a);
    d.waypoints.push_back(b);
    d.legs.push_back({a, b});
  }
  const int range = pick(rng, 40, 100);
  d.sonar_range = model::Number::from_integer(range);
  d.leg_length = cents(pick(rng, 10000, 40000));
  d.uncertainty_survey = cents(pick(rng, 100, 800));
  d.initial_uncertainty = cents(pick(rng, 0, 500));
  d.area_width = cents(static_cast<long long>(legs) * range * pick(rng, 30, 100));

  const int n = static_cast<int>(d.waypoints.size());
  const auto leg_of = [](int w) { return (w - 1) / 2; };  // waypoint index -> leg (w >= 1)
  const auto add_transit = [&](int from, int to) {
    d.transits.push_back({d.waypoints[from], d.waypoints[to], cents(pick(rng, 1000, 20000)), cents(pick(rng, 50, 800))});
    if (chance(rng, 25))
      d.gps_transits.push_back({d.waypoints[from], d.waypoints[to], cents(pick(rng, 5000, 30000)), cents(pick(rng, 10, 200))});
  };
  bool from_start = false;
  for (int to = 1; to < n; ++to) {
    if (chance(rng, 50)) {
      add_transit(0, to);
      from_start = true;
    }
  }
  if (!from_start) add_transit(0, pick(rng, 1, n - 1));
  for (int from = 1; from < n; ++from) {
    for (int to = 1; to < n; ++to) {
      if (leg_of(from) != leg_of(to) && chance(rng, 70)) add_transit(from, to);
    }
  }
  const int feature = pick(rng, 0, 2);
  if (feature == 1) {  // a revisit area reachable from one leg end, to an end of another leg (or back to the start)
    d.areas = {"r0"};
    const int from = pick(rng, 1, n - 1);
    int to = pick(rng, 0, n - 1);
    if (to != 0 && leg_of(to) == leg_of(from)) to = 0;
    d.revisits.push_back({d.waypoints[from], d.waypoints[to], "r0", cents(pick(rng, 5000, 20000)), cents(pick(rng, 100, 800))});
  } else if (feature == 2) {  // data to hand over: at most `per_handover` legs' data between hand-overs
    d.areas = {"c0"};
    const int data = pick(rng, 1000, 5000);
    const int per_handover = pick(rng, 1, legs);
    d.survey_data = cents(data);
    d.data_threshold = cents(static_cast<long long>(data) * per_handover + pick(rng, 1, 500));
    d.bit_rates.push_back({"c0", model::Number::from_integer(pick(rng, 5, 20))});
    bool to_start = false;
    for (int from = 1; from < n; ++from) {
      if (!chance(rng, 60)) continue;
      int to = pick(rng, 0, n - 1);
      if (to != 0 && leg_of(to) == leg_of(from)) to = 0;
      to_start = to_start || to == 0;
      d.comms.push_back({d.waypoints[from], d.waypoints[to], "c0", cents(pick(rng, 5000, 25000)), cents(pick(rng, 100, 900))});
    }
    if (!to_start)
      d.comms.push_back({d.waypoints[n - 1], "start", "c0", cents(pick(rng, 5000, 25000)), cents(pick(rng, 100, 900))});
  }
  d.require_data_handover = feature == 2;
  return d;
}

// Uniform-cost search (Dijkstra) from the initial state over the compiled task, with its own state registry:
// the optimum in g-space (the metric change, which the planner's cost model makes a sum of action costs), or
// nothing when the space is exhausted without reaching the goal. `complete` is false when `max_states` was hit.
struct Exhaustive {
  bool complete = true;
  std::optional<double> optimum_g;
  std::size_t states = 0;
};

Exhaustive uniform_cost(const planner::CompiledTask& task, std::size_t max_states) {
  planner::StateRegistry registry(task.words(), task.slots());
  std::vector<double> g;
  using Item = std::pair<double, planner::StateId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto reach = [&](const planner::Word* bits, const double* values, double cost) {
    const auto [id, is_new] = registry.insert(bits, values);
    if (is_new) g.push_back(std::numeric_limits<double>::infinity());
    if (cost < g[id]) {
      g[id] = cost;
      open.push({cost, id});
    }
  };
  reach(task.initial_bits().data(), task.initial_values().data(), 0.0);
  Exhaustive result;
  std::vector<int> applicable;
  std::vector<planner::Word> bits(task.words()), next_bits(task.words());
  std::vector<double> values(task.slots()), next_values(task.slots());
  planner::ApplyScratch scratch;
  while (!open.empty()) {
    const auto [cost, id] = open.top();
    open.pop();
    if (cost > g[id]) continue;
    planner::StateBuffer state;
    registry.read(id, state);
    bits = state.bits;
    values = state.values;
    if (task.is_goal(bits.data(), values.data())) {
      result.optimum_g = cost;
      break;
    }
    if (registry.size() > max_states) {
      result.complete = false;
      break;
    }
    task.applicable_actions(bits.data(), values.data(), applicable);
    for (const int a : applicable) {
      double c = 0.0;
      if (!task.apply(a, bits.data(), values.data(), next_bits.data(), next_values.data(), c, scratch)) continue;
      if (c < 0.0) {  // Dijkstra needs non-negative costs: no verdict
        result.complete = false;
        result.optimum_g.reset();
        result.states = registry.size();
        return result;
      }
      reach(next_bits.data(), next_values.data(), cost + c);
    }
  }
  result.states = registry.size();
  return result;
}

// A second, independent exhaustive search on the LIFTED problem with exact arithmetic: depth-first over every plan
// prefix, each extended by the type-correct instances of the action schemas (no grounding, no compiled task), each
// prefix judged by the exact validator. Only instances that can apply are tried: every survey-domain action needs
// (auv_at ?from) for its first parameter and can_survey (survey) or can_transit (the transits), read in the
// validator's state after the prefix. The plans alternate transits and surveys and every survey consumes a leg, so
// no plan has more than 2 legs + 1 steps; that bound is checked. The result: the exact optimum, or nothing.
struct LiftedResult {
  std::optional<verify::Rational> optimum;
  std::size_t prefixes = 0, validations = 0;
};

LiftedResult lifted_exhaustive(const model::Domain& domain, const model::Problem& problem, std::size_t max_steps) {
  std::vector<verify::PlanStep> candidates;
  for (const model::Action& a : domain.actions) {
    std::vector<std::vector<std::string>> tuples{{}};
    for (const model::TypedName& parameter : a.parameters) {
      REQUIRE(parameter.types.size() == 1);
      std::vector<std::vector<std::string>> longer;
      for (const auto& t : tuples)
        for (const model::TypedName& object : problem.objects)
          if (object.types == parameter.types) {
            longer.push_back(t);
            longer.back().push_back(object.name);
          }
      tuples = std::move(longer);
    }
    for (auto& t : tuples) {
      verify::PlanStep step;
      step.action = a.name;
      step.arguments = std::move(t);
      candidates.push_back(std::move(step));
    }
  }
  LiftedResult result;
  std::vector<verify::PlanStep> plan;
  const std::function<void(const verify::State&)> extend = [&](const verify::State& state) {
    ++result.prefixes;
    for (const verify::PlanStep& step : candidates) {
      if (!state.holds({"auv_at", {step.arguments.at(0)}})) continue;
      if (!state.holds({step.action == "survey" ? "can_survey" : "can_transit", {}})) continue;
      plan.push_back(step);
      const verify::ValidationResult v = verify::validate(domain, problem, plan);
      ++result.validations;
      if (v.valid || v.failure->kind == verify::ValidationFailure::Kind::GoalFalse) {  // the step applies
        REQUIRE(plan.size() <= max_steps);
        if (v.valid && (!result.optimum || *v.metric < *result.optimum)) result.optimum = *v.metric;
        extend(v.trace.back());
      }
      plan.pop_back();
    }
  };
  extend(verify::initial_state(domain, problem));
  return result;
}

struct Tally {
  int solved = 0, optimal = 0, unsolvable = 0, plans_validated = 0;
  int auxiliary_steps = 0;  // the grounder's goal actions left out of the PDDL plans
};

struct Claim {
  planner::SearchStatus status = planner::SearchStatus::Unsolvable;
  std::optional<double> cost;
  bool optimal = false;
};

// Runs the planner and validates every reported plan (improvements and the final one) with the lifted validator;
// the grounder's auxiliary goal actions are no steps of the PDDL plan and must not cost anything.
Claim run_and_validate(const model::Domain& domain, const model::Problem& problem, const model::GroundTask& ground,
                       const planner::CompiledTask& task, planner::PlannerOptions o, Tally& tally,
                       double time_limit_s = 20.0, bool must_finish = true) {
  std::vector<planner::Plan> reported;
  o.limits.time_limit_s = time_limit_s;
  o.on_plan = [&](const planner::Plan& p) { reported.push_back(p); };
  const planner::SearchResult r = planner::solve(task, o);
  if (must_finish) REQUIRE(r.stopped == planner::SearchStatus::Solved);  // small problems: never a limit
  if (r.plan) reported.push_back(*r.plan);
  for (const planner::Plan& p : reported) {
    std::vector<std::string> actions;
    for (const int a : p.actions)
      if (ground.actions[a].auxiliary)
        ++tally.auxiliary_steps;
      else
        actions.push_back(ground.actions[a].to_string());
    const verify::ValidationResult v = verify::validate(domain, problem, verify::plan_from_action_strings(actions));
    CAPTURE(v.summary());
    REQUIRE(v.valid);
    const double metric = v.metric_value().value_or(static_cast<double>(actions.size()));
    CHECK(p.cost == doctest::Approx(metric).epsilon(1e-9));
    ++tally.plans_validated;
  }
  Claim c;
  c.status = r.status;
  c.optimal = r.optimal;
  if (r.plan) c.cost = r.plan->cost;
  if (r.status == planner::SearchStatus::Unsolvable) ++tally.unsolvable;
  if (r.plan) ++tally.solved;
  if (r.optimal) ++tally.optimal;
  return c;
}

// The claim against the exhaustive search: unsolvable iff the search found no goal; optimal cost = the optimum;
// any other plan no cheaper than the optimum.
void check_claim(const Claim& c, const planner::CompiledTask& task, const Exhaustive& all) {
  REQUIRE(all.complete);
  if (c.status != planner::SearchStatus::Solved && c.status != planner::SearchStatus::Unsolvable) return;  // a limit
  if (!all.optimum_g) {
    CHECK(c.status == planner::SearchStatus::Unsolvable);
    return;
  }
  REQUIRE(c.status == planner::SearchStatus::Solved);
  const double optimum = task.metric_value(*all.optimum_g);
  const double tol = 1e-9 * std::max(1.0, std::abs(optimum));
  if (c.optimal)
    CHECK(std::abs(*c.cost - optimum) <= tol);
  else
    CHECK(*c.cost >= optimum - tol);
}

planner::PlannerOptions astar(const std::string& heuristic) {
  planner::PlannerOptions o;
  o.algorithm = planner::Algorithm::AStar;
  o.heuristic = heuristic;
  return o;
}

}  // namespace

TEST_CASE("random small survey problems: every plan validates, every optimal or unsolvable claim is exact") {
  std::mt19937 rng(20240607);
  Tally anytime, hmax, oc;
  int solvable = 0, unsolvable = 0, legs_total = 0;
  std::size_t states_max = 0, validations = 0;
  int lifted_checked = 0, lifted_solvable = 0;
  int solvable_by_option[3] = {0, 0, 0};  // none, deadlock_free, deadlock_free_repaired: each problem under each
  constexpr int kProblems = 150;
  for (int i = 0; i < kProblems; ++i) {
    const model::SurveyProblemData data = random_survey(rng, i);
    model::SurveyDomainOptions options;  // a third each: no option, deadlock_free, deadlock_free_repaired
    options.deadlock_free = i % 3 == 1;
    options.deadlock_free_repaired = i % 3 == 2;
    const model::Domain domain = model::survey_domain(options);
    const model::Problem problem = model::survey_problem(data, options);
    CAPTURE(i);
    const model::GroundTask ground = model::ground(domain, problem);
    const planner::CompiledTask task(ground);
    const Exhaustive all = uniform_cost(task, 1'000'000);
    REQUIRE(all.complete);
    states_max = std::max(states_max, all.states);
    legs_total += static_cast<int>(data.legs.size());
    (all.optimum_g ? solvable : unsolvable) += 1;
    // The same problem under each option (exhaustive search only): deadlock_free may lose plans (table 6-2), its
    // repair loses none and keeps the optimum (it forbids only transits no plan can continue after, issue 8).
    std::optional<double> optimum_by_option[3];
    for (int k = 0; k < 3; ++k) {
      model::SurveyDomainOptions ok;
      ok.deadlock_free = k == 1;
      ok.deadlock_free_repaired = k == 2;
      const model::GroundTask gk = model::ground(model::survey_domain(ok), model::survey_problem(data, ok));
      const planner::CompiledTask tk(gk);
      const Exhaustive ek = uniform_cost(tk, 1'000'000);
      REQUIRE(ek.complete);
      if (ek.optimum_g) {
        optimum_by_option[k] = tk.metric_value(*ek.optimum_g);
        ++solvable_by_option[k];
      }
    }
    REQUIRE(optimum_by_option[2].has_value() == optimum_by_option[0].has_value());
    if (optimum_by_option[0]) CHECK(*optimum_by_option[2] == doctest::Approx(*optimum_by_option[0]).epsilon(1e-12));
    if (optimum_by_option[1]) {
      REQUIRE(optimum_by_option[0].has_value());
      CHECK(*optimum_by_option[1] >= *optimum_by_option[0] - 1e-9 * std::max(1.0, *optimum_by_option[0]));
    }
    // The two exhaustive searches (compiled doubles; lifted, exact) agree on solvability and on the optimum. The
    // lifted one only up to 2 legs: with 3 it needs 1,400 validator calls per problem on average (0.2 s).
    if (data.legs.size() <= 2) {
      const LiftedResult lifted = lifted_exhaustive(domain, problem, 2 * data.legs.size() + 1);
      validations += lifted.validations;
      ++lifted_checked;
      REQUIRE(lifted.optimum.has_value() == all.optimum_g.has_value());
      if (lifted.optimum) {
        const double optimum = task.metric_value(*all.optimum_g);
        CHECK(lifted.optimum->to_double() == doctest::Approx(optimum).epsilon(1e-12));
        ++lifted_solvable;
      }
    }
    check_claim(run_and_validate(domain, problem, ground, task, {}, anytime), task, all);
    check_claim(run_and_validate(domain, problem, ground, task, astar("hmax"), hmax), task, all);
    check_claim(run_and_validate(domain, problem, ground, task, astar("oc"), oc), task, all);
  }
  MESSAGE(kProblems << " problems (" << legs_total << " legs): " << solvable << " solvable, " << unsolvable
                    << " unsolvable (uniform-cost search, at most " << states_max << " states; lifted search on "
                    << lifted_checked << " of them, " << lifted_solvable << " solvable, " << validations
                    << " validator calls); anytime: " << anytime.solved << " solved ("
                    << anytime.optimal << " proven optimal, " << anytime.plans_validated << " plans validated), "
                    << anytime.unsolvable << " unsolvable; A* hmax: " << hmax.solved << " (" << hmax.optimal
                    << " optimal); A* oc: " << oc.solved << " (" << oc.optimal << " optimal)");
  MESSAGE("each problem under each option: solvable without option " << solvable_by_option[0] << ", deadlock_free "
                                                                     << solvable_by_option[1] << ", deadlock_free_repaired "
                                                                     << solvable_by_option[2]);
  // Both kinds occur, so neither branch is vacuous (exact for the seed).
  CHECK(solvable == 122);
  CHECK(unsolvable == 28);
  CHECK(lifted_checked == 99);
  CHECK(lifted_solvable == 74);
  CHECK(solvable_by_option[0] == 126);
  CHECK(solvable_by_option[1] == 104);  // has_survey alone loses the final hand-over (and more) on 22 problems
  CHECK(solvable_by_option[2] == 126);
  // Every planner configuration is complete on these finite spaces and agrees with the exhaustive searches.
  CHECK(anytime.solved == solvable);
  CHECK(anytime.unsolvable == unsolvable);
  CHECK(hmax.solved == solvable);
  CHECK(hmax.unsolvable == unsolvable);
  CHECK(oc.solved == solvable);
  CHECK(oc.unsolvable == unsolvable);
  // A* with an admissible heuristic proves every plan it returns; so does the anytime planner's last phase here.
  CHECK(hmax.optimal == solvable);
  CHECK(oc.optimal == solvable);
  CHECK(anytime.optimal == solvable);
  CHECK(anytime.plans_validated >= anytime.solved);  // each improvement too (how many depends on the schedule)
}

TEST_CASE("small IPC 2023 instances: every plan validates with its cost, optimal claims checked exhaustively") {
  const fs::path ipc = fs::path(AUVPLAN_SHARED_DIR) / "benchmarks/ipc2023-numeric";
  // pfile1 of each domain A* with the admissible "oc" heuristic (auvplan solve --optimal) proves in well under a
  // second, with a state space a uniform-cost search exhausts below 100,000 states: both A* and the anytime planner
  // (given 1 s: its proof on rover pfile1 takes longer) are checked against that search. Then two whose proof
  // takes longer, validated with the greedy first plan: block-grouping (a disjunctive goal: auxiliary goal actions)
  // and sailing.
  Tally proven, anytime, first;
  int exhausted = 0;
  for (const char* name : {"counters", "fo-counters", "farmland", "zenotravel", "rover", "expedition"}) {
    CAPTURE(std::string(name));
    const model::Domain d = model::read_domain_file((ipc / name / "domain.pddl").string());
    const model::Problem p = model::read_problem_file((ipc / name / "instances/pfile1.pddl").string(), d);
    const model::GroundTask ground = model::ground(d, p);
    const planner::CompiledTask task(ground);
    const Exhaustive all = uniform_cost(task, 100'000);
    REQUIRE(all.complete);
    REQUIRE_FALSE(task.cost_model().nonlinear);
    check_claim(run_and_validate(d, p, ground, task, astar("oc"), proven), task, all);
    check_claim(run_and_validate(d, p, ground, task, {}, anytime, 1.0, /*must_finish=*/false), task, all);
    ++exhausted;
  }
  for (const char* name : {"block-grouping", "sailing"}) {
    CAPTURE(std::string(name));
    const model::Domain d = model::read_domain_file((ipc / name / "domain.pddl").string());
    const model::Problem p = model::read_problem_file((ipc / name / "instances/pfile1.pddl").string(), d);
    const model::GroundTask ground = model::ground(d, p);
    const planner::CompiledTask task(ground);
    planner::PlannerOptions greedy;
    greedy.algorithm = planner::Algorithm::Greedy;
    const Claim c = run_and_validate(d, p, ground, task, greedy, first);
    CHECK(c.status == planner::SearchStatus::Solved);
  }
  MESSAGE(exhausted << " IPC instances checked exhaustively: A* oc " << proven.solved << " solved, "
                    << proven.optimal << " proven optimal; anytime (1 s) " << anytime.solved << " solved, "
                    << anytime.optimal << " proven optimal, " << anytime.plans_validated << " plans validated; greedy: "
                    << first.solved
                    << " solved, " << first.auxiliary_steps << " goal actions left out");
  CHECK(proven.solved == 6);  // (the anytime planner's counts depend on the machine's speed within its 1 s)
  CHECK(first.auxiliary_steps > 0);  // block-grouping's disjunctive goal: the plans reach it through goal actions
  CHECK(proven.optimal == 6);
  CHECK(first.solved == 2);
}
