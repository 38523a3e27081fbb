#include "planner/plan_improvement.hpp"

#include <doctest/doctest.h>

#include "planner/best_first_search.hpp"
#include "planner/planner.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;
using auvplan::model::Comparison;
using auvplan::model::NumericOp;

namespace {

int action_id(const auvplan::model::GroundTask& g, const std::string& text) {
  for (std::size_t a = 0; a < g.actions.size(); ++a)
    if (g.actions[a].to_string() == text) return static_cast<int>(a);
  FAIL("no action " << text);
  return -1;
}

Plan plan_of(const CompiledTask& t, const auvplan::model::GroundTask& g, const std::vector<std::string>& steps) {
  Plan p;
  for (const auto& s : steps) p.actions.push_back(action_id(g, s));
  const auto cost = replay(t, p.actions);
  REQUIRE(cost.has_value());
  p.cost = *cost;
  return p;
}

// Stages p0 -> p1 (cheap1: cost 1, x += 1 | dear1: cost 3) -> q1 (mid: cost 0) -> p2 (cheap2: cost 1, x += 1 |
// dear2: cost 2); goal p2 and x <= 1. Optimum 3 (cheap1 mid dear2); from (dear1 mid cheap2), cost 4, no change of
// one step or of two consecutive steps is both a plan and cheaper: only the two substitutions together are.
auvplan::model::GroundTask two_stage_task() {
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  const int x = b.variable("x", 0.0);
  const int p0 = b.prop("p0"), p1 = b.prop("p1"), q1 = b.prop("q1"), p2 = b.prop("p2");
  auto stage = [&](const std::string& name, int from, int to, double c, double dx) {
    auto& a = b.action(name);
    a.precondition.positive = {from};
    a.effects.del = {from};
    a.effects.add = {to};
    a.effects.numeric = {eff(NumericOp::Increase, cost, num(c))};
    if (dx != 0) a.effects.numeric.push_back(eff(NumericOp::Increase, x, num(dx)));
  };
  stage("cheap1", p0, p1, 1, 1);
  stage("dear1", p0, p1, 3, 0);
  stage("mid", p1, q1, 0, 0);
  stage("cheap2", q1, p2, 1, 1);
  stage("dear2", q1, p2, 2, 0);
  b.task.initial_true = {p0};
  b.task.goal.positive = {p2};
  b.task.goal.numeric = {cmp(Comparison::LessEqual, var(x), num(1))};
  b.minimize(var(cost));
  return b.task;
}

}  // namespace

TEST_CASE("local search replaces one step by two: the road a-d (10) becomes a-c-d (4)") {
  const auto g = road_task();
  const CompiledTask t(g);
  const Plan start = plan_of(t, g, {"(move a d)"});
  CHECK(start.cost == 10.0);
  std::vector<double> reported;
  PlanImprovementStats stats;
  const Budget budget(SearchLimits{});
  const Plan p = improve_plan(t, start, budget, [&](const Plan& q) { reported.push_back(q.cost); }, &stats);
  CHECK(p.cost == 4.0);
  CHECK(p.actions == plan_of(t, g, {"(move a c)", "(move c d)"}).actions);
  CHECK(replay(t, p.actions) == 4.0);
  REQUIRE_FALSE(reported.empty());
  for (std::size_t i = 1; i < reported.size(); ++i) CHECK(reported[i] < reported[i - 1]);
  CHECK(reported.back() == 4.0);
  CHECK(stats.improvements == static_cast<int>(reported.size()));
  CHECK(stats.evaluated > 0);
}

TEST_CASE("local search inserts a reset before a costly survey (state-dependent cost): 25 -> 23, the optimum") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  // s0 (5), reset (4), s1 (5), s2 at u = 3 (11): width 10 + 10 + 7 = 27.
  const Plan start = plan_of(t, g, {"(survey l0)", "(reset)", "(survey l1)", "(survey l2)"});
  CHECK(start.cost == 25.0);
  const Budget budget(SearchLimits{});
  const Plan p = improve_plan(t, start, budget, nullptr);
  CHECK(p.cost == 23.0);
  CHECK(p.actions.size() == 5);
  CHECK(replay(t, p.actions) == 23.0);
}

TEST_CASE("two non-adjacent substitutions, each useless alone, are found together") {
  const auto g = two_stage_task();
  const CompiledTask t(g);
  const Plan start = plan_of(t, g, {"(dear1)", "(mid)", "(cheap2)"});
  CHECK(start.cost == 4.0);
  const Budget budget(SearchLimits{});
  PlanImprovementStats stats;
  const Plan p = improve_plan(t, start, budget, nullptr, &stats);
  CHECK(p.cost == 3.0);
  CHECK(p.actions == plan_of(t, g, {"(cheap1)", "(mid)", "(dear2)"}).actions);
  CHECK(stats.improvements == 1);
}

TEST_CASE("a local optimum is returned unchanged and nothing is reported") {
  const auto g = road_task();
  const CompiledTask t(g);
  const Plan start = plan_of(t, g, {"(move a c)", "(move c d)"});
  int calls = 0;
  const Budget budget(SearchLimits{});
  const Plan p = improve_plan(t, start, budget, [&](const Plan&) { ++calls; });
  CHECK(p == start);
  CHECK(calls == 0);
}

TEST_CASE("local search stops at the time limit with a plan no worse than its input") {
  const auto g = grid_task(12);
  const CompiledTask t(g);
  // A detour: right along the top row and back, then the optimal path (22 steps) - 42 steps in all.
  std::vector<std::string> steps;
  for (int j = 0; j < 10; ++j) steps.push_back("(move c0_" + std::to_string(j) + " c0_" + std::to_string(j + 1) + ")");
  for (int j = 10; j > 0; --j) steps.push_back("(move c0_" + std::to_string(j) + " c0_" + std::to_string(j - 1) + ")");
  for (int i = 0; i < 11; ++i) steps.push_back("(move c" + std::to_string(i) + "_0 c" + std::to_string(i + 1) + "_0)");
  for (int j = 0; j < 11; ++j) steps.push_back("(move c11_" + std::to_string(j) + " c11_" + std::to_string(j + 1) + ")");
  const Plan start = plan_of(t, g, steps);
  CHECK(start.cost == 42.0);
  SearchLimits limits;
  limits.time_limit_s = 0.0;
  const Budget out_of_time(limits);
  const Plan stopped = improve_plan(t, start, out_of_time, nullptr);
  CHECK(stopped.cost <= start.cost);
  CHECK(replay(t, stopped.actions) == stopped.cost);
  const Budget unlimited(SearchLimits{});
  const Plan done = improve_plan(t, start, unlimited, nullptr);
  CHECK(done.cost == 22.0);  // every detour pair deleted
}

TEST_CASE("a search below a plan prefix returns plans that start with it; the best one under a-b costs 6") {
  const auto g = road_task();
  const CompiledTask t(g);
  auto h = make_heuristic("hmax", t);
  BestFirstOptions o;
  o.prune_with_h = true;
  o.prefix = {action_id(g, "(move a b)")};
  Budget budget(SearchLimits{});
  std::vector<double> reported;
  const auto out = best_first_search(t, *h, o, budget, [&](const Plan& p) {
    reported.push_back(p.cost);
    CHECK(p.actions.front() == o.prefix.front());
  });
  CHECK(out.end == BestFirstOutcome::End::Exhausted);
  REQUIRE(out.best.has_value());
  CHECK(out.best->cost == 6.0);
  CHECK(replay(t, out.best->actions) == 6.0);
  CHECK(reported.back() == 6.0);
  // Under an incumbent of 6, nothing below the prefix is cheaper; an inapplicable prefix has nothing below it.
  o.incumbent = 6.0;
  CHECK_FALSE(best_first_search(t, *h, o, budget, nullptr).best.has_value());
  o.incumbent.reset();
  o.prefix = {action_id(g, "(move c d)")};
  const auto none = best_first_search(t, *h, o, budget, nullptr);
  CHECK(none.end == BestFirstOutcome::End::Exhausted);
  CHECK_FALSE(none.best.has_value());
}

TEST_CASE("anytime schedule: every combination of early proof, restarts and neighbourhood search proves the optimum") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {
      {road_task(), 4.0}, {counter_task(), 4.0}, {mini_survey_task(), 23.0}, {two_stage_task(), 3.0}};
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (std::uint64_t early : {0, 1000}) {
      for (std::uint64_t lns : {0, 1, 100000}) {
        for (bool restarts : {false, true}) {
          for (bool polish : {false, true}) {
            PlannerOptions o;
            o.early_proof_max_expansions = early;
            o.neighbourhood_max_expansions = lns;
            if (!restarts) o.anytime_weights.clear();
            o.improve_plans = polish;
            const auto r = solve(t, o);
            CAPTURE(early);
            CAPTURE(lns);
            CAPTURE(restarts);
            CAPTURE(polish);
            REQUIRE(r.plan.has_value());
            CHECK(r.optimal);
            CHECK(r.plan->cost == doctest::Approx(optimum));
            CHECK(replay(t, r.plan->actions) == r.plan->cost);
          }
        }
      }
    }
  }
}

TEST_CASE("with only the neighbourhood search after the first plan, its exhausted sweep proves the optimum") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  PlannerOptions o;
  o.early_proof_max_expansions = 0;
  o.anytime_weights.clear();
  o.improve_plans = false;
  o.neighbourhood_max_expansions = 100000;
  const auto r = solve(t, o);
  REQUIRE(r.plan.has_value());
  CHECK(r.optimal);
  CHECK(r.plan->cost == 23.0);
  CHECK(r.stopped == SearchStatus::Solved);
}

TEST_CASE("greedy action elimination removes a detour whose steps are apart") {
  // u drives out and back (cost 1 each) around v's drive, which the goal needs; work needs u at home.
  TaskBuilder b;
  const int cost = b.variable("total-cost", 0.0);
  const int u_home = b.prop("u-home"), u_away = b.prop("u-away"), v_home = b.prop("v-home"),
            v_away = b.prop("v-away"), done = b.prop("done");
  auto drive = [&](const std::string& name, int from, int to) {
    auto& a = b.action(name);
    a.precondition.positive = {from};
    a.effects.del = {from};
    a.effects.add = {to};
    a.effects.numeric = {eff(NumericOp::Increase, cost, num(1))};
  };
  drive("u-out", u_home, u_away);
  drive("u-back", u_away, u_home);
  drive("v-out", v_home, v_away);
  drive("v-back", v_away, v_home);
  auto& work = b.action("work");
  work.precondition.positive = {u_home};
  work.effects.add = {done};
  work.effects.numeric = {eff(NumericOp::Increase, cost, num(1))};
  b.task.initial_true = {u_home, v_home};
  b.task.goal.positive = {done, v_away};
  b.minimize(var(cost));
  const auto g = b.task;
  const CompiledTask t(g);
  // Deleting (u-out) alone or with (v-out) breaks (u-back) or the goal, and no replacement of one or two steps
  // keeps the plan executable and cheaper; the elimination deletes (u-out) and skips (u-back).
  const Plan start = plan_of(t, g, {"(u-out)", "(v-out)", "(u-back)", "(work)"});
  CHECK(start.cost == 4.0);
  const Budget budget(SearchLimits{});
  PlanImprovementStats stats;
  const Plan p = improve_plan(t, start, budget, nullptr, &stats);
  CHECK(p.cost == 2.0);
  CHECK(p.actions == plan_of(t, g, {"(v-out)", "(work)"}).actions);
  CHECK(stats.improvements == 1);
}
