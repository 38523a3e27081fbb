#include <doctest/doctest.h>

#include <map>

#include "model/grounding.hpp"
#include "smt_problems.hpp"
#include "z3_binary.hpp"
#include "verify/deadlock.hpp"
#include "verify/loss.hpp"
#include "verify/optimality.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using Status = verify::LossResult::Status;

namespace {

struct Pair {
  model::Domain original_domain, option_domain;
  model::Problem original_problem, option_problem;
  model::GroundTask original, option;
};

template <typename MakeProblem>
Pair ground_pair(const model::SurveyDomainOptions& options, MakeProblem make) {
  Pair p{model::survey_domain(), model::survey_domain(options), make(model::SurveyDomainOptions{}), make(options),
         {}, {}};
  p.original = model::ground(p.original_domain, p.original_problem);
  p.option = model::ground(p.option_domain, p.option_problem);
  return p;
}

// "(survey wp0 wp1)" -> the plan step.
std::vector<verify::PlanStep> steps(const std::vector<std::string>& names) {
  std::vector<verify::PlanStep> out;
  for (const auto& n : names) {
    verify::PlanStep s;
    std::string word;
    for (char c : n.substr(1, n.size() - 2) + " ") {
      if (c != ' ') {
        word += c;
      } else if (!word.empty()) {
        (s.action.empty() ? s.action : s.arguments.emplace_back()) = word;
        word.clear();
      }
    }
    out.push_back(s);
  }
  return out;
}

std::string z3_answer(const std::string& smt2) {
#ifdef AUVPLAN_Z3_EXECUTABLE
  return test::z3_first_line(smt2);
#else
  (void)smt2;
  return "unsat\n";
#endif
}

}  // namespace

TEST_CASE("has_survey loses the hand-over plan (table 6-2, problem 4): state and forbidden original suffix") {
  const Pair p = ground_pair({.deadlock_free = true}, [](const auto& o) { return test::handover_problem(o); });
  // The original's optimum: start -> wp0, both legs, and the hand-over transit at the end: 3 + 20 + 5 + 22 + 11.
  const verify::SmtPlanResult best = verify::smt_cheapest_plan(p.original, {.bound = 6});
  REQUIRE(best.status == verify::SmtPlanResult::Status::Optimal);
  CHECK(best.cost->exact_string() == "61");
  CHECK(verify::smt_cheapest_plan(p.option, {.bound = 6}).status ==
        verify::SmtPlanResult::Status::NoPlanWithinBound);

  const verify::LossResult r = verify::check_loss(p.original, p.option);
  REQUIRE(r.status == Status::Lost);
  CHECK(r.global);
  CHECK(r.prefix_bound == 4);  // has_survey: no transit after the last survey
  CHECK(r.suffix_bound == 5);
  // Replay: the option's prefix is executable under the option, prefix + suffix is a plan of the original
  // domain, the suffix costs what the check says, and the option has no way on from the state at all.
  std::vector<verify::PlanStep> prefix = steps(r.option_prefix), whole = prefix;
  for (const auto& s : steps(r.original_suffix)) whole.push_back(s);
  const verify::ValidationResult under_option = verify::validate(p.option_domain, p.option_problem, prefix);
  CHECK((under_option.valid || under_option.failure->kind == verify::ValidationFailure::Kind::GoalFalse));
  CHECK(under_option.trace.size() == prefix.size() + 1);
  const verify::ValidationResult original = verify::validate(p.original_domain, p.original_problem, whole);
  REQUIRE(original.valid);
  const verify::ValidationResult original_prefix = verify::validate(p.original_domain, p.original_problem, prefix);
  REQUIRE(original_prefix.trace.size() == prefix.size() + 1);
  const auto time_at = [](const verify::State& s) { return s.value({"total_time", {}}); };
  CHECK(*time_at(original.trace.back()) - *time_at(original_prefix.trace.back()) == r.original_cost);
  // Every such loss ends with the transit that hands the data over, which has_survey forbids.
  REQUIRE_FALSE(r.original_suffix.empty());
  CHECK(r.original_suffix.back().rfind("(transit_comm ", 0) == 0);
  CHECK_FALSE(r.option_cost);
  MESSAGE("loss: prefix " << r.option_prefix.size() << " steps, suffix " << r.original_suffix.size() << " steps ("
                          << r.original_suffix.back() << "), " << r.iterations << " candidates, " << r.time_s << " s");
}

TEST_CASE("has_survey loses nothing on appendix C (no data to hand over)") {
  const Pair p = ground_pair({.deadlock_free = true}, [](const auto& o) { return test::appendix_c_problem(o); });
  const verify::LossResult r = verify::check_loss(p.original, p.option);
  CHECK(r.status == Status::LossFree);
  CHECK(r.global);
  CHECK(r.iterations > 1);  // the option's plans had to be found for the candidates
  CHECK(z3_answer(r.smt2) == "unsat\n");
}

TEST_CASE("the repaired option is deadlock-free for every bound and loses no plan") {
  const model::SurveyDomainOptions repaired{.deadlock_free_repaired = true};
  for (const bool handover : {true, false}) {
    CAPTURE(handover);
    const Pair p = handover ? ground_pair(repaired, [](const auto& o) { return test::handover_problem(o); })
                            : ground_pair(repaired, [](const auto& o) { return test::appendix_c_problem(o); });
    // Deadlock-free: no dead state within the execution-length bound, and no longer execution.
    const verify::DeadlockResult d = verify::find_deadlock(p.option, {.bound = 12});
    CHECK(d.status == verify::DeadlockResult::Status::ProvenFree);
    REQUIRE(d.longest_execution);
    // The mission may end with a transit to a surveyed waypoint: one more step than has_survey allows.
    CHECK(*d.longest_execution == (handover ? 5 : 6));
    CHECK(verify::find_deadlock(p.original, {.bound = 12}).status == verify::DeadlockResult::Status::Found);

    const verify::LossResult r = verify::check_loss(p.original, p.option);
    CHECK(r.status == Status::LossFree);
    CHECK(r.global);
    CHECK(z3_answer(r.smt2) == "unsat\n");
    // And the same optimal cost from the initial state, by the pure-SMT planner.
    const verify::SmtPlanResult a = verify::smt_cheapest_plan(p.original, {.bound = r.suffix_bound});
    const verify::SmtPlanResult b = verify::smt_cheapest_plan(p.option, {.bound = r.prefix_bound});
    REQUIRE(a.status == verify::SmtPlanResult::Status::Optimal);
    REQUIRE(b.status == verify::SmtPlanResult::Status::Optimal);
    CHECK(*a.cost == *b.cost);
    CHECK(a.cost->exact_string() == (handover ? "61" : "12"));
    MESSAGE(std::string(handover ? "handover" : "appendix C") << ": repaired loss-free in " << r.iterations << " candidates, "
                                                   << r.time_s << " s; deadlock-free in " << d.time_s << " s");
  }
}

TEST_CASE("a loss check between a task and itself is loss-free at once") {
  const model::GroundTask t = model::ground(model::survey_domain(), test::handover_problem());
  const verify::LossResult r = verify::check_loss(t, t, {.prefix_bound = 3, .suffix_bound = 5});
  CHECK(r.status == Status::LossFree);
  CHECK_FALSE(r.global);
  CHECK(r.prefix_bound == 3);
}
