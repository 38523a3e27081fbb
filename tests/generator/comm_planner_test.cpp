#include "generator/comm_planner.hpp"

#include <cmath>

#include <doctest/doctest.h>

#include "generator/geometry.hpp"

#include "generator/survey_planner.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("the centre of a communication area, its guard radius and the moves through it") {
  nlohmann::json j = testing::box_mission();
  j["communication_areas"] = {
      {{"name", "c0"}, {"polygon", {{350, 100}, {450, 100}, {450, 160}, {350, 160}}}, {"bit_rate_bytes_per_s", 10}}};
  const Mission m = parse_mission(j.dump());
  SurveyLayout layout = plan_survey(m);
  plan_comms(layout, m);
  REQUIRE(layout.comm_centres.size() == 1);
  CHECK(layout.comm_centres[0].centre.x_m == doctest::Approx(400.0));
  CHECK(layout.comm_centres[0].centre.y_m == doctest::Approx(130.0));
  CHECK(layout.comm_centres[0].radius_m == doctest::Approx(30.0));
  CHECK(layout.comm_centres[0].bit_rate_bytes_per_s == 10.0);
  CHECK(layout.comms.size() == 11 * 4);
  for (const Move& move : layout.comms) {
    const Point2 a = layout.find_waypoint(move.from)->position, b = layout.find_waypoint(move.to)->position;
    const double straight = std::hypot(a.x_m - 400, a.y_m - 130) + std::hypot(b.x_m - 400, b.y_m - 130);
    CHECK(move.length_m >= straight - 1e-9);
    CHECK(move.time_s == doctest::Approx(move.length_m / 2.0));
    CHECK(move.uncertainty_m == doctest::Approx(0.04 * move.length_m));
  }
}

TEST_CASE("a communication transit whose track would enter a no-go zone is not a move (issue 16)") {
  // The area east of the box; a zone wall between them (x 310 .. 340, all along) cuts every track to it; the same
  // wall west of the box leaves them.
  const auto comms = [](const nlohmann::json& wall) {
    nlohmann::json j = testing::box_mission();
    j["communication_areas"] = {
        {{"name", "c0"}, {"polygon", {{350, 100}, {450, 100}, {450, 160}, {350, 160}}}, {"bit_rate_bytes_per_s", 10}}};
    j["generator"]["decomposition"] = "cells";
    j["no_go"] = {{{"name", "wall"}, {"polygon", wall}}};
    const Mission m = parse_mission(j.dump());
    SurveyLayout layout = plan_survey(m);
    plan_comms(layout, m);
    return layout.comms.size();
  };
  CHECK(comms({{310, -400}, {340, -400}, {340, 800}, {310, 800}}) == 0);
  CHECK(comms({{-100, -400}, {-60, -400}, {-60, 800}, {-100, 800}}) > 0);
}

TEST_CASE("a non-convex area whose centroid is outside is passed at an interior point") {
  // A thin U: the centroid falls in the notch.
  const CommArea u{"c1", {{0, 0}, {100, 0}, {100, 100}, {90, 100}, {90, 10}, {10, 10}, {10, 100}, {0, 100}}, 5};
  const CommCentre c = comm_centre(u, 0);
  // The largest circle inside fits in a corner: centre (t, t) with t = sqrt(2) (10 - t), t = 5.858 m; the 1 m
  // grid finds (6, 6), 5.657 m from the inner corner.
  CHECK(c.radius_m == doctest::Approx(4.0 * std::sqrt(2.0)));
  CHECK(contains(u.polygon, c.centre));
}

}  // namespace
}  // namespace auvplan::generator
