#include "generator/survey_planner.hpp"

#include <doctest/doctest.h>

#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("leg count and spacing for a 300 x 350 m box with 4 %/m growth (hand-checked)") {
  // Swath 112 m, leg growth 0.04 * 350 = 14 m; a leg is credited 112 - u_end, u_end its uncertainty at its end. With
  // n = 4 legs (75 m apart, U-turn 2 quarter arcs + 55 m = 86.42 m -> 3.46 m; start 50 m straight -> 2 m):
  // u_end = 16, 33.46, 50.92, 68.38, width 448 - 168.76 = 279.24 < 300. With n = 5 (60 m apart, U-turn 71.42 m ->
  // 2.86 m): u_end = 16, 32.86, 49.72, 66.58, 83.44, width 560 - 248.6 = 311.4.
  const Mission m = parse_mission(testing::box_mission().dump());
  LegCount count;
  const SurveyLayout layout = plan_survey(m, &count);
  CHECK(count.legs == 5);
  CHECK(count.assumed_fixes == 0);
  CHECK(layout.legs.size() == 5);
  CHECK(layout.waypoints.size() == 11);
  CHECK(layout.leg_length_m == doctest::Approx(350.0));
  CHECK(layout.area_width_m == doctest::Approx(300.0));
  CHECK(layout.spacing_m == doctest::Approx(60.0));
  CHECK(layout.uncertainty_survey_m == doctest::Approx(14.0));
  // Leg 0 nearest the start, its "a" end nearest the start.
  CHECK(layout.waypoints[1].name == "wp0");
  CHECK(layout.waypoints[1].position.x_m == doctest::Approx(30.0));
  CHECK(layout.waypoints[1].position.y_m == doctest::Approx(0.0).scale(1));
  CHECK(layout.waypoints[2].position.y_m == doctest::Approx(350.0));
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(layout.find_waypoint("wp" + std::to_string(2 * i))->position.x_m == doctest::Approx(30.0 + 60.0 * i));
  }
}

TEST_CASE("legs along the shortest edge run across the box") {
  nlohmann::json j = testing::box_mission();
  j["generator"]["legs_along"] = "shortest_edge";
  j["navigation"]["growth_straight_per_m"] = 0.01;
  j["navigation"]["growth_turning_per_m"] = 0.01;
  const SurveyLayout layout = plan_survey(parse_mission(j.dump()));
  CHECK(layout.leg_length_m == doctest::Approx(300.0));
  CHECK(layout.area_width_m == doctest::Approx(350.0));
  CHECK(layout.legs.size() == 4);  // 4 * 100 minus the growth of three legs and turns still covers 350
}

TEST_CASE("a mission the uncertainty makes uncoverable without fixes counts legs with GPS fixes, or is rejected") {
  nlohmann::json j = testing::box_mission();
  j["navigation"]["growth_straight_per_m"] = 0.1;  // 35 m per leg: the third leg would start above 70 m
  j["navigation"]["growth_turning_per_m"] = 0.1;
  CHECK_THROWS_AS(plan_survey(parse_mission(j.dump())), model::InputError);
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"fix_uncertainty_m", 2}};
  LegCount count;
  const SurveyLayout layout = plan_survey(parse_mission(j.dump()), &count);
  CHECK(count.assumed_fixes > 0);
  CHECK(layout.legs.size() == static_cast<std::size_t>(count.legs));
  CHECK(count.legs >= 4);
}

TEST_CASE("an uncoverable mission is rejected with the file and the pointer it was read from (random missions)") {
  // Found by tests/bench/random_missions.py: the message said "mission: /navigation: ..." whatever the file.
  nlohmann::json j = testing::box_mission();
  j["navigation"]["growth_straight_per_m"] = 0.1;
  j["navigation"]["growth_turning_per_m"] = 0.1;
  const Mission m = parse_mission(j.dump(), "surveys/box.json");
  CHECK(m.source == "surveys/box.json");
  std::string message;
  try {
    plan_survey(m);
  } catch (const model::InputError& e) {
    message = e.what();
  }
  CHECK(message.rfind("surveys/box.json: /navigation: the area cannot be covered", 0) == 0);
  CHECK(message.find("allow GPS fixes (/gps)") != std::string::npos);
}

}  // namespace
}  // namespace auvplan::generator
