#include "planner/cost_model.hpp"

#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "planner/compiled_task.hpp"
#include "planner/planner.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;
using auvplan::model::NumericOp;

TEST_CASE("total-cost is a projected cost variable with constant, monotone costs") {
  const auto g = road_task();
  const CompiledTask t(g);
  CHECK(t.cost_model().has_metric);
  CHECK(t.cost_model().projected == std::vector<bool>{true});
  CHECK(t.monotone_cost());
  CHECK(t.actions()[0].cost.evaluate(static_cast<const double*>(nullptr)) == 1.0);  // move a b
  CHECK(t.actions()[0].cost_lower_bound == 1.0);
  CHECK(t.metric_value(4.0) == 4.0);
}

TEST_CASE("state-dependent survey cost: projected time, lower bound over the relaxed bounds") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  CHECK(t.cost_model().projected == std::vector<bool>{true, false, false});
  CHECK(t.slots() == 2);
  CHECK(t.monotone_cost());  // u >= 0 in every reachable state, so 5 + 2u >= 5
  CHECK(t.actions()[0].cost_lower_bound == 5.0);
  CHECK(t.actions()[3].cost_lower_bound == 4.0);
  double values[2] = {0, 0};
  values[t.slot_of(1)] = 6.0;
  CHECK(t.actions()[0].cost.evaluate(values) == 17.0);
}

TEST_CASE("a metric variable that is read stays in the state; its changes are the cost") {
  TaskBuilder b;
  const int fuel = b.variable("fuel", 10.0);
  auto& a = b.action("burn");
  a.precondition.numeric = {cmp(auvplan::model::Comparison::GreaterEqual, var(fuel), num(3))};
  a.effects.numeric = {eff(NumericOp::Decrease, fuel, num(3))};
  b.maximize(var(fuel));  // maximise the fuel left: every burn costs 3
  const CompiledTask t(b.task);
  CHECK(t.cost_model().projected == std::vector<bool>{false});
  CHECK(t.monotone_cost());
  const double v[1] = {10.0};
  CHECK(t.actions()[0].cost.evaluate(v) == 3.0);
  CHECK(t.metric_value(0.0) == 10.0);
  CHECK(t.metric_value(3.0) == 7.0);
}

TEST_CASE("decreasing cost or maximised reward is not monotone") {
  TaskBuilder b;
  const int score = b.variable("score", 0.0);
  auto& a = b.action("earn");
  a.effects.numeric = {eff(NumericOp::Increase, score, num(1))};
  b.maximize(var(score));
  const CompiledTask t(b.task);
  CHECK(t.cost_model().projected == std::vector<bool>{true});
  CHECK_FALSE(t.monotone_cost());
  CHECK(t.actions()[0].cost_lower_bound == -1.0);
  CHECK(t.metric_value(-2.0) == 2.0);
}

TEST_CASE("without metric every action costs 1; a nonlinear metric has no static bound") {
  const auto g = parity_task();
  const CompiledTask t(g);
  CHECK_FALSE(t.cost_model().has_metric);
  CHECK(t.actions()[0].cost_lower_bound == 1.0);
  CHECK(t.monotone_cost());

  TaskBuilder b;
  const int x = b.variable("x", 1.0), y = b.variable("y", 2.0);
  auto& a = b.action("grow");
  a.effects.numeric = {eff(NumericOp::Increase, x, num(1))};
  b.minimize(mul(var(x), var(y)));
  const CompiledTask n(b.task);
  CHECK(n.cost_model().nonlinear);
  CHECK_FALSE(n.monotone_cost());
  ApplyScratch s;
  Word bits[1];
  double out[2];
  double cost = 0;
  REQUIRE(n.apply(0, n.initial_bits().data(), n.initial_values().data(), bits, out, cost, s));
  CHECK(cost == 2.0);  // (2 * 2) - (1 * 2)
  CHECK(n.metric_value(cost) == 4.0);
}

// The grounder's two compilations (docs/grounding.md): (total-time) in the metric is a counter every step increases
// by 1, so each step costs the coefficient of total-time; a goal disjunction becomes goal actions, which cost nothing.
TEST_CASE("grounded total-time costs its coefficient per step; auxiliary goal actions cost nothing") {
  using namespace auvplan::model;
  const Domain d = read_domain(
      "(define (domain line) (:requirements :fluents) (:functions (x) (fuel))\n"
      "  (:action up :effect (and (increase (x) 1) (increase (fuel) 2)))\n"
      "  (:action down :effect (and (decrease (x) 1) (increase (fuel) 1))))",
      "line.pddl");
  auto task_for = [&](const std::string& metric) {
    const Problem p = read_problem("(define (problem p) (:domain line) (:init (= (x) 0) (= (fuel) 0))\n"
                                   "  (:goal (not (= (x) 0))) " + metric + ")",
                                   d, "p.pddl");
    return ground(d, p);
  };
  const GroundTask timed = task_for("(:metric minimize (+ (* 5 (total-time)) (fuel)))");
  REQUIRE(timed.actions.size() == 4);  // up, down, and the goal actions for x < 0 and x > 0
  const CompiledTask t(timed);
  CHECK(t.cost_model().has_metric);
  CHECK(t.cost_model().projected == std::vector<bool>{false, true, true});  // x is read; fuel, total-time are not
  CHECK(t.monotone_cost());
  const double none[1] = {0.0};
  CHECK(t.actions()[0].cost.evaluate(none) == 7.0);  // up: 5 * 1 + 2
  CHECK(t.actions()[1].cost.evaluate(none) == 6.0);  // down: 5 * 1 + 1
  CHECK(t.actions()[2].cost.evaluate(none) == 0.0);
  CHECK(t.actions()[3].cost.evaluate(none) == 0.0);
  PlannerOptions o;
  o.algorithm = Algorithm::AStar;
  o.heuristic = "hmax";
  const auto r = solve(t, o);
  REQUIRE(r.plan);
  CHECK(r.optimal);
  CHECK(r.plan->cost == 6.0);  // down, then the goal action for x < 0
  CHECK(r.plan->actions == std::vector<int>{1, 2});

  const GroundTask untimed = task_for("");
  const CompiledTask u(untimed);
  CHECK_FALSE(u.cost_model().has_metric);
  CHECK(u.actions()[0].cost_lower_bound == 1.0);
  CHECK(u.actions()[2].cost_lower_bound == 0.0);
  const auto ru = solve(u, o);
  REQUIRE(ru.plan);
  CHECK(ru.plan->cost == 1.0);  // one step; the goal action is not counted
  CHECK(ru.plan->actions.size() == 2);
}

TEST_CASE("analyse_metric: an interrupt stops it at any of its polls; one that never fires changes nothing") {
  const auto g = counters_task(3000);
  const CostModel plain = analyse_metric(g);
  CallCounter never;
  const CostModel polled = analyse_metric(g, never.callback());
  // One poll as it starts, then one per 4096 of the 3 x 3000 action visits (reads, increases, costs).
  CHECK(never.calls == 3);
  CHECK(polled.projected == plain.projected);
  CHECK(plain.projected[0]);  // total-cost
  REQUIRE(polled.action_cost.size() == 3000);
  CHECK(polled.action_cost == plain.action_cost);
  for (int fire_at : {1, 2, 3}) {
    CAPTURE(fire_at);
    CallCounter fires{fire_at};
    CHECK_THROWS_AS(analyse_metric(g, fires.callback()), Interrupted);
    CHECK(fires.calls == fire_at);
  }
}
