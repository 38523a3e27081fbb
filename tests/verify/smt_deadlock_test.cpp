#include <doctest/doctest.h>

#include "model/grounding.hpp"
#include "smt_problems.hpp"
#include "z3_binary.hpp"
#include "verify/deadlock.hpp"
#include "verify/evaluator.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using Status = verify::DeadlockResult::Status;

namespace {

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

// The validator confirms the trace: every step applicable, then no action applicable (for every binding of every
// schema) and the goal false.
void confirm_deadlock(const model::Domain& domain, const model::Problem& problem, const model::GroundTask& task,
                      const verify::DeadlockResult& r) {
  const verify::ValidationResult v = verify::validate(domain, problem, steps(task, r.actions));
  REQUIRE(v.failure);
  CHECK(v.failure->kind == verify::ValidationFailure::Kind::GoalFalse);
  REQUIRE(v.trace.size() == r.actions.size() + 1);
  const verify::State& dead = v.trace.back();
  const verify::Evaluator ev(domain, problem);
  for (const auto& a : domain.actions)
    ev.for_each_binding(a.parameters, {}, [&](const verify::Binding& b) {
      INFO(a.name);
      CHECK_FALSE(ev.holds(a.precondition, b, dead));
      return true;
    });
}

}  // namespace

TEST_CASE("the thesis deadlock (figure 6-10) is found on the appendix C problem and confirmed by the validator") {
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = test::appendix_c_problem();
  const model::GroundTask task = model::ground(domain, problem);
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 10});
  REQUIRE(r.status == Status::Found);
  // survey, transit, survey, then a transit back to a waypoint whose leg is done.
  CHECK(r.bound == 4);
  REQUIRE(r.trace.size() == 4);
  CHECK(r.trace[0].rfind("(survey ", 0) == 0);
  CHECK(r.trace[2].rfind("(survey ", 0) == 0);
  confirm_deadlock(domain, problem, task, r);
  MESSAGE("appendix C deadlock: " << r.trace[0] << " " << r.trace[1] << " " << r.trace[2] << " " << r.trace[3]
                                  << " in " << r.time_s << " s");
}

TEST_CASE("the deadlock-free option (has_survey) is proven deadlock-free for every bound on appendix C") {
  const model::SurveyDomainOptions options{.deadlock_free = true};
  const model::GroundTask task = model::ground(model::survey_domain(options), test::appendix_c_problem(options));
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 10});
  CHECK(r.status == Status::ProvenFree);
  // Three surveys, two transits between them: no execution has more than 5 steps.
  REQUIRE(r.longest_execution);
  CHECK(*r.longest_execution == 5);
  CHECK(verify::execution_length_bound(task) == 5);
}

TEST_CASE("thesis-size problem: the deadlock is found on the original domain") {
  const model::Domain domain = model::survey_domain();
  const model::Problem problem = test::thesis_size_problem();
  const model::GroundTask task = model::ground(domain, problem);
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 12});
  REQUIRE(r.status == Status::Found);
  CHECK(r.bound == 5);  // the vehicle starts with a transit
  confirm_deadlock(domain, problem, task, r);
  MESSAGE("thesis-size deadlock (" << task.actions.size() << " ground actions) found in " << r.time_s << " s");
}

TEST_CASE("thesis-size problem: a survey blocked by the data threshold is a deadlock in both domains") {
  // Not the thesis's deadlock: after three legs (93.24 bytes on board) a plain transit leaves the vehicle where
  // survey needs total_data + 31.08 < 100 and no transit may follow a transit. has_survey does not remove it.
  for (const bool deadlock_free : {false, true}) {
    const model::SurveyDomainOptions options{.deadlock_free = deadlock_free};
    const model::Domain domain = model::survey_domain(options);
    const model::Problem problem = test::thesis_size_problem(options);
    const model::GroundTask task = model::ground(domain, problem);
    const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 12});
    REQUIRE(r.status == Status::Found);
    confirm_deadlock(domain, problem, task, r);
    if (deadlock_free) {
      CHECK(r.bound == 7);
      CHECK(r.trace.back().rfind("(transit ", 0) == 0);
    }
  }
}

TEST_CASE("thesis-size problem: has_survey forbids the final hand-over transit (table 6-2, problem 4)") {
  // With a threshold that never binds, the only dead end left is the one item 8 of issue 8 predicts: the last
  // survey leaves data on board and has_survey forbids every transit, so the goal (total_data <= 0) is lost.
  const model::SurveyDomainOptions options{.deadlock_free = true};
  const model::Domain domain = model::survey_domain(options);
  const model::Problem problem = test::thesis_size_problem(options, true, 1000);
  const model::GroundTask task = model::ground(domain, problem);
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 12});
  REQUIRE(r.status == Status::Found);
  confirm_deadlock(domain, problem, task, r);
  CHECK(r.bound == 10);
  CHECK(r.trace.back().rfind("(survey ", 0) == 0);
}

TEST_CASE("goal actions of a disjunctive goal are no steps: the dead end is found, bounds count real actions") {
  const model::Domain domain = model::read_domain(test::kCorridorDomain);
  const model::Problem problem = model::read_problem(test::kCorridorProblem, domain);
  const model::GroundTask task = model::ground(domain, problem);
  REQUIRE(task.statistics.goal_actions == 2);
  // At p3 no real action applies and the goal is false, although the goal action (#goal 1 2) is applicable: a
  // dead end (counting the goal action as "some action applies" would hide it, and it could repeat forever).
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 6});
  REQUIRE(r.status == Status::Found);
  CHECK(r.bound == 2);
  CHECK(r.trace == std::vector<std::string>{"(move p0 p1)", "(move p1 p3)"});
  confirm_deadlock(domain, problem, task, r);
  // The longest execution has 3 real steps; with goal actions as steps there would be no bound at all.
  CHECK(verify::execution_length_bound(task, 10) == 3);
}

TEST_CASE("k-induction proves deadlock-freedom for every bound where executions never end (ring)") {
  const model::Domain domain = model::read_domain(test::kRingDomain);
  const model::GroundTask task = model::ground(domain, model::read_problem(test::kRingProblem, domain));
  REQUIRE(task.actions.size() == 3);
  CHECK_FALSE(verify::execution_length_bound(task, 20));  // the token moves forever
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 3, .max_depth = 20});
  CHECK(r.status == Status::ProvenFree);
  REQUIRE(r.induction_depth);
  CHECK(*r.induction_depth == 1);
  CHECK_FALSE(r.longest_execution);
  CHECK(r.bound == 3);
  CHECK(r.trace.empty());
  // The step query alone: k = 1 holds (k = 0 would claim no state at all is dead: false, the empty ring).
  CHECK(verify::induction_step_holds(task, 1) == true);
  CHECK(verify::induction_step_holds(task, 0) == false);
#ifdef AUVPLAN_Z3_EXECUTABLE
  CHECK(test::z3_first_line(r.smt2) == "unsat\n");
#endif
  // Without the search for every bound: only the bound is claimed.
  const verify::DeadlockResult bounded = verify::find_deadlock(task, {.bound = 3, .for_all_bounds = false});
  CHECK(bounded.status == Status::NoneWithinBound);
  CHECK_FALSE(bounded.induction_depth);
}

TEST_CASE("where k-induction cannot prove freedom (a counter that is deadlock-free over the integers only), unknown") {
  const model::Domain domain = model::read_domain(test::kCounterDomain);
  const model::GroundTask task = model::ground(domain, model::read_problem(test::kCounterProblem, domain));
  // No dead state within 14 steps (counting to 10, resetting, counting on), and none really: but no proof.
  const verify::DeadlockResult r = verify::find_deadlock(task, {.bound = 14, .max_depth = 24, .induction_depth = 6});
  CHECK(r.status == Status::NoneWithinBound);
  CHECK(r.bound == 14);
  CHECK_FALSE(r.induction_depth);
  CHECK_FALSE(r.longest_execution);
  CHECK(r.reason == "for every bound: unknown (no execution-length bound within 24 steps; k-induction step fails "
                    "for k <= 6)");
  for (int k = 1; k <= 6; ++k) CHECK(verify::induction_step_holds(task, k) == false);
}
