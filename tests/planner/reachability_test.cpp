#include "planner/reachability.hpp"

#include <algorithm>
#include <doctest/doctest.h>

#include "planner/compiled_task.hpp"
#include "test_tasks.hpp"

using namespace auvplan::planner;
using namespace auvplan::planner::test;
using auvplan::model::Comparison;
using auvplan::model::NumericOp;

TEST_CASE("interval relaxation widens repeated increases and joins assignments") {
  const auto g = mini_survey_task();
  const CompiledTask t(g);
  const auto r = relaxed_reachability(t);
  const Interval u = r.bounds[t.slot_of(1)];
  CHECK(u.lo == 0.0);
  CHECK(u.hi == Interval::kInf);
  CHECK(r.goal);
  CHECK(r.actions == std::vector<bool>{true, true, true, true});
}

TEST_CASE("unreachable facts, actions and goal") {
  TaskBuilder b;
  const int p = b.prop("p"), q = b.prop("q"), goal = b.prop("goal");
  const int x = b.variable("x", 5.0);
  auto& a = b.action("a");
  a.precondition.positive = {p};
  a.effects.add = {q};
  auto& c = b.action("needs-goal");
  c.precondition.positive = {goal};
  c.effects.add = {p};
  auto& d = b.action("needs-big-x");
  d.precondition.numeric = {cmp(Comparison::Greater, var(x), num(6))};
  d.effects.add = {goal};
  auto& e = b.action("shrink");
  e.effects.numeric = {eff(NumericOp::Assign, x, num(1))};
  b.task.initial_true = {p};
  b.task.goal.positive = {goal};
  const CompiledTask t(b.task);
  const auto r = relaxed_reachability(t);
  CHECK(r.facts == std::vector<bool>{true, true, false});
  CHECK(r.actions == std::vector<bool>{true, false, false, true});
  CHECK(r.bounds[t.slot_of(x)] == Interval{1.0, 5.0});
  CHECK_FALSE(r.goal);
  CHECK_FALSE(t.goal_relaxed_reachable());
}

TEST_CASE("an interrupt stops the relaxed reachability; one that never fires changes nothing") {
  const auto g = grid_task(40);  // 6240 actions: at least one poll within every round
  const CompiledTask t(g);
  const RelaxedReachability plain = relaxed_reachability(t);
  CallCounter never;
  const RelaxedReachability polled = relaxed_reachability(t, never.callback());
  CHECK(polled.facts == plain.facts);
  CHECK(polled.actions == plain.actions);
  CHECK(polled.goal == plain.goal);
  CHECK(plain.goal);
  CHECK(std::count(plain.facts.begin(), plain.facts.end(), true) == 1600);
  // One poll when it starts, then one per 4096 actions visited over all rounds.
  REQUIRE(never.calls >= 2);
  CHECK(never.calls < 1 + 40 * 6240 / 4096);
  for (int fire_at : {1, 2, never.calls}) {
    CAPTURE(fire_at);
    CallCounter fires{fire_at};
    CHECK_THROWS_AS(relaxed_reachability(t, fires.callback()), Interrupted);
    CHECK(fires.calls == fire_at);  // stopped at the poll that fired
  }
}
