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
  const auto ground = auvplan::model::ground(domain, auvplan::model::read_problem_file(dir + "instances/pfile1.pddl", domain));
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
