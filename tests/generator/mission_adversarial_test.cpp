// Mission polygons users really draw (issue 7): repeated vertices, either orientation, zero area, self-intersection,
// "holes" (which the format does not have), coordinates far from the origin (UTM-sized eastings and northings).
// Each is read into the same survey, or rejected with an InputError naming the JSON pointer.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/error.hpp"
#include "tests/generator/test_missions.hpp"

using namespace auvplan::generator;
using auvplan::model::InputError;
using nlohmann::json;

namespace {

json with_polygon(const json& polygon, double dx = 0.0, double dy = 0.0) {
  json m = testing::box_mission();
  json p = json::array();
  for (const auto& v : polygon) p.push_back({v[0].get<double>() + dx, v[1].get<double>() + dy});
  m["area"]["polygon"] = p;
  m["start"]["position"] = {30.0 + dx, -50.0 + dy};
  return m;
}

Mission parse(const json& m) {
  return parse_mission(m.dump(), "m.json");
}

const json kBox = json::parse("[[0, 0], [300, 0], [300, 350], [0, 350]]");

}  // namespace

TEST_CASE("counter-clockwise, clockwise and closed rings give the same survey") {
  const GeneratedProblem ccw = generate_problem(parse(with_polygon(kBox)));
  const GeneratedProblem cw =
      generate_problem(parse(with_polygon(json::parse("[[0, 0], [0, 350], [300, 350], [300, 0]]"))));
  const GeneratedProblem closed =
      generate_problem(parse(with_polygon(json::parse("[[0, 0], [300, 0], [300, 350], [0, 350], [0, 0]]"))));
  CHECK(ccw.layout.legs.size() == 5);  // hand-checked in survey_planner_test.cpp
  CHECK(cw.layout.legs.size() == ccw.layout.legs.size());
  CHECK(closed.layout.legs.size() == ccw.layout.legs.size());
  CHECK(cw.layout.leg_length_m == doctest::Approx(ccw.layout.leg_length_m));
  CHECK(cw.layout.area_width_m == doctest::Approx(ccw.layout.area_width_m));
  CHECK(cw.problem == closed.problem);
}

TEST_CASE("repeated vertices are an error naming the polygon, not a crash") {
  const json repeated = json::parse("[[0, 0], [300, 0], [300, 0], [300, 350], [0, 350]]");
  CHECK_THROWS_WITH_AS(parse(with_polygon(repeated)),
                       "m.json: /area/polygon/2: expected a vertex other than its neighbour /area/polygon/1, but both "
                       "are the same point (a repeated vertex leaves an edge of length 0)",
                       InputError);
  // The last vertex repeating the first of a triangle (a ring of 3 is not taken as closed).
  CHECK_THROWS_WITH_AS(parse(with_polygon(json::parse("[[0, 0], [300, 0], [0, 0]]"))),
                       doctest::Contains("m.json: /area/polygon/0: expected a vertex other than its neighbour "
                                         "/area/polygon/2"),
                       InputError);
  // All vertices equal: fewer than 3 distinct ones.
  CHECK_THROWS_AS(parse(with_polygon(json::parse("[[5, 5], [5, 5], [5, 5], [5, 5]]"))), InputError);
}

TEST_CASE("zero area, self-intersection and folded edges are errors naming the polygon") {
  CHECK_THROWS_WITH_AS(parse(with_polygon(json::parse("[[0, 0], [150, 0], [300, 0]]"))),
                       doctest::Contains("m.json: /area/polygon: expected a"), InputError);
  CHECK_THROWS_WITH_AS(parse(with_polygon(json::parse("[[0, 0], [300, 350], [300, 0], [0, 350]]"))),
                       "m.json: /area/polygon: expected a simple polygon, but edges 0 and 2 intersect (edge i joins "
                       "vertex i and i+1)",
                       InputError);
  // A spike: the boundary goes out along an edge and straight back.
  CHECK_THROWS_WITH_AS(parse(with_polygon(json::parse("[[0, 0], [300, 0], [400, 0], [300, 0], [300, 350]]"))),
                       doctest::Contains("m.json: /area/polygon: expected a simple polygon"), InputError);
  // A thin spike that does not fold back onto itself is a legal simple polygon.
  CHECK(parse(with_polygon(json::parse("[[0, 0], [300, 0], [400, 0], [300, 0.0001], [300, 350], [0, 350]]")))
            .area.size() == 6);
}

TEST_CASE("a hole cannot be given: a ring of rings, or a keyhole polygon, is an error") {
  // GeoJSON's [outer, hole] nesting is not a point list.
  const json rings = json::parse("[[[0, 0], [300, 0], [300, 350], [0, 350]], [[100, 100], [200, 100], [200, 200]]]");
  json m = testing::box_mission();
  m["area"]["polygon"] = rings;
  CHECK_THROWS_WITH_AS(parse(m), "m.json: /area/polygon: expected an array of at least 3 points, got an array",
                       InputError);
  // A hole cut in through a zero-width slit touches itself: not simple.
  const json keyhole = json::parse(
      "[[0, 0], [300, 0], [300, 350], [0, 350], [0, 100], [100, 100], [100, 200], [200, 200], [200, 100], [0, 100]]");
  CHECK_THROWS_WITH_AS(parse(with_polygon(keyhole)), doctest::Contains("expected a simple polygon"), InputError);
}

TEST_CASE("coordinates far from the origin (UTM-sized) give the same survey as near it") {
  const GeneratedProblem near = generate_problem(parse(with_polygon(kBox)));
  const GeneratedProblem far = generate_problem(parse(with_polygon(kBox, 500000.0, 6000000.0)));
  REQUIRE(far.layout.legs.size() == near.layout.legs.size());
  CHECK(far.layout.leg_length_m == doctest::Approx(near.layout.leg_length_m).epsilon(1e-9));
  CHECK(far.layout.area_width_m == doctest::Approx(near.layout.area_width_m).epsilon(1e-9));
  CHECK(far.layout.spacing_m == doctest::Approx(near.layout.spacing_m).epsilon(1e-9));
  // The problem's numbers are rounded to 2 decimals: shifting by 6,000 km changes none of them.
  CHECK(far.data.leg_length == near.data.leg_length);
  CHECK(far.data.area_width == near.data.area_width);
  CHECK(far.data.transits.size() == near.data.transits.size());
  for (std::size_t i = 0; i < std::min(far.data.transits.size(), near.data.transits.size()); ++i) {
    CAPTURE(i);
    CHECK(far.data.transits[i].time_s == near.data.transits[i].time_s);
    CHECK(far.data.transits[i].uncertainty_m == near.data.transits[i].uncertainty_m);
  }
}

TEST_CASE("non-finite, huge and non-numeric coordinates are errors naming the point") {
  json m = with_polygon(kBox);
  m["area"]["polygon"][1] = {1e308, 0};
  CHECK_THROWS_WITH_AS(parse(m), doctest::Contains("m.json: /area/polygon/1: expected local coordinates within 1e8 m"),
                       InputError);
  m["area"]["polygon"][1] = {300.0, -2e8};
  CHECK_THROWS_WITH_AS(parse(m), doctest::Contains("/area/polygon/1"), InputError);
  // JSON has no NaN or infinity, and 1e400 overflows a double.
  const std::string text = with_polygon(kBox).dump();
  std::string inf = text;
  inf.replace(inf.find("300.0"), 5, "1e400");
  // nlohmann::json reports an overflowing number as out_of_range, not as a parse error: the reader turns both into
  // an InputError (before the fix this escaped as an internal error, exit 3).
  CHECK_THROWS_WITH_AS(parse_mission(inf, "m.json"), doctest::Contains("m.json: not valid JSON"), InputError);
  m = with_polygon(kBox);
  m["area"]["polygon"][2] = {"300", 350};
  CHECK_THROWS_WITH_AS(parse(m), doctest::Contains("m.json: /area/polygon/2"), InputError);
  CHECK_THROWS_AS(parse_mission("{\"area\": ", "m.json"), InputError);
  CHECK_THROWS_AS(parse_mission("", "m.json"), InputError);
}
