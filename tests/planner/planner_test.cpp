#include "planner/planner.hpp"

#include "planner/heuristic.hpp"

#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;
using auvplan::model::Comparison;
using auvplan::model::NumericOp;

namespace {
// x += 2 forever, goal x = 5: relaxed reachable, infinitely many states, never solvable.
auvplan::model::GroundTask endless_task() {
  TaskBuilder b;
  const int x = b.variable("x", 0.0);
  auto& a = b.action("inc2");
  a.effects.numeric = {eff(NumericOp::Increase, x, num(2))};
  b.task.goal.numeric = {cmp(Comparison::Equal, var(x), num(5))};
  return b.task;
}
}  // namespace

TEST_CASE("every algorithm solves the small tasks; A* and anytime prove the exact optimum") {
  const std::vector<std::pair<auvplan::model::GroundTask, double>> tasks = {
      {road_task(), 4.0}, {counter_task(), 4.0}, {mini_survey_task(), 23.0}, {grid_task(5), 8.0}};
  for (const auto& [g, optimum] : tasks) {
    const CompiledTask t(g);
    for (auto alg : {Algorithm::Greedy, Algorithm::WeightedAStar, Algorithm::AStar, Algorithm::Anytime}) {
      for (const char* h : {"hmax", "hadd", "hmrp", "blind", "oc"}) {
        PlannerOptions o;
        o.algorithm = alg;
        o.heuristic = h;
        if (alg == Algorithm::AStar && !make_heuristic(h, t)->admissible()) {
          CHECK_THROWS_AS(solve(t, o), auvplan::model::InputError);
          continue;
        }
        std::vector<double> reported;
        o.on_plan = [&](const Plan& p) { reported.push_back(p.cost); };
        const auto r = solve(t, o);
        CAPTURE(static_cast<int>(alg));
        CAPTURE(h);
        REQUIRE(r.status == SearchStatus::Solved);
        REQUIRE(r.plan.has_value());
        CHECK(replay(t, r.plan->actions) == r.plan->cost);
        CHECK(r.plan->cost >= optimum - 1e-9);
        REQUIRE_FALSE(reported.empty());
        CHECK(reported.back() == r.plan->cost);
        if (alg == Algorithm::AStar || alg == Algorithm::Anytime) {
          CHECK(r.optimal);
          CHECK(r.plan->cost == doctest::Approx(optimum));
        }
        if (alg == Algorithm::Greedy) CHECK_FALSE(r.optimal);
        CHECK(r.expanded > 0);
        CHECK(r.generated >= r.expanded);
      }
    }
  }
}

TEST_CASE("anytime refuses an inadmissible proving heuristic") {
  const auto t_ground = road_task();
  const CompiledTask t(t_ground);
  PlannerOptions o;
  o.admissible_heuristic = "hadd";
  CHECK_THROWS_AS(solve(t, o), auvplan::model::InputError);
}

TEST_CASE("unsolvable tasks are reported as such") {
  const auto parity_ground = parity_task();
  const CompiledTask parity(parity_ground);
  for (auto alg : {Algorithm::Greedy, Algorithm::AStar, Algorithm::Anytime}) {
    PlannerOptions o;
    o.algorithm = alg;
    o.heuristic = alg == Algorithm::AStar ? "hmax" : "hadd";
    const auto r = solve(parity, o);
    CHECK(r.status == SearchStatus::Unsolvable);
    CHECK_FALSE(r.plan.has_value());
    // x = 0, 2, 4; x = 6 is a recognised dead end (nothing decreases x). The first plan's portfolio (greedy,
    // anytime) runs two searches in turns by time: the one that ends has expanded 3, the other up to 3.
    if (alg == Algorithm::AStar) {
      CHECK(r.expanded == 3);
    } else {
      CHECK(r.expanded >= 3);
      CHECK(r.expanded <= 6);
    }
  }
  TaskBuilder b;
  b.task.goal.positive = {b.prop("never")};
  const CompiledTask never(b.task);
  const auto r = solve(never, {});
  CHECK(r.status == SearchStatus::Unsolvable);
  CHECK(r.expanded == 0);
}

TEST_CASE("the time limit is honoured within 5 %") {
  const auto g = endless_task();
  const CompiledTask t(g);
  PlannerOptions o;
  o.heuristic = "blind";
  // Four seconds: 5 % is then 200 ms, well above the clock-check granularity even under the sanitizers, and above
  // the stalls of this kind of VM (at 1 s, 3 of 10 runs on an idle machine once took 1.06-1.09 s; at 2 s, one CI run
  // took 2.134 s beside the tests that fill their memory limits; alone 2.005-2.018 s).
  o.limits.time_limit_s = 4.0;
  o.limits.memory_limit_bytes = std::size_t{1} << 40;
  const auto r = solve(t, o);
  CHECK(r.status == SearchStatus::Timeout);
  CHECK(r.time_s >= 4.0);
  CHECK(r.time_s <= 4.2);
}

TEST_CASE("node and memory limits give their status") {
  const auto g = endless_task();
  const CompiledTask t(g);
  PlannerOptions o;
  o.heuristic = "blind";  // the relaxation heuristics see that x > 5 is a dead end; blind search runs on
  o.limits.max_expansions = 1000;
  auto r = solve(t, o);
  CHECK(r.status == SearchStatus::NodeLimit);
  CHECK(r.expanded == 1000);
  o.limits.max_expansions = std::numeric_limits<std::uint64_t>::max();
  o.limits.memory_limit_bytes = 1 << 20;
  r = solve(t, o);
  CHECK(r.status == SearchStatus::Memory);
  // The search stops before its containers' next growth would cross the limit: it holds at most all of it, and at
  // least a third (where every array would double at once: old and new buffers). The portfolio's turns go by time.
  CHECK(r.peak_bytes <= o.limits.memory_limit_bytes);
  CHECK(r.peak_bytes >= o.limits.memory_limit_bytes / 3);
}

TEST_CASE("a limit hit after a plan was found keeps the plan, unproven") {
  const auto t_ground = grid_task(40);
  const CompiledTask t(t_ground);
  PlannerOptions o;
  o.heuristic = "hadd";
  o.admissible_heuristic = "blind";
  o.anytime_weights = {};
  o.limits.max_expansions = 200;  // greedy needs 78, blind A* far more
  const auto r = solve(t, o);
  CHECK(r.status == SearchStatus::Solved);
  CHECK(r.stopped == SearchStatus::NodeLimit);
  CHECK_FALSE(r.optimal);
  CHECK(r.plan->cost == 78.0);
  CHECK(r.expanded == 200);
}

TEST_CASE("the improvement phases leave the proving search its time (IPC 2023 farmland pfile1)") {
  // The greedy plan has 341 steps and is optimal; plan-space local search on it once used the whole limit, so the
  // proving A*, which needs a few hundred expansions, never ran and the plan was reported unproven.
  const std::string dir = std::string(AUVPLAN_SHARED_DIR) + "/benchmarks/ipc2023-numeric/farmland/";
  const auto domain = auvplan::model::read_domain_file(dir + "domain.pddl");
  const auto ground =
      auvplan::model::ground(domain, auvplan::model::read_problem_file(dir + "instances/pfile1.pddl", domain));
  const CompiledTask t(ground);
  PlannerOptions o;
  o.limits.time_limit_s = 4.0;
  const auto r = solve(t, o);
  REQUIRE(r.status == SearchStatus::Solved);
  CHECK(r.plan->cost == 341.0);
  CHECK(r.optimal);
  CHECK(r.time_s < 4.0);
}

TEST_CASE("the process memory bound stops building the heuristics' tables, before any search") {
  const auto g = counters_task(300);  // hadd alone polls its interrupt more than 40 times
  const CompiledTask t(g);
  PlannerOptions o;
  int reads = 0;
  o.limits.resident_bytes = [&] {
    ++reads;
    return std::size_t{1} << 40;  // always over the bound
  };
  o.limits.process_memory_limit_bytes = std::size_t{1} << 30;
  const auto r = solve(t, o);
  CHECK(r.status == SearchStatus::Memory);
  CHECK(r.stopped == SearchStatus::Memory);
  CHECK_FALSE(r.plan);
  CHECK(r.expanded == 0);
  CHECK(r.generated == 0);
  CHECK(reads == 1);  // read on every 16th poll of the guide's construction: the first read stops it
  // Under the bound: the same task is solved (greedy, first plan), the memory read while the tables are built.
  reads = 0;
  o.limits.resident_bytes = [&] {
    ++reads;
    return std::size_t{1} << 20;
  };
  o.algorithm = Algorithm::Greedy;
  const auto g2 = counters_task(20);
  const CompiledTask t2(g2);
  const auto solved = solve(t2, o);
  CHECK(solved.status == SearchStatus::Solved);
  REQUIRE(solved.plan);
  CHECK(solved.plan->cost == 210.0);
  CHECK(solved.plan->actions.size() == 210);
}

namespace {
// x and y from 0. inc2: x += 2 and dec2: x -= 2 (forever); incy: y += 1 when x = 0; odd: x += 1 when y = 1. Goal
// x = 5: only (incy odd inc2 inc2) and longer plans reach it (odd is the only way to an odd x), cost 4 (the plan's
// length). Guided by nothing (blind: every state alike), the first-plan searches never find it: the eager one
// expands its newest state first (dec2's, the last action) and runs down x = -2, -4, ...; the lazy one takes the
// newest state's first action (inc2) and runs up x = 2, 4, ...
auvplan::model::GroundTask hidden_plan_task() {
  TaskBuilder b;
  const int x = b.variable("x", 0.0), y = b.variable("y", 0.0);
  b.action("inc2").effects.numeric = {eff(NumericOp::Increase, x, num(2))};
  auto& incy = b.action("incy");
  incy.precondition.numeric = {cmp(Comparison::Equal, var(x), num(0))};
  incy.effects.numeric = {eff(NumericOp::Increase, y, num(1))};
  auto& odd = b.action("odd");
  odd.precondition.numeric = {cmp(Comparison::Equal, var(y), num(1))};
  odd.effects.numeric = {eff(NumericOp::Increase, x, num(1))};
  b.action("dec2").effects.numeric = {eff(NumericOp::Decrease, x, num(2))};
  b.task.goal.numeric = {cmp(Comparison::Equal, var(x), num(5))};
  return b.task;
}
constexpr int kInc2 = 0, kIncy = 1, kOdd = 2, kDec2 = 3;
}  // namespace

TEST_CASE("a fallback plan is the first plan when the first-plan search finds none in its share of the time") {
  const auto g = hidden_plan_task();
  const CompiledTask t(g);
  PlannerOptions o;
  o.heuristic = "blind";
  o.limits.time_limit_s = 1.0;
  o.limits.memory_limit_bytes = std::size_t{1} << 40;
  const auto without = solve(t, o);
  CHECK(without.status == SearchStatus::Timeout);
  CHECK_FALSE(without.plan);
  CHECK_FALSE(without.fallback_used);

  // A longer plan than the optimum: the schedule takes it at half the time, then its blind proof (pruned by the
  // fallback's cost) finds the optimum and proves it.
  o.fallback_plan = {kIncy, kOdd, kInc2, kInc2, kInc2, kDec2};  // x = 0, 1, 3, 5, 7, 5: cost 6
  REQUIRE(replay(t, o.fallback_plan) == 6.0);
  std::vector<double> reported;
  o.on_plan = [&](const Plan& p) { reported.push_back(p.cost); };
  const auto with = solve(t, o);
  REQUIRE(with.status == SearchStatus::Solved);
  CHECK(with.fallback_used);
  REQUIRE(with.plan);
  CHECK(with.plan->cost == 4.0);
  CHECK(replay(t, with.plan->actions) == 4.0);  // incy first, odd anywhere after it, two inc2
  CHECK(with.optimal);
  REQUIRE(reported.size() >= 2);
  CHECK(reported.front() == 6.0);  // the fallback, reported as the first plan
  CHECK(reported.back() == 4.0);
  // The first-plan search had half the time (fallback_after_share), the proof a few states after it.
  CHECK(with.time_s >= 0.5);
  CHECK(with.time_s < 0.9);
}

TEST_CASE("a fallback plan is used only when it reaches the goal, and only when the search finds no plan itself") {
  const auto g = hidden_plan_task();
  const CompiledTask t(g);
  PlannerOptions o;
  o.heuristic = "blind";
  o.limits.max_expansions = 1000;          // no time limit: the first-plan search stops at the node limit
  o.fallback_plan = {kIncy, kOdd, kInc2};  // x = 3: not the goal
  REQUIRE_FALSE(replay(t, o.fallback_plan));
  auto r = solve(t, o);
  CHECK(r.status == SearchStatus::NodeLimit);
  CHECK_FALSE(r.plan);
  CHECK_FALSE(r.fallback_valid);
  CHECK_FALSE(r.fallback_used);
  // A valid one, and the node limit reached by the first-plan search: the fallback is the plan, unproven.
  o.fallback_plan = {kIncy, kOdd, kInc2, kInc2, kInc2, kDec2};
  r = solve(t, o);
  REQUIRE(r.status == SearchStatus::Solved);
  CHECK(r.stopped == SearchStatus::NodeLimit);
  CHECK(r.fallback_valid);
  CHECK(r.fallback_used);
  CHECK_FALSE(r.optimal);
  REQUIRE(r.plan);
  CHECK(r.plan->cost == 6.0);
  CHECK(r.expanded == 1000);

  // Where the search finds its own first plan the fallback changes nothing: the same cost and proof (not always the
  // same plan of that cost: the first-plan portfolio's two searches take turns by measured time).
  const auto grid_ground = grid_task(5);
  const CompiledTask grid(grid_ground);
  PlannerOptions plain;
  const auto expected = solve(grid, plain);
  PlannerOptions seeded = plain;
  for (const char* step :
       {"(move c0_0 c1_0)", "(move c1_0 c0_0)", "(move c0_0 c0_1)", "(move c0_1 c0_2)", "(move c0_2 c0_3)",
        "(move c0_3 c0_4)", "(move c0_4 c1_4)", "(move c1_4 c2_4)", "(move c2_4 c3_4)", "(move c3_4 c4_4)"}) {
    for (std::size_t i = 0; i < grid_ground.actions.size(); ++i) {
      if (grid_ground.actions[i].to_string() == step) seeded.fallback_plan.push_back(static_cast<int>(i));
    }
  }
  REQUIRE(replay(grid, seeded.fallback_plan) == 10.0);
  const auto got = solve(grid, seeded);
  REQUIRE(got.plan);
  REQUIRE(expected.plan);
  CHECK_FALSE(got.fallback_used);
  CHECK(got.plan->cost == expected.plan->cost);
  CHECK(got.plan->cost == 8.0);
  CHECK(got.optimal == expected.optimal);
  CHECK(got.optimal);
}
