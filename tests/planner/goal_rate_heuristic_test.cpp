// "goalrate" (planner/goal_rate_heuristic.hpp): the least cost per unit of a numeric goal's shortfall, and the turns
// a growing action takes with the action that re-enables it.
#include "planner/goal_rate_heuristic.hpp"

#include <doctest/doctest.h>

#include "planner/planner.hpp"
#include "tests/planner/test_tasks.hpp"

using namespace auvplan;
using namespace auvplan::planner;

namespace {

double h_of(const CompiledTask& task, GoalRateHeuristic& h, double x_value, int slot) {
  std::vector<double> values = task.initial_values();
  values[static_cast<std::size_t>(slot)] = x_value;
  return h.evaluate(StateView{task.initial_bits().data(), values.data()});
}

}  // namespace

TEST_CASE("goalrate: the counter needs x >= 7; inc2 grows it at 1/2 per unit, inc3 at 2/3: 7/2 at x = 0") {
  const auto ground = test::counter_task();
  const CompiledTask task(ground);
  GoalRateHeuristic h(task);
  CHECK(h.admissible());
  const int x = task.slot_of(0);
  CHECK(h_of(task, h, 0.0, x) == doctest::Approx(3.5));  // the optimum is 4 (inc2 x 4, or inc2 x 2 + inc3)
  CHECK(h_of(task, h, 5.0, x) == doctest::Approx(1.0));
  CHECK(h_of(task, h, 7.0, x) == 0.0);
  CHECK(h_of(task, h, 9.0, x) == 0.0);
}

TEST_CASE("goalrate: the mini survey's width 24 at most 10 a leg for at least 5 each: 12 of the optimum 23") {
  const auto ground = test::mini_survey_task();
  const CompiledTask task(ground);
  GoalRateHeuristic h(task);
  CHECK(h.evaluate(StateView{task.initial_bits().data(), task.initial_values().data()}) == doctest::Approx(12.0));
  PlannerOptions o;
  o.algorithm = Algorithm::AStar;
  o.heuristic = "goalrate";
  const SearchResult r = solve(task, o);
  REQUIRE(r.plan);
  CHECK(r.optimal);
  CHECK(r.plan->cost == doctest::Approx(23.0));
}

TEST_CASE("goalrate: 0 without a numeric goal") {
  const auto ground = test::road_task();
  const CompiledTask task(ground);
  GoalRateHeuristic h(task);
  CHECK(h.evaluate(StateView{task.initial_bits().data(), task.initial_values().data()}) == 0.0);
}
