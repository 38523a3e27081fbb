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

}  // namespace
}  // namespace auvplan::generator
