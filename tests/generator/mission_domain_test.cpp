// generator.domain: the survey domain variant a mission asks for, its default, and the older generator.deadlock_free.
#include <string>

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

using model::SurveyDomainVariant;
using nlohmann::json;

SurveyDomainVariant variant_of(const json& mission) {
  return parse_mission(mission.dump(), "m.json").parameters.domain;
}

TEST_CASE("generator.domain: repaired by default, each variant by name, the options generate_problem uses") {
  json j = testing::box_mission();
  CHECK(variant_of(j) == SurveyDomainVariant::Repaired);
  const GeneratedProblem by_default = generate_problem(parse_mission(j.dump(), "m.json"));
  CHECK(by_default.options.deadlock_free_repaired);
  CHECK_FALSE(by_default.options.deadlock_free);
  j["generator"]["domain"] = "has_survey";
  CHECK(variant_of(j) == SurveyDomainVariant::HasSurvey);
  const GeneratedProblem thesis = generate_problem(parse_mission(j.dump(), "m.json"));
  CHECK(thesis.options.deadlock_free);
  CHECK_FALSE(thesis.options.deadlock_free_repaired);
  j["generator"]["domain"] = "original";
  CHECK(variant_of(j) == SurveyDomainVariant::Original);
  const GeneratedProblem original = generate_problem(parse_mission(j.dump(), "m.json"));
  CHECK_FALSE(original.options.has_survey());
  j["generator"]["domain"] = "repaired";
  j["generator"]["comm_guard"] = true;
  const GeneratedProblem guarded = generate_problem(parse_mission(j.dump(), "m.json"));
  CHECK(guarded.options.deadlock_free_repaired);
  CHECK(guarded.options.comm_guard);
}

TEST_CASE("generator.deadlock_free of older files: true is has_survey, false the original domain") {
  json j = testing::box_mission();
  j["generator"]["deadlock_free"] = true;
  CHECK(variant_of(j) == SurveyDomainVariant::HasSurvey);
  j["generator"]["deadlock_free"] = false;
  CHECK(variant_of(j) == SurveyDomainVariant::Original);
}

TEST_CASE("a bad generator.domain, or both keys, is an error naming the JSON pointer") {
  json j = testing::box_mission();
  j["generator"]["domain"] = "fixed";
  CHECK(testing::mission_error(j) ==
        "m.json: /generator/domain: expected \"repaired\", \"has_survey\" or \"original\", got string \"fixed\"");
  j["generator"]["domain"] = true;
  CHECK(testing::mission_error(j).find("m.json: /generator/domain: expected a string") == 0);
  j["generator"]["domain"] = "repaired";
  j["generator"]["deadlock_free"] = true;
  CHECK(testing::mission_error(j) ==
        "m.json: /generator/deadlock_free: expected either /generator/domain or this older key for it, not both, got "
        "boolean true");
  j["generator"].erase("domain");
  j["generator"]["deadlock_free"] = "yes";
  CHECK(testing::mission_error(j).find("m.json: /generator/deadlock_free: expected true or false") == 0);
}

}  // namespace
}  // namespace auvplan::generator
