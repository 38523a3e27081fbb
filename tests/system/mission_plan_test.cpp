// Plans as the planning system sees them (mission_plan.hpp): every_leg_steps, the Task Planner's fallback over cells.
#include "planner/system/mission_plan.hpp"

#include <doctest/doctest.h>

#include <set>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/survey_domain.hpp"
#include "verify/validator.hpp"

using namespace auvplan;
using namespace auvplan::system;

namespace {

std::vector<std::string> texts(const std::vector<verify::PlanStep>& steps) {
  std::vector<std::string> out;
  for (const verify::PlanStep& s : steps) out.push_back(s.to_string());
  return out;
}

// The no-fix lawnmower in the layout's names: leg k entered at its a end when k is even (cell_survey_planner.cpp).
std::vector<std::string> lawnmower(const generator::SurveyLayout& layout) {
  std::vector<std::string> out;
  std::string at = "start";
  for (std::size_t k = 0; k < layout.legs.size(); ++k) {
    const generator::Leg& leg = layout.legs[k];
    const std::string entry = k % 2 == 0 ? leg.a : leg.b, exit = k % 2 == 0 ? leg.b : leg.a;
    out.push_back("(transit " + at + " " + entry + ")");
    out.push_back("(survey " + entry + " " + exit + ")");
    at = exit;
  }
  return out;
}

}  // namespace

TEST_CASE("every_leg_steps: the no-fix lawnmower where the layout has all its moves (the L-shaped harbour)") {
  const generator::Mission m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/harbour-l-806x890.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  REQUIRE(g.layout.legs.size() == 6);
  const std::vector<verify::PlanStep> steps = every_leg_steps(g.layout);
  CHECK(texts(steps) == lawnmower(g.layout));
  CHECK(texts(steps).front() == "(transit start wp0)");
  CHECK(texts(steps)[3] == "(survey wp3 wp2)");
  CHECK(steps[3].line == 4);
  const verify::ValidationResult v = verify::validate(model::survey_domain(g.options), g.problem, steps);
  CHECK(v.valid);
}

TEST_CASE("every_leg_steps: a plan of every leg where the lawnmower's move between two cells is not in the layout") {
  // Seed 16, mission 25 of tests/bench/random_areas.py: 20 legs, one sweep split at two zones with headland passes
  // beside them. The lawnmower would go from leg 6's b end (wp13) to leg 7's (wp15); that transit is not in the
  // layout (no clear path: it would enter a grown zone). The Task Planner's greedy search finds no first plan of this
  // problem in seconds (the planning system used this fallback in all three calls of the benchmark run,
  // docs/benchmarks.md, session 9); the depth-first search here finds one at once. (Mission 12, whose 30-leg layout
  // this test used before, is now swept with 14 legs.)
  const generator::Mission m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/tests/bench/data/random_areas/area-025.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  REQUIRE(g.layout.legs.size() == 20);
  std::set<std::pair<std::string, std::string>> moves;
  for (const generator::Move& t : g.layout.transits) moves.insert({t.from, t.to});
  CHECK(moves.count({"wp13", "wp15"}) == 0);
  const std::vector<verify::PlanStep> steps = every_leg_steps(g.layout);
  REQUIRE(steps.size() == 40);
  std::set<std::string> surveyed;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    CHECK(steps[i].action == (i % 2 == 0 ? "transit" : "survey"));
    if (i % 2 == 0) CHECK(moves.count({steps[i].arguments[0], steps[i].arguments[1]}) == 1);
    if (i % 2 == 1) surveyed.insert(steps[i].arguments[0]);
  }
  CHECK(surveyed.size() == 20);  // each leg once
  const verify::ValidationResult v = verify::validate(model::survey_domain(g.options), g.problem, steps);
  INFO(v.summary());
  CHECK(v.valid);
  // Without the moves it has to use there is none.
  generator::SurveyLayout cut = g.layout;
  std::erase_if(cut.transits, [](const generator::Move& t) { return t.from == "start"; });
  CHECK(every_leg_steps(cut).empty());
}
