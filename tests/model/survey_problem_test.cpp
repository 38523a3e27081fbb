#include "model/survey_problem.hpp"

#include <doctest/doctest.h>

#include <optional>
#include <string>

#include "model/pddl_writer.hpp"
#include "model/survey_domain_variant.hpp"

using namespace auvplan::model;

namespace {

// Two legs of different lengths: wp0-wp1 with its own numbers, wp2-wp3 without (it takes the scalars).
SurveyProblemData two_legs() {
  SurveyProblemData d;
  d.waypoints = {"start", "wp0", "wp1", "wp2", "wp3"};
  d.area_width = Number::from_integer(180);
  d.leg_length = Number::parse("890");
  d.uncertainty_survey = Number::parse("3.56");
  d.legs = {{"wp0", "wp1", Number::parse("445"), Number::parse("1.78")}, {"wp2", "wp3"}};
  d.transits = {{"start", "wp0", Number::from_integer(10), Number::from_integer(1)}};
  return d;
}

std::optional<Number> value(const Problem& p, const std::string& function, std::vector<std::string> arguments) {
  for (const FluentValue& v : p.initial_values) {
    if (v.fluent.function != function || v.fluent.arguments.size() != arguments.size()) continue;
    bool same = true;
    for (std::size_t i = 0; i < arguments.size(); ++i) same = same && v.fluent.arguments[i].name == arguments[i];
    if (same) return v.value;
  }
  return std::nullopt;
}

}  // namespace

TEST_CASE("per leg, each leg's length and growth are written for both directions, the scalars where a leg has none") {
  const Problem p = survey_problem(two_legs(), SurveyDomainOptions{}.with_navigation_model());
  CHECK(value(p, "leg_length", {"wp0", "wp1"}) == Number::parse("445"));
  CHECK(value(p, "leg_length", {"wp1", "wp0"}) == Number::parse("445"));
  CHECK(value(p, "uncertainty_survey", {"wp0", "wp1"}) == Number::parse("1.78"));
  CHECK(value(p, "uncertainty_survey", {"wp1", "wp0"}) == Number::parse("1.78"));
  CHECK(value(p, "leg_length", {"wp2", "wp3"}) == Number::parse("890"));
  CHECK(value(p, "leg_length", {"wp3", "wp2"}) == Number::parse("890"));
  CHECK(value(p, "uncertainty_survey", {"wp3", "wp2"}) == Number::parse("3.56"));
  CHECK(value(p, "uncertainty_survey_from", {"wp0"}) == Number::parse("1.78"));  // the repaired guard's
  CHECK(value(p, "uncertainty_survey_from", {"wp3"}) == Number::parse("3.56"));
  CHECK_FALSE(value(p, "uncertainty_survey_from", {"start"}).has_value());
  CHECK_FALSE(value(p, "leg_length", {"wp1", "wp2"}).has_value());  // not a leg
  CHECK_FALSE(value(p, "leg_length", {}).has_value());              // no scalar in the per-leg domain
}

TEST_CASE("without per_leg, the one leg_length and uncertainty_survey of appendix B, whatever the legs hold") {
  const Problem p = survey_problem(two_legs());
  CHECK(value(p, "leg_length", {}) == Number::parse("890"));
  CHECK(value(p, "uncertainty_survey", {}) == Number::parse("3.56"));
  CHECK_FALSE(value(p, "leg_length", {"wp0", "wp1"}).has_value());
}

TEST_CASE("require_every_leg (cells): the goal asks for every leg end's has_survey gone, only where it exists") {
  SurveyProblemData d = two_legs();
  const SurveyDomainOptions repaired = domain_options(SurveyDomainVariant::Repaired).with_navigation_model();
  REQUIRE(repaired.has_survey());
  const auto goal = [](const SurveyProblemData& data, const SurveyDomainOptions& o) {
    return to_pddl(survey_problem(data, o).goal);
  };
  CHECK(goal(d, repaired).find("has_survey") == std::string::npos);  // off: the width sum alone
  d.require_every_leg = true;
  const std::string with = goal(d, repaired);
  for (const char* w : {"wp0", "wp1", "wp2", "wp3"}) {
    CAPTURE(w);
    CHECK(with.find(std::string("(not (has_survey ") + w + "))") != std::string::npos);
  }
  CHECK(with.find("(has_survey start)") == std::string::npos);  // not a leg end
  CHECK(with.find("(>= (total_width) (area_width))") != std::string::npos);
  // Without has_survey (appendix B's domain) there is nothing to ask for: the width sum only.
  CHECK(goal(d, SurveyDomainOptions{}.with_navigation_model()).find("has_survey") == std::string::npos);
}
