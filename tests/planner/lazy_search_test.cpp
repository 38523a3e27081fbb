#include "planner/lazy_search.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <doctest/doctest.h>

#include "planner/planner.hpp"
#include "planner/relaxation_heuristic.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;

namespace {
StateView initial(const CompiledTask& t) { return {t.initial_bits().data(), t.initial_values().data()}; }

enum class Mode { Lazy, Eager, Portfolio };
// The portfolio's lazy search uses `lazy_h`.
BestFirstOutcome greedy(const CompiledTask& t, const std::string& h, Mode mode, Budget& budget,
                        bool preferred = true, const std::string& lazy_h = "hadd1") {
  auto heur = make_heuristic(h, t);
  GreedyOptions o;
  o.preferred_operators = preferred;
  switch (mode) {
    case Mode::Lazy: return lazy_greedy_search(t, *heur, o, budget, {});
    case Mode::Eager: return eager_greedy_search(t, *heur, o, budget, {});
    case Mode::Portfolio: break;
  }
  auto second = make_heuristic(lazy_h, t);
  return greedy_portfolio(t, *heur, *second, o, budget, {});
}
}  // namespace

TEST_CASE("the relaxed plan of hadd and hmrp gives the preferred operators; hmax has none") {
  // Road map: the best supporters of (at d) are move c d (action 6) and of (at c) move a c (action 4).
  const auto g = road_task();
  const CompiledTask t(g);
  for (const char* name : {"hadd", "hmrp", "hadd1", "hmrp1"}) {
    CAPTURE(name);
    auto h = make_heuristic(name, t);
    h->evaluate(initial(t));
    std::vector<int> actions;
    REQUIRE(h->relaxed_plan_actions(actions));
    std::sort(actions.begin(), actions.end());
    CHECK(actions == std::vector<int>{4, 6});
    CHECK(g.actions[4].to_string() == "(move a c)");
    CHECK(g.actions[6].to_string() == "(move c d)");
  }
  auto hmax = make_heuristic("hmax", t);
  hmax->evaluate(initial(t));
  std::vector<int> none;
  CHECK_FALSE(hmax->relaxed_plan_actions(none));
  CHECK(none.empty());
}

TEST_CASE("hadd1 and hmrp1 count every action's cost + 1") {
  auto h0 = [](const std::string& name, const auvplan::model::GroundTask& g) {
    const CompiledTask t(g);
    return make_heuristic(name, t)->evaluate(initial(t));
  };
  // Road: a-c-d, two actions: 4 + 2.
  CHECK(h0("hadd1", road_task()) == 6.0);
  CHECK(h0("hmrp1", road_task()) == 6.0);
  // Counter to 7: inc2 4 times at 1 + 1 (8) beats inc3 3 times at 2 + 1 (9).
  CHECK(h0("hadd1", counter_task()) == 8.0);
  CHECK(h0("hmrp1", counter_task()) == 8.0);
  // Mini survey: three legs at 5 + 1.
  CHECK(h0("hadd1", mini_survey_task()) == 18.0);
  // A zero-cost grid walk is still guided: no metric, so plan length, 2 per step with the offset.
  CHECK(h0("hadd1", grid_task(4)) == 12.0);
  const auto g = road_task();
  const CompiledTask t(g);
  CHECK(make_heuristic("hadd1", t)->name() == "hadd1");
  CHECK_FALSE(make_heuristic("hmrp1", t)->admissible());
}

TEST_CASE("lazy greedy search with preferred operators walks the grid straight to the goal") {
  // hadd is perfect on the grid: every state on a shortest path is expanded once, one evaluation each.
  const auto g = grid_task(6);
  const CompiledTask t(g);
  for (const char* h : {"hadd", "hadd1", "hmrp"}) {
    CAPTURE(h);
    Budget budget(SearchLimits{});
    const auto out = greedy(t, h, Mode::Lazy, budget);
    CHECK(out.end == BestFirstOutcome::End::FirstPlan);
    REQUIRE(out.best.has_value());
    CHECK(out.best->cost == 10.0);
    CHECK(replay(t, out.best->actions) == 10.0);
    CHECK(budget.expanded == 10);
  }
}

TEST_CASE("every greedy mode finds a valid plan on the small tasks") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {
      {road_task(), 4.0}, {counter_task(), 4.0}, {mini_survey_task(), 23.0}, {grid_task(5), 8.0}};
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (Mode mode : {Mode::Lazy, Mode::Eager, Mode::Portfolio}) {
      for (const char* h : {"hadd", "hadd1", "hmrp", "hmrp1", "hmax", "blind"}) {
        for (bool preferred : {true, false}) {
          CAPTURE(static_cast<int>(mode));
          CAPTURE(h);
          CAPTURE(preferred);
          Budget budget(SearchLimits{});
          const auto out = greedy(t, h, mode, budget, preferred);
          CHECK(out.end == BestFirstOutcome::End::FirstPlan);
          REQUIRE(out.best.has_value());
          CHECK(replay(t, out.best->actions) == out.best->cost);
          CHECK(out.best->cost >= optimum - 1e-9);
        }
      }
    }
  }
}

TEST_CASE("the eager greedy engine orders like best_first_search: the same plan and expansions on the grid") {
  const auto g = grid_task(6);
  const CompiledTask t(g);
  Budget budget(SearchLimits{});
  const auto out = greedy(t, "hadd", Mode::Eager, budget);
  REQUIRE(out.best.has_value());
  CHECK(out.best->cost == 10.0);
  CHECK(budget.expanded == 10);  // as best_first_search's greedy test
}

TEST_CASE("greedy searches exhaust an unsolvable task and stop at their limits") {
  const auto g = parity_task();  // x in {0, 2, 4, 6, 8}, goal x = 5
  const CompiledTask t(g);
  for (Mode mode : {Mode::Lazy, Mode::Eager, Mode::Portfolio}) {
    CAPTURE(static_cast<int>(mode));
    Budget budget(SearchLimits{});
    const auto out = greedy(t, "blind", mode, budget, true, "blind");
    CHECK(out.end == BestFirstOutcome::End::Exhausted);
    CHECK_FALSE(out.best.has_value());
    // The five reachable states; the portfolio's turns go by time, so its other search has expanded up to 5 too
    // (a search notices that it is exhausted one turn after its last expansion).
    if (mode == Mode::Portfolio) {
      CHECK(budget.expanded >= 5);
      CHECK(budget.expanded <= 10);
    } else {
      CHECK(budget.expanded == 5);
    }
  }
  const auto big = grid_task(60);
  const CompiledTask tb(big);
  SearchLimits limits;
  limits.max_expansions = 100;
  Budget budget(limits);
  const auto out = greedy(tb, "blind", Mode::Portfolio, budget);
  CHECK(out.end == BestFirstOutcome::End::NodeLimit);
  CHECK(budget.expanded == 100);
}

TEST_CASE("greedy searches stop by memory before their lists' next growth would pass the limit") {
  TaskBuilder b;  // x += 2 forever, goal x = 5: infinitely many states
  const int x = b.variable("x", 0.0);
  b.action("inc2").effects.numeric = {eff(auvplan::model::NumericOp::Increase, x, num(2))};
  b.task.goal.numeric = {cmp(auvplan::model::Comparison::Equal, var(x), num(5))};
  const CompiledTask t(b.task);
  for (Mode mode : {Mode::Lazy, Mode::Eager, Mode::Portfolio}) {
    CAPTURE(static_cast<int>(mode));
    SearchLimits limits;
    limits.memory_limit_bytes = 4 << 20;
    Budget budget(limits);
    const auto out = greedy(t, "blind", mode, budget, true, "blind");
    CHECK(out.end == BestFirstOutcome::End::Memory);
    // The capacities held: never more than the limit, and at least a third of it (where every array would double at
    // once: old and new buffers); 2.5 MiB of the 4 here.
    CHECK(budget.peak_bytes <= limits.memory_limit_bytes);
    CHECK(budget.peak_bytes >= limits.memory_limit_bytes / 3);
  }
}

TEST_CASE("the planner's first-plan modes: greedy finds a plan, anytime still proves the optimum") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {
      {road_task(), 4.0}, {counter_task(), 4.0}, {mini_survey_task(), 23.0}, {grid_task(5), 8.0}};
  using FirstPlan = PlannerOptions::FirstPlan;
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (FirstPlan f : {FirstPlan::Eager, FirstPlan::Lazy, FirstPlan::Portfolio}) {
      for (Algorithm alg : {Algorithm::Greedy, Algorithm::Anytime}) {
        CAPTURE(static_cast<int>(f));
        CAPTURE(static_cast<int>(alg));
        PlannerOptions o;
        o.algorithm = alg;
        o.first_plan = f;
        const auto r = solve(t, o);
        REQUIRE(r.status == SearchStatus::Solved);
        CHECK(replay(t, r.plan->actions) == r.plan->cost);
        if (alg == Algorithm::Anytime) {
          CHECK(r.optimal);
          CHECK(r.plan->cost == doctest::Approx(optimum));
        } else {
          CHECK_FALSE(r.optimal);
        }
      }
    }
  }
}
