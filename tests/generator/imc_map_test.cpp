#include "generator/imc_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include <doctest/doctest.h>

#include "generator/geodesy.hpp"
#include "generator/imc/codec.hpp"
#include "generator/problem_generator.hpp"
#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// The box (growth 0.01 per m: its cells need no fix) with an origin, a hole, a zone with a 10 m clearance and a home.
Mission georeferenced_box_with_zone() {
  nlohmann::json j = testing::box_mission();
  j["origin"] = {{"lat_deg", 41.18}, {"lon_deg", -8.70}};
  j["area"]["holes"] = nlohmann::json::parse("[[[40, 280], [60, 280], [60, 300], [40, 300]]]");
  j["no_go"] = nlohmann::json::parse(R"([{"name": "wreck", "polygon": [[140, 150], [170, 150], [170, 180], [140, 180]],
                                          "clearance_m": 10}])");
  j["navigation"] = {{"growth_straight_per_m", 0.01}, {"growth_turning_per_m", 0.01}};
  j["vehicle"]["home"] = {{"lat_deg", 41.179}, {"lon_deg", -8.701}, {"max_distance_m", 5000}};
  return parse_mission(j.dump());
}

Point2 local(const Mission& m, const imc::MapPoint& p) {
  return to_local(*m.origin, LonLat{p.lon / kRad, p.lat / kRad});
}

double distance_to_polygon(Point2 p, const Polygon2& poly) {
  double best = INFINITY;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
    const double t = std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(p.x_m - (a.x_m + t * dx), p.y_m - (a.y_m + t * dy)));
  }
  return best;
}

TEST_CASE("the IMC map holds the area, its hole, the zone, its clearance, the cells, the start and the home") {
  const Mission m = georeferenced_box_with_zone();
  const GeneratedProblem g = generate_problem(m);
  REQUIRE_FALSE(g.layout.cells.empty());  // laid out over cells (one: its lines pass beside the zone)
  const imc::Map map = imc_map(m, g.layout, "box");
  CHECK(map.id == "box");
  const auto find = [&](const std::string& id) {
    const auto it =
        std::find_if(map.features.begin(), map.features.end(), [&](const imc::MapFeature& f) { return f.id == id; });
    REQUIRE(it != map.features.end());
    return *it;
  };
  // Area, hole, zone: their vertices, each once, back to the mission's local metres within a millimetre.
  const imc::MapFeature area = find("area0");
  CHECK(area.feature_type == imc::MapFeatureType::ContouredPolygon);
  REQUIRE(area.feature.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(std::hypot(local(m, area.feature[i]).x_m - m.area[i].x_m, local(m, area.feature[i]).y_m - m.area[i].y_m) <
          1e-3);
  }
  CHECK(find("area0_hole0").feature.size() == 4);
  const imc::MapFeature zone = find("no_go_wreck");
  CHECK(zone.feature_type == imc::MapFeatureType::FilledPolygon);
  CHECK(zone.rgb_red == 220);
  CHECK(std::hypot(local(m, zone.feature[2]).x_m - 170.0, local(m, zone.feature[2]).y_m - 180.0) < 1e-3);
  // The clearance: a ring around the zone between the clearance and its 16-gon's circumradius away.
  const imc::MapFeature grown = find("no_go_clearance0");
  CHECK(grown.feature.size() > 4);
  for (const imc::MapPoint& p : grown.feature) {
    const double d = distance_to_polygon(local(m, p), m.no_go[0].polygon);
    CHECK(d >= 10.0 - 1e-3);
    CHECK(d <= 10.0 / std::cos(std::numbers::pi / 16) + 1e-3);
  }
  std::size_t cells = 0;
  for (const imc::MapFeature& f : map.features) cells += f.id.starts_with("cell") ? 1 : 0;
  CHECK(cells == g.layout.cells.size());
  const imc::MapFeature start = find("start");
  CHECK(start.feature_type == imc::MapFeatureType::StartLocation);
  REQUIRE(start.feature.size() == 1);
  CHECK(std::hypot(local(m, start.feature[0]).x_m - 30.0, local(m, start.feature[0]).y_m + 50.0) < 1e-3);
  const imc::MapFeature home = find("home");
  CHECK(home.feature_type == imc::MapFeatureType::HomeReference);
  CHECK(home.feature[0].lat == doctest::Approx(41.179 * kRad));
  CHECK(home.feature[0].lon == doctest::Approx(-8.701 * kRad));
  // The binary packet reads back as the same map.
  const imc::Packet back = imc::decode(imc::encode(map));
  REQUIRE(back.message.get_if<imc::Map>() != nullptr);
  CHECK(*back.message.get_if<imc::Map>() == map);
}

TEST_CASE("a mission without an origin has no IMC map") {
  const Mission m = parse_mission(testing::box_mission().dump());
  const GeneratedProblem g = generate_problem(m);
  CHECK_THROWS_AS(imc_map(m, g.layout, "box"), model::InputError);
}

}  // namespace
}  // namespace auvplan::generator
