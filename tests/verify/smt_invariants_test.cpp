#include <doctest/doctest.h>

#include <algorithm>
#include <iostream>

#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "smt_problems.hpp"
#include "verify/counterexample_problem.hpp"
#include "verify/evaluator.hpp"
#include "model/error.hpp"
#include "verify/invariant_file.hpp"
#include "verify/invariants.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using verify::Verdict;

namespace {

const verify::ObligationResult& find(const std::vector<verify::ObligationResult>& rs, const std::string& name) {
  const auto it = std::find_if(rs.begin(), rs.end(), [&](const auto& r) { return r.obligation.name == name; });
  REQUIRE(it != rs.end());
  return *it;
}

std::vector<model::NamedCondition> without(std::vector<model::NamedCondition> list, const std::string& name) {
  std::erase_if(list, [&](const auto& n) { return n.name == name; });
  return list;
}

}  // namespace

TEST_CASE("survey domain: every invariant is preserved by every action under the assumptions") {
  const model::SurveyModel m = model::survey_model();
  const auto results = verify::prove_preservation(m.domain, m.invariants, m.assumptions);
  CHECK(results.size() == m.invariants.size() * m.domain.actions.size());
  double total = 0;
  for (const auto& r : results) {
    INFO(r.obligation.name << ": " << verify::to_string(r.verdict) << " " << r.reason << "\n"
                           << verify::describe(r.counterexample));
    CHECK(r.verdict == Verdict::Proven);
    CHECK_FALSE(r.vacuous);
    total += r.time_s;
  }
  MESSAGE("lifted survey obligations: " << results.size() << " in " << total << " s");
}

TEST_CASE("total_time >= 0 is refuted without survey_speed > 0, with a counterexample that breaks it") {
  const model::SurveyModel m = model::survey_model();
  const auto results =
      verify::prove_preservation(m.domain, m.invariants, without(m.assumptions, "survey_speed_positive"));
  const auto& r = find(results, "total_time_nonnegative/survey");
  REQUIRE(r.verdict == Verdict::Refuted);
  const verify::Counterexample& cx = r.counterexample;
  INFO(verify::describe(cx));
  // Replay it with the validator (exact rationals, no Z3): the invariants hold before, total_time >= 0 fails after.
  const verify::CounterexampleReplay replay = verify::counterexample_problem(m.domain, cx, "survey");
  REQUIRE(replay.step);
  const verify::ValidationResult v = verify::validate(m.domain, replay.problem, {*replay.step});
  INFO(v.summary());
  REQUIRE(v.valid);
  REQUIRE(v.trace.size() == 2);
  const verify::Evaluator ev(m.domain, replay.problem);
  for (const auto& inv : m.invariants) CHECK(ev.holds(inv.condition, {}, v.trace[0]));
  const auto invariant = std::find_if(m.invariants.begin(), m.invariants.end(),
                                      [](const auto& n) { return n.name == "total_time_nonnegative"; });
  CHECK_FALSE(ev.holds(invariant->condition, {}, v.trace[1]));
  const auto* speed = cx.find("survey_speed");
  const auto* time = cx.find("total_time");
  REQUIRE(speed);
  REQUIRE(time);
  CHECK(speed->before == speed->after);
  CHECK(time->before != time->after);
  // Every other action still preserves total_time >= 0 (their increments are assumed non-negative).
  for (const char* action : {"transit", "transit_gps", "transit_revisit", "transit_comm"})
    CHECK(find(results, std::string("total_time_nonnegative/") + action).verdict == Verdict::Proven);
}

TEST_CASE("decimal_of converts finite decimals exactly and rejects thirds") {
  CHECK(verify::decimal_of("7/2")->canonical() == "3.5");
  CHECK(verify::decimal_of("-1/8")->canonical() == "-0.125");
  CHECK(verify::decimal_of("12")->canonical() == "12");
  CHECK_FALSE(verify::decimal_of("1/3"));
}

TEST_CASE("a proof whose hypotheses contradict each other is flagged vacuous") {
  model::SurveyModel m = model::survey_model();
  // survey needs sonar_range > total_uncertainty; with total_uncertainty >= 0 and sonar_range <= 0 it never runs.
  m.assumptions = without(m.assumptions, "sonar_range_positive");
  m.assumptions.push_back({"no_sonar", model::Condition::compare(
                                           model::Comparison::LessEqual,
                                           model::Expression::of(model::FluentTerm{"sonar_range", {}}),
                                           model::Expression::number(model::Number::from_integer(0)))});
  const auto results = verify::prove_preservation(m.domain, m.invariants, m.assumptions);
  const auto& survey = find(results, "total_width_nonnegative/survey");
  CHECK(survey.verdict == Verdict::Proven);
  CHECK(survey.vacuous);
  CHECK_FALSE(find(results, "total_width_nonnegative/transit").vacuous);
}

TEST_CASE("initialisation obligations on a problem: proven on appendix C, refuted when it breaks an invariant") {
  const model::SurveyModel m = model::survey_model();
  model::Problem problem = test::appendix_c_problem();
  for (const auto& r : verify::prove_initialisation(m.domain, problem, m.invariants, m.assumptions)) {
    INFO(r.obligation.name << "\n" << verify::describe(r.counterexample));
    CHECK(r.verdict == Verdict::Proven);
  }
  // Two positions: "at exactly one waypoint" fails, with the two positions in the counterexample.
  problem.initial_atoms.push_back({"auv_at", {model::Term{"wp3"}}});
  const auto results = verify::prove_initialisation(m.domain, problem, m.invariants, m.assumptions);
  const auto& r = find(results, "auv_at_one_waypoint/init");
  REQUIRE(r.verdict == Verdict::Refuted);
  CHECK(r.counterexample.find("auv_at", {"wp0"})->before == "true");
  CHECK(r.counterexample.find("auv_at", {"wp3"})->before == "true");
  CHECK(r.counterexample.find("auv_at", {"wp1"})->before == "false");
  CHECK(find(results, "auv_at_some_waypoint/init").verdict == Verdict::Proven);
  // A problem that contradicts an assumption: the unsat core names it.
  for (auto& v : problem.initial_values)
    if (v.fluent.function == "survey_speed") v.value = model::Number::from_integer(0);
  const auto bad = verify::prove_initialisation(m.domain, problem, m.invariants, m.assumptions);
  CHECK(bad.front().obligation.name == "assumptions/init");
  CHECK(bad.front().verdict == Verdict::Refuted);
  CHECK(bad.front().reason == "the problem contradicts: survey_speed_positive");
}

TEST_CASE("invariant files: the survey domain's invariants written and read back are the same conditions") {
  const model::SurveyModel m = model::survey_model();
  const std::string text = verify::write_invariants({m.invariants, m.assumptions});
  const verify::InvariantFile back = verify::read_invariants(text, m.domain, "survey.inv");
  CHECK(back.invariants == m.invariants);
  CHECK(back.assumptions == m.assumptions);
  // A misspelt fluent is a parse error at its line and column.
  try {
    (void)verify::read_invariants("; comment\n(:invariant t\n   (>= (total_tim) 0))\n", m.domain, "bad.inv");
    FAIL("no error");
  } catch (const model::ParseError& e) {
    CHECK(e.line() == 3);
    CHECK(std::string(e.what()).find("total_tim") != std::string::npos);
  }
  CHECK_THROWS_AS(verify::read_invariants("(:lemma x (true))", m.domain), model::ParseError);
}
