// The lane model (model/survey_lanes.hpp) under the exact validator: a two-leg lane's relative bookkeeping, what a
// mid-leg fix resets and costs, and why a fix in the turn opens the lane at the end the turn joins.
#include <doctest/doctest.h>

#include <string>

#include "model/survey_domain.hpp"
#include "model/survey_domain_variant.hpp"
#include "model/survey_problem.hpp"
#include "tests/model/two_leg_lane.hpp"
#include "verify/plan_file.hpp"
#include "verify/validator.hpp"

using namespace auvplan::model;
using auvplan::verify::GroundName;
using auvplan::verify::parse_plan;
using auvplan::verify::Rational;
using auvplan::verify::State;
using auvplan::verify::validate;
using auvplan::verify::ValidationFailure;
using auvplan::verify::ValidationResult;

namespace {

// tests/model/two_leg_lane.hpp: the problem, worked through below step by step.
struct TwoLegLane {
  SurveyDomainOptions options = domain_options(SurveyDomainVariant::Repaired).with_lanes();
  Domain domain = survey_domain(options);
  Problem problem;

  explicit TwoLegLane(int far_end = 50) : problem(survey_problem(test::two_leg_lane(far_end), options)) {}
  ValidationResult run(const std::string& plan) const { return validate(domain, problem, parse_plan(plan)); }
};

Rational value(const State& s, const std::string& fluent) {
  return s.value(GroundName{fluent, {}}).value();
}

}  // namespace

TEST_CASE("lanes: two plain legs keep each lane's relative error, not the absolute one") {
  const TwoLegLane t;
  const ValidationResult r = t.run("(transit start s1)\n(survey s1 e1)\n(transit e1 s2)\n(survey s2 e2)\n");
  REQUIRE_MESSAGE(r.valid, r.summary());
  // Leg 1: run-in 3 + 600 + run-out 23; leg 2: 25 + 600 + 45; transits 10 + 20.
  CHECK(*r.metric == Rational(10 + 626 + 20 + 670));
  const State& after_leg1 = r.trace[2];
  CHECK(value(after_leg1, "lane_start_u") == Rational(3));
  CHECK(value(after_leg1, "lane_mid_u") == Rational(13));
  CHECK(value(after_leg1, "lane_end_u") == Rational(23));
  CHECK(value(after_leg1, "lane_drift_start") == Rational(20));
  CHECK(value(after_leg1, "lane_drift_end") == Rational(0));
  // Through the turn only the turn's growth separates leg 2's start from leg 1's end: 2 m, though both legs' absolute
  // errors there are 23 and 25 m.
  const State& after_turn = r.trace[3];
  CHECK(value(after_turn, "lane_drift_end") == Rational(2));
  CHECK(value(after_turn, "lane_drift_mid") == Rational(12));
  CHECK(value(after_turn, "lane_drift_start") == Rational(22));
  CHECK(value(after_turn, "total_uncertainty") == Rational(25));
  const State& end = r.trace.back();
  CHECK(value(end, "lane_end_u") == Rational(45));
}

TEST_CASE("lanes: a leg whose lane is too narrow at its far end is not applicable") {
  TwoLegLane t;
  // Leg 2's end needs drift_start 22 + growth 20 = 42 m; make the overlap 41 m.
  for (auto& f : t.problem.initial_values) {
    if (f.fluent.function == "lane_overlap_end" && f.fluent.arguments[0].name == "s2")
      f.value = Number::from_integer(41);
  }
  const ValidationResult r = t.run("(transit start s1)\n(survey s1 e1)\n(transit e1 s2)\n(survey s2 e2)\n");
  REQUIRE_FALSE(r.valid);
  CHECK(r.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(r.failure->step == 4);
}

TEST_CASE("lanes: a GPS fix in the turn opens the lane where the turn joins the legs") {
  const TwoLegLane t;
  const ValidationResult r = t.run("(transit start s1)\n(survey s1 e1)\n(transit_gps e1 s2)\n(survey s2 e2)\n");
  REQUIRE_FALSE(r.valid);
  // After the fix the errors are independent: leg 1's 23 m at its end plus the fix's 3 m, against a 5 m overlap.
  REQUIRE(r.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(r.failure->step == 4);
  CHECK(value(r.trace[3], "lane_drift_end") == Rational(26));
  CHECK(value(r.trace[3], "lane_drift_start") == Rational(6));
}

TEST_CASE("lanes: a mid-leg fix resets the second half and costs its loop and the stretch imaged twice") {
  const TwoLegLane t(20);  // the far edge needs leg 2's end within 20 m: only the mid-leg fix gives that
  const ValidationResult plain = t.run("(transit start s1)\n(survey s1 e1)\n(transit e1 s2)\n(survey s2 e2)\n");
  REQUIRE_FALSE(plain.valid);
  CHECK(plain.failure->kind == ValidationFailure::Kind::GoalFalse);

  const ValidationResult r = t.run("(transit start s1)\n(survey s1 e1)\n(transit e1 s2)\n(survey_fix_mid s2 e2)\n");
  REQUIRE_MESSAGE(r.valid, r.summary());
  const State& end = r.trace.back();
  CHECK(value(end, "total_uncertainty") == Rational(13));  // u_f 3 + half the leg's 20 m
  CHECK(value(end, "lane_start_u") == Rational(25));
  CHECK(value(end, "lane_mid_u") == Rational(35));              // where the first half ends, before the fix
  CHECK(value(end, "lane_mid_restart_u") == Rational(3));       // where the second half starts, after it
  CHECK(value(end, "lane_drift_mid_restart") == Rational(10));  // the second half's own growth
  CHECK(value(end, "lane_end_u") == Rational(13));
  CHECK(value(end, "lane_drift_end") == Rational(0));
  CHECK(value(end, "lane_drift_start") == Rational(25 + 13));  // independent errors: their sum
  CHECK(value(end, "lane_drift_mid") == Rational(35 + 13));
  // Leg 2: run-in 25, 600, back over the split by 35 + 3, run-out 13, and the 100 s loop.
  CHECK(*r.metric == Rational(10 + 626 + 20 + (600 + 25 + 38 + 13 + 100)));
}

TEST_CASE("lanes: a mid-leg fix only where the problem offers one") {
  const TwoLegLane t;
  const ValidationResult r = t.run("(transit start s1)\n(survey_fix_mid s1 e1)\n");
  REQUIRE_FALSE(r.valid);
  CHECK(r.failure->kind == ValidationFailure::Kind::PreconditionFalse);
  CHECK(r.failure->step == 2);
}
