#include "planner/reachability.hpp"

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
