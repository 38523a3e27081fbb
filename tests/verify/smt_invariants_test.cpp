#include <doctest/doctest.h>

#include <algorithm>
#include <iostream>

#include "model/survey_domain.hpp"
#include "model/survey_problem.hpp"
#include "verify/counterexample_problem.hpp"
#include "verify/evaluator.hpp"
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
