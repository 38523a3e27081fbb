// The coverage check over the mission's real region (issue 16): the swaths of a hand-made realisation against a
// rectangle, the same rectangle with a hole and a no-go zone, and a cell layout whose legs run between their own
// waypoints. The uncovered areas are closed forms.
#include "planner/system/coverage_check.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "generator/mission.hpp"

namespace auvplan::system {
namespace {

// A 200 x 100 m area (legs east-west along x, across = y), two legs at y = 25 and 75 with bands `b0`, `b1`.
Realisation two_legs(double b0, double b1) {
  Realisation r;
  generator::SurveyLayout& L = r.layout;
  L.origin = {0.0, 0.0};
  L.along = {1.0, 0.0};
  L.across = {0.0, 1.0};
  L.leg_length_m = 200.0;
  L.waypoints = {{"start", {0, -20}}, {"wp0", {0, 25}}, {"wp1", {200, 25}}, {"wp2", {0, 75}}, {"wp3", {200, 75}}};
  L.legs = {{"wp0", "wp1", 25.0, 200.0, 1.0}, {"wp2", "wp3", 75.0, 200.0, 1.0}};
  RealisedLeg a;
  a.a = "wp0";
  a.b = "wp1";
  a.across_m = 25.0;
  a.band_m = b0;
  a.surveyed = true;
  RealisedLeg b = a;
  b.a = "wp2";
  b.b = "wp3";
  b.across_m = 75.0;
  b.band_m = b1;
  r.legs = {a, b};
  return r;
}

generator::Mission mission(const nlohmann::json& extra) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "name": "box",
    "area": {"polygon": [[0, 0], [200, 0], [200, 100], [0, 100]], "depth_m": 10},
    "start": {"position": [0, -20], "heading_deg": 0, "uncertainty_m": 0},
    "vehicle": {"survey_speed_mps": 1.0, "transit_speed_mps": 2.0, "min_turn_radius_m": 10, "max_pitch_deg": 30},
    "sonar": {"range_per_side_m": 30},
    "navigation": {"growth_straight_per_m": 0.01, "growth_turning_per_m": 0.01}
  })");
  j.update(extra, true);
  return generator::parse_mission(j.dump(), "m.json");
}

TEST_CASE("coverage over the area polygon: touching bands cover, narrower ones leave their strips uncovered") {
  const generator::Mission m = mission(nlohmann::json::object());
  const CoverageCheck full = check_coverage(m, two_legs(50.0, 50.0));
  CHECK(full.covered);
  CHECK(full.area_m2 == doctest::Approx(20000.0));
  CHECK(full.swaths.size() == 2);
  // Bands of 40 and 44 m: strips of 5 + 3 m (y 0-5, 45-50 | 50-53, 97-100) uncovered over 200 m.
  const CoverageCheck gaps = check_coverage(m, two_legs(40.0, 44.0));
  CHECK_FALSE(gaps.covered);
  CHECK(gaps.uncovered_m2 == doctest::Approx(200.0 * (5 + 5 + 3 + 3)));
  // The polygon form and the mission form agree on a plain area.
  CHECK(check_coverage(m.area, two_legs(40.0, 44.0)).uncovered_m2 == doctest::Approx(gaps.uncovered_m2));
}

TEST_CASE("coverage over the real region: a hole and a no-go zone are not counted, as area or as uncovered") {
  // The gaps of 40 / 44 m bands lie in y 45-53; a hole over x 0-20 of that band and a no-go zone over x 100-120 of
  // it (clearance 0) take 2 x 20 x 8 m^2 out of the uncovered area and 2 x 20 x 10 m^2 out of the area.
  nlohmann::json extra;
  extra["area"]["holes"] = {{{5, 44}, {20, 44}, {20, 54}, {5, 54}}};
  extra["no_go"] = {{{"name", "wreck"}, {"polygon", {{100, 44}, {115, 44}, {115, 54}, {100, 54}}}}};
  extra["generator"] = {{"decomposition", "cells"}};
  const generator::Mission m = mission(extra);
  const CoverageCheck c = check_coverage(m, two_legs(40.0, 44.0));
  CHECK(c.area_m2 == doctest::Approx(20000.0 - 2 * 15.0 * 10.0));
  CHECK(c.uncovered_m2 == doctest::Approx(200.0 * 16.0 - 2 * 15.0 * 8.0));
  // The outline alone counts them.
  CHECK(check_coverage(m.area, two_legs(40.0, 44.0)).uncovered_m2 == doctest::Approx(200.0 * 16.0));
}

TEST_CASE("a cell layout's swaths run between each leg's own waypoints") {
  const generator::Mission m = mission(nlohmann::json::object());
  Realisation r = two_legs(50.0, 50.0);
  // The second leg is a short one, x 0-120 (a cell), and the layout has cells: its swath ends at x = 120.
  r.layout.waypoints[4].position = {120, 75};
  r.layout.cells.push_back({});
  const CoverageCheck c = check_coverage(m, r);
  CHECK_FALSE(c.covered);
  CHECK(c.uncovered_m2 == doctest::Approx(80.0 * 50.0));
  REQUIRE(c.swaths.size() == 2);
  CHECK(c.swaths[1][1].x_m == doctest::Approx(120.0));
}

// A straight segment at 10 m depth, 1 m/s.
generator::PathSegment straight(generator::Point2 a, generator::Point2 b, const std::string& action) {
  generator::PathSegment s;
  s.kind = generator::PathSegment::Kind::Straight;
  s.activity = generator::Activity::Transit;
  const double h = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
  s.start = {a.x_m, a.y_m, h};
  s.end = {b.x_m, b.y_m, h};
  s.start_depth_m = s.end_depth_m = 10.0;
  s.length_m = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  s.speed_mps = 1.0;
  s.duration_s = s.length_m;
  s.action = action;
  return s;
}

TEST_CASE("the no-go check of a path: a transit through the grown zone is caught at its first sample inside") {
  nlohmann::json extra;
  extra["no_go"] = {{{"name", "wreck"}, {"polygon", {{90, 40}, {110, 40}, {110, 60}, {90, 60}}}, {"clearance_m", 10}}};
  const generator::Mission m = mission(extra);
  generator::Path path;
  path.segments.push_back(straight({0, 20}, {200, 20}, "(transit wp0 wp1)"));  // 10 m from the zone: its boundary
  path.segments.push_back(straight({200, 20}, {200, 50}, "(transit wp1 wp2)"));
  const NoGoPathCheck clear = check_no_go(m, path);
  CHECK(clear.zones == 1);
  CHECK(clear.samples > 200);
  // y = 20 passes the grown zone's flat side (y = 40 - 10) at 10 m from the wreck: on the boundary, allowed.
  CHECK(clear.clear);
  path.segments.push_back(straight({200, 50}, {0, 50}, "(transit wp2 wp3)"));  // through the wreck
  const NoGoPathCheck through = check_no_go(m, path);
  CHECK_FALSE(through.clear);
  REQUIRE(through.first_inside.has_value());
  CHECK(through.first_inside->segment == 2);
  CHECK(through.first_inside->action == "(transit wp2 wp3)");
  // Entering from the east: the first sample inside lies within a metre of x = 110 + 10.
  CHECK(through.first_inside->position.x_m <= 120.0);
  CHECK(through.first_inside->position.x_m >= 119.0);
  // Without zones nothing is sampled.
  const NoGoPathCheck none = check_no_go(mission(nlohmann::json::object()), path);
  CHECK(none.zones == 0);
  CHECK(none.samples == 0);
  CHECK(none.clear);
}

}  // namespace
}  // namespace auvplan::system
