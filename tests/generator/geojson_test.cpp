#include "generator/geojson.hpp"

#include <nlohmann/json.hpp>

#include <doctest/doctest.h>

#include "generator/lawnmower.hpp"
#include "generator/problem_generator.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("GeoJSON in local metres says so; with an origin it is lon/lat with closed CCW rings") {
  nlohmann::json j = testing::box_mission();
  const Mission local = parse_mission(j.dump());
  const GeneratedProblem g = generate_problem(local);
  const Path path = lawnmower_path(local);
  const auto doc = nlohmann::json::parse(to_geojson(local, g.layout, &path));
  CHECK(doc["type"] == "FeatureCollection");
  CHECK(doc["auvplan:coordinates"].get<std::string>().find("local_m") == 0);
  const auto& area = doc["features"][0];
  CHECK(area["properties"]["kind"] == "survey_area");
  CHECK(area["properties"]["coordinates"] == "local_m");
  const auto& ring = area["geometry"]["coordinates"][0];
  CHECK(ring.size() == 5);
  CHECK(ring.front() == ring.back());
  std::size_t legs = 0, waypoints = 0;
  for (const auto& f : doc["features"]) {
    legs += f["properties"]["kind"] == "leg";
    waypoints += f["properties"]["kind"] == "waypoint";
  }
  CHECK(legs == 5);
  CHECK(waypoints == 11);
  const auto& line = doc["features"].back();
  CHECK(line["properties"]["kind"] == "path");
  CHECK(line["geometry"]["coordinates"][0].size() == 3);
  CHECK(line["geometry"]["coordinates"][0][2].get<double>() == doctest::Approx(-10.0));

  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}};
  const Mission geo = parse_mission(j.dump());
  const auto gdoc = nlohmann::json::parse(to_geojson(geo, generate_problem(geo).layout));
  CHECK(!gdoc.contains("auvplan:coordinates"));
  const auto& first = gdoc["features"][0]["geometry"]["coordinates"][0][0];
  CHECK(first[0].get<double>() == doctest::Approx(-8.7));
  CHECK(first[1].get<double>() == doctest::Approx(41.0));
}

// Signed area of a GeoJSON linear ring (closed: the last position repeats the first).
double signed_area(const nlohmann::json& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    twice += ring[i][0].get<double>() * ring[i + 1][1].get<double>() -
             ring[i + 1][0].get<double>() * ring[i][1].get<double>();
  }
  return twice / 2.0;
}

TEST_CASE("GeoJSON of real areas (issue 16): a hole as a clockwise inner ring, the no-go zone, its clearance, cells") {
  nlohmann::json j = testing::box_mission();
  j["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 400}, {0, 400}};
  j["area"]["holes"] = {{{80, 80}, {120, 80}, {120, 120}, {80, 120}}};
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["no_go"] = {
      {{"name", "wreck"}, {"polygon", {{250, 150}, {350, 150}, {350, 250}, {250, 250}}}, {"clearance_m", 20}}};
  const Mission m = parse_mission(j.dump(), "m.json");
  const GeneratedProblem g = generate_problem(m);
  const auto doc = nlohmann::json::parse(to_geojson(m, g.layout));
  std::size_t cells = 0, legs = 0;
  for (const auto& f : doc["features"]) {
    const std::string kind = f["properties"]["kind"];
    const auto& rings = f["geometry"]["coordinates"];
    if (kind == "survey_area") {
      REQUIRE(rings.size() == 2);
      CHECK(signed_area(rings[0]) == doctest::Approx(600.0 * 400.0));
      CHECK(signed_area(rings[1]) == doctest::Approx(-40.0 * 40.0));  // RFC 7946: holes clockwise
      CHECK(f["properties"]["holes"] == 1);
    } else if (kind == "no_go_zone") {
      CHECK(f["properties"]["name"] == "wreck");
      CHECK(f["properties"]["clearance_m"] == 20.0);
      CHECK(signed_area(rings[0]) == doctest::Approx(100.0 * 100.0));
    } else if (kind == "no_go_clearance") {
      // The zone grown by a 16-gon of inscribed radius 20 m: between the rounded square and the square grown 20 m.
      const double a = signed_area(rings[0]);
      CHECK(a > 100.0 * 100.0 + 4 * 100.0 * 20.0 + 3.14159 * 20.0 * 20.0);
      CHECK(a < 140.0 * 140.0);
    } else if (kind == "cell") {
      ++cells;
      CHECK(f["properties"]["legs"].get<std::size_t>() >= 1);
    } else if (kind == "leg") {
      ++legs;
      CHECK(f["properties"]["length_m"].get<double>() > 0.0);
    }
  }
  CHECK(cells == g.layout.cells.size());
  CHECK(cells >= 3);
  CHECK(legs == g.layout.legs.size());
}

}  // namespace
}  // namespace auvplan::generator
