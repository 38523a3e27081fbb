#include "generator/problem_generator.hpp"

#include <algorithm>
#include <chrono>
#include <map>

#include <doctest/doctest.h>

#include "model/error.hpp"
#include "model/grounding.hpp"
#include "model/pddl_reader.hpp"
#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

// Replays the lawnmower order (leg i flown a->b for even i, b->a for odd i) with plain transits through the problem
// data, as the domain's effects would, and returns the covered width; fails the test if a step is not allowed.
double lawnmower_width(const model::SurveyProblemData& d) {
  std::map<std::pair<std::string, std::string>, const model::SurveyProblemData::Move*> transits;
  for (const auto& t : d.transits) transits[{t.from, t.to}] = &t;
  const double r = d.sonar_range.value();
  double u = d.initial_uncertainty.value(), width = 0.0;
  std::string at = d.start;
  for (std::size_t i = 0; i < d.legs.size(); ++i) {
    const std::string entry = i % 2 == 0 ? d.legs[i].a : d.legs[i].b;
    const std::string exit = i % 2 == 0 ? d.legs[i].b : d.legs[i].a;
    const auto t = transits.find({at, entry});
    REQUIRE_MESSAGE(t != transits.end(), "no transit " << at << " -> " << entry);
    u += t->second->uncertainty_m.value();
    u += d.uncertainty_survey.value();
    REQUIRE(r > u);  // the survey guard, at the leg's end
    width += r - u;
    at = exit;
  }
  return width;
}

TEST_CASE("the box mission gives a problem whose no-fix lawnmower plan reaches the goal") {
  const GeneratedProblem g = generate_problem(parse_mission(testing::box_mission().dump()));
  CHECK(g.data.waypoints.size() == 11);
  CHECK(g.data.legs.size() == 5);
  CHECK(g.data.sonar_range.canonical() == "112");
  CHECK(g.data.leg_length.canonical() == "350");
  CHECK(g.data.area_width.canonical() == "300");
  CHECK(g.data.uncertainty_survey.canonical() == "14");
  for (const auto& leg : g.data.legs) {  // the rectangle's legs are all as long (survey_domain.hpp, per_leg)
    REQUIRE(leg.length_m.has_value());
    CHECK(leg.length_m->canonical() == "350");
    CHECK(leg.uncertainty_m->canonical() == "14");
  }
  CHECK(g.data.gps_transits.empty());
  CHECK(lawnmower_width(g.data) == doctest::Approx(311.4));
  CHECK(lawnmower_width(g.data) >= g.data.area_width.value());
}

TEST_CASE("a start farther from every leg end than distance_threshold_m is an error naming the parameter") {
  // Found by tests/bench/random_missions.py: `plan` said only "grounding proved the goal unreachable".
  nlohmann::json j = testing::box_mission();
  j["generator"]["distance_threshold_m"] = 40;  // the start (30, -50) is 50 m from wp0 (30, 0)
  const Mission m = parse_mission(j.dump(), "box.json");
  std::string message;
  try {
    generate_problem(m);
  } catch (const model::InputError& e) {
    message = e.what();
  }
  CHECK(message ==
        "box.json: /generator/distance_threshold_m: no move from the start: the nearest leg end is "
        "50.000000 m away, beyond the threshold of 40.000000 m");
  j["generator"]["distance_threshold_m"] = 50;  // just reached: transits from the start exist
  const GeneratedProblem g = generate_problem(parse_mission(j.dump(), "box.json"));
  CHECK(std::count_if(g.layout.transits.begin(), g.layout.transits.end(),
                      [](const Move& x) { return x.from == "start"; }) == 1);
}

TEST_CASE("numbers are rounded in the safe direction") {
  nlohmann::json j = testing::box_mission();
  j["sonar"]["range_per_side_m"] = 56.0049;  // swath 112.0098 -> 112
  j["navigation"]["growth_straight_per_m"] = 0.040001;
  const GeneratedProblem g = generate_problem(parse_mission(j.dump()));
  CHECK(g.data.sonar_range.canonical() == "112");
  CHECK(g.data.uncertainty_survey.canonical() == "14.01");  // 14.00035 up
}

TEST_CASE("a full mission grounds, survives the PDDL writer and reader, and keeps every move") {
  nlohmann::json j = testing::box_mission();
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"fix_uncertainty_m", 1}};
  j["contacts"] = {{{"position", {100, -100}}, {"uncertainty_m", 3}, {"heading_deg", 90}}};
  j["communication_areas"] = {
      {{"name", "c0"}, {"polygon", {{350, 100}, {450, 100}, {450, 160}, {350, 160}}}, {"bit_rate_bytes_per_s", 10}}};
  j["data"] = {{"per_leg_bytes", 31.08}, {"threshold_bytes", 100}};
  j["generator"]["comm_guard"] = true;
  const auto t0 = std::chrono::steady_clock::now();
  const GeneratedProblem g = generate_problem(parse_mission(j.dump()));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(seconds < 1.0);
  CHECK(g.data.gps_transits.size() == g.data.transits.size());
  CHECK(g.data.revisits.size() == 44);
  CHECK(g.data.comms.size() == 44);
  CHECK(g.data.areas == std::vector<std::string>{"r0", "c0"});
  CHECK(g.data.data_threshold.canonical() == "100");
  CHECK(g.data.comm_radii.at(0).value.canonical() == "30");

  const model::Domain domain = model::survey_domain(g.options);
  const std::string text = model::write_problem(g.problem, domain);
  const model::Problem back = model::read_problem(text, domain, "problem.pddl");
  CHECK(back.initial_values.size() == g.problem.initial_values.size());
  CHECK(back.initial_atoms.size() == g.problem.initial_atoms.size());
  const model::GroundTask task = model::ground(domain, back);
  std::size_t gps = 0, revisit = 0, comm = 0, survey = 0;
  for (const auto& a : task.actions) {
    gps += a.schema == "transit_gps";
    revisit += a.schema == "transit_revisit";
    comm += a.schema == "transit_comm";
    survey += a.schema == "survey";
  }
  CHECK(survey == 10);
  CHECK(gps > 0);
  CHECK(revisit > 0);
  CHECK(comm > 0);
}

}  // namespace
}  // namespace auvplan::generator
