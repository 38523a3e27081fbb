#include <doctest/doctest.h>


#include "../planner/test_tasks.hpp"
#include "model/grounding.hpp"
#include "planner/planner.hpp"
#include "smt_problems.hpp"
#include "z3_binary.hpp"
#include "verify/deadlock.hpp"
#include "verify/optimality.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using verify::OptimalityResult;
using verify::Rational;
using verify::SmtPlanResult;

namespace {

// The heuristic planner's proven-optimal cost.
double heuristic_optimum(const model::GroundTask& task) {
  const planner::CompiledTask compiled(task);
  planner::PlannerOptions options;
  options.limits.time_limit_s = 20;
  const planner::SearchResult r = planner::solve(compiled, options);
  REQUIRE(r.status == planner::SearchStatus::Solved);
  REQUIRE(r.optimal);
  return r.plan->cost;
}

std::vector<verify::PlanStep> steps(const model::GroundTask& task, const std::vector<int>& ids) {
  std::vector<verify::PlanStep> out;
  for (int id : ids) {
    verify::PlanStep s;
    s.action = task.actions[static_cast<std::size_t>(id)].schema;
    s.arguments = task.actions[static_cast<std::size_t>(id)].arguments;
    out.push_back(s);
  }
  return out;
}

}  // namespace

TEST_CASE("pure-SMT planner agrees with the heuristic planner on the planner's catalogue") {
  struct Case {
    const char* name;
    model::GroundTask task;
    int bound;
    double expected;
  };
  const Case cases[] = {{"road", planner::test::road_task(), 3, 4},
                        {"counter", planner::test::counter_task(), 4, 4},
                        {"mini_survey", planner::test::mini_survey_task(), 6, 23},
                        {"grid 3", planner::test::grid_task(3), 5, 4}};
  for (const auto& c : cases) {
    INFO(c.name);
    const SmtPlanResult r = verify::smt_cheapest_plan(c.task, {.bound = c.bound});
    REQUIRE(r.status == SmtPlanResult::Status::Optimal);
    CHECK(r.cost->to_double() == doctest::Approx(c.expected));
    CHECK(r.cost->to_double() == doctest::Approx(heuristic_optimum(c.task)));
    CHECK(r.certificate.status == OptimalityResult::Status::Proven);
  }
}

TEST_CASE("pure-SMT planner on the appendix C problem: optimal over all plans (bound = execution-length bound)") {
  for (const bool deadlock_free : {false, true}) {
    const model::SurveyDomainOptions options{.deadlock_free = deadlock_free};
    const model::Domain domain = model::survey_domain(options);
    const model::Problem problem = test::appendix_c_problem(options);
    const model::GroundTask task = model::ground(domain, problem);
    const auto bound = verify::execution_length_bound(task);
    REQUIRE(bound);
    const SmtPlanResult r = verify::smt_cheapest_plan(task, {.bound = *bound});
    REQUIRE(r.status == SmtPlanResult::Status::Optimal);
    // Two legs of 5 m at 1 m/s, the GPS transit (2 s) between them resetting the uncertainty, so each leg covers
    // the full 6 m: 5 + 2 + 5 = 12; three legs with plain transits would cost more.
    CHECK(*r.cost == Rational(12));
    CHECK(r.plan.size() == 3);
    CHECK(r.queries < 20);
    CHECK(r.cost->to_double() == doctest::Approx(heuristic_optimum(task)));
    // The validator agrees with the plan and its cost.
    const verify::ValidationResult v = verify::validate(domain, problem, steps(task, r.actions));
    INFO(v.summary());
    REQUIRE(v.valid);
    CHECK(*v.metric == *r.cost);
  }
}

TEST_CASE("certify_cost: proves the optimum, improves a worse claim, and z3 re-checks the script") {
  const model::Domain domain = model::survey_domain();
  const model::GroundTask task = model::ground(domain, test::appendix_c_problem());
  const OptimalityResult proven = verify::certify_cost(task, Rational(12), {.bound = 6});
  CHECK(proven.status == OptimalityResult::Status::Proven);
  const OptimalityResult improved = verify::certify_cost(task, Rational(25), {.bound = 6, .tolerance = Rational(1)});
  REQUIRE(improved.status == OptimalityResult::Status::Improved);
  CHECK(*improved.better_cost < Rational(24));
  const verify::ValidationResult v =
      verify::validate(domain, test::appendix_c_problem(), steps(task, improved.better_actions));
  REQUIRE(v.valid);
  CHECK(*v.metric == *improved.better_cost);
#ifdef AUVPLAN_Z3_EXECUTABLE
  CHECK(test::z3_first_line(proven.smt2) == "unsat\n");
#endif
}

TEST_CASE("disjunctive goal: plan length and step bound count real actions, goal actions never appear") {
  const model::Domain domain = model::read_domain(test::kCorridorDomain);
  const model::Problem problem = model::read_problem(test::kCorridorProblem, domain);
  const model::GroundTask task = model::ground(domain, problem);
  REQUIRE(task.statistics.goal_actions == 2);
  REQUIRE_FALSE(task.metric);  // the cost is the plan length
  // Three real steps within a bound of 3 (with the goal action as a step the plan would need 4 and cost 4).
  const SmtPlanResult r = verify::smt_cheapest_plan(task, {.bound = 3});
  REQUIRE(r.status == SmtPlanResult::Status::Optimal);
  CHECK(*r.cost == Rational(3));
  CHECK(r.plan == std::vector<std::string>{"(move p0 p1)", "(move p1 p2)", "(finish p2)"});
  CHECK(r.cost->to_double() == doctest::Approx(heuristic_optimum(task)));
  CHECK(verify::smt_cheapest_plan(task, {.bound = 2}).status == SmtPlanResult::Status::NoPlanWithinBound);
  const verify::ValidationResult v = verify::validate(domain, problem, steps(task, r.actions));
  INFO(v.summary());
  CHECK(v.valid);
  // Nothing cheaper than 3 (certificate), and a claim of 4 is improved to 3.
  CHECK(verify::certify_cost(task, Rational(3), {.bound = 3}).status == OptimalityResult::Status::Proven);
  const OptimalityResult improved = verify::certify_cost(task, Rational(4), {.bound = 3});
  REQUIRE(improved.status == OptimalityResult::Status::Improved);
  CHECK(*improved.better_cost == Rational(3));
  CHECK(improved.better_plan.size() == 3);
}
