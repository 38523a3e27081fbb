// The Task Planner call: plan, optimality flag and the h-max lower bound at the initial state.
#include "planner/system/task_planning.hpp"

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/survey_domain.hpp"

using namespace auvplan;
using namespace auvplan::system;

TEST_CASE("plan_task: an optimal plan's lower bound is its cost; h-max alone bounds it from below") {
  const auto m = generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/system/data/thesis_nofix.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  const model::Domain domain = model::survey_domain(g.options);
  const TaskPlanResult r = plan_task(domain, g.problem, 2.0);
  REQUIRE(r.status == TaskPlanResult::Status::Solved);
  REQUIRE(r.optimal);
  REQUIRE(r.lower_bound.has_value());
  CHECK(*r.lower_bound == r.cost);
  CHECK(r.steps.size() == 10);  // five legs, each a move and a survey
  // h-max at the initial state: a positive bound below the optimum (it ignores all but the costliest subgoal chain).
  REQUIRE(r.hmax_bound.has_value());
  CHECK(*r.hmax_bound > 0.0);
  CHECK(*r.hmax_bound < r.cost);
}
