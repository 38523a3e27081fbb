#include "generator/mission.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include <doctest/doctest.h>

#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

using nlohmann::json;

// The InputError message of parsing `mission`, or "" when it parses.
TEST_CASE("a valid local mission is read with its units converted") {
  const Mission m = parse_mission(testing::box_mission().dump(), "m.json");
  CHECK(m.name == "box");
  CHECK(m.area.size() == 4);
  CHECK(m.depth_m == 10.0);
  CHECK(m.start.heading_rad == doctest::Approx(std::numbers::pi / 2));  // compass 0 = north
  CHECK(m.vehicle.max_pitch_rad == doctest::Approx(std::numbers::pi / 6));
  CHECK(m.sonar_range_per_side_m == 56.0);
  CHECK(!m.origin);
  CHECK(!m.gps.allowed);
}

TEST_CASE("a WGS84 mission is converted to local metres around its origin") {
  json j = testing::box_mission();
  j["coordinates"] = "wgs84";
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}};
  // ~300 m east and ~350 m north of the origin at 41 degrees north.
  const double dlon = 300.0 / (111320.0 * std::cos(41.0 * std::numbers::pi / 180.0));
  const double dlat = 350.0 / 111035.0;
  j["area"]["polygon"] = {{-8.7, 41.0}, {-8.7 + dlon, 41.0}, {-8.7 + dlon, 41.0 + dlat}, {-8.7, 41.0 + dlat}};
  j["start"]["position"] = {-8.7 + dlon / 10, 41.0 - dlat / 7};
  const Mission m = parse_mission(j.dump(), "m.json");
  REQUIRE(m.origin);
  CHECK(m.area[0].x_m == doctest::Approx(0.0).epsilon(1e-9).scale(1));
  CHECK(m.area[2].x_m == doctest::Approx(300.0).epsilon(0.005));
  CHECK(m.area[2].y_m == doctest::Approx(350.0).epsilon(0.005));
}

TEST_CASE("a WGS84 area across the antimeridian is the same area; a point far from the origin is rejected") {
  json j = testing::box_mission();
  j["coordinates"] = "wgs84";
  const double dlon = 300.0 / (111320.0 * std::cos(41.0 * std::numbers::pi / 180.0));
  const double dlat = 350.0 / 111035.0;
  const double west = 180.0 - dlon / 2;  // the area's east half lies beyond the antimeridian, at -180 + dlon / 2
  j["area"]["polygon"] = {
      {west, 41.0}, {west + dlon - 360.0, 41.0}, {west + dlon - 360.0, 41.0 + dlat}, {west, 41.0 + dlat}};
  j["start"]["position"] = {west, 41.0 - dlat / 7};
  const Mission m = parse_mission(j.dump(), "m.json");
  CHECK(m.area[1].x_m == doctest::Approx(300.0).epsilon(0.005));
  CHECK(m.area[2].y_m == doctest::Approx(350.0).epsilon(0.005));
  // The same polygon with an origin on the other side of the Earth: its tangent plane would fold the area (to an
  // eighth of its size and a tenth of its width), so the point is rejected, naming it.
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}};
  CHECK(testing::mission_error(j).find("m.json: /area/polygon/0: expected a point within 100 km of the mission's "
                                       "origin") == 0);
  // 100 km is the bound: an origin 90 km west of the area is accepted, 110 km is not.
  const double per_km = 1.0 / (111.32 * std::cos(41.0 * std::numbers::pi / 180.0));
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", west - 90.0 * per_km}};
  CHECK_NOTHROW(parse_mission(j.dump(), "m.json"));
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", west - 110.0 * per_km}};
  CHECK(testing::mission_error(j).find("m.json: /area/polygon/0: expected a point within 100 km") == 0);
}

TEST_CASE("a POD curve and threshold give the sonar range (eq. 3-1)") {
  json j = testing::box_mission();
  j["sonar"] = {{"pod_curve",
                 {{{"range_m", 0}, {"probability", 0.2}},
                  {{"range_m", 10}, {"probability", 0.95}},
                  {{"range_m", 40}, {"probability", 0.9}},
                  {{"range_m", 80}, {"probability", 0.5}}}},
                {"pod_threshold", 0.8}};
  const Mission m = parse_mission(j.dump(), "m.json");
  CHECK(m.sonar_range_per_side_m == doctest::Approx(50.0));  // 0.9 -> 0.5 over 40 m crosses 0.8 at 40 + 10
}

TEST_CASE("a coverage requirement is read with its defaults, and bad ones are rejected naming the field") {
  json j = testing::box_mission();
  CHECK(!parse_mission(j.dump(), "m.json").coverage_requirement);
  j["coverage_requirement"] = {{"mean_percent", 99.9}, {"full_runs_percent", 97}};
  const Mission m = parse_mission(j.dump(), "m.json");
  REQUIRE(m.coverage_requirement);
  CHECK(m.coverage_requirement->mean_percent == 99.9);
  CHECK(m.coverage_requirement->full_runs_percent == 97.0);
  CHECK(m.coverage_requirement->full_threshold_percent == 99.5);
  CHECK(m.coverage_requirement->runs == 100);
  CHECK(m.coverage_requirement->seed == 1000001);
  CHECK(!m.coverage_requirement->max_operation_time_s);

  j["coverage_requirement"] = {{"mean_percent", 99}, {"runs", 20}, {"seed", 7}, {"full_threshold_percent", 98}};
  const Mission n = parse_mission(j.dump(), "m.json");
  CHECK(n.coverage_requirement->runs == 20);
  CHECK(n.coverage_requirement->seed == 7);
  CHECK(n.coverage_requirement->full_runs_percent == 0.0);
  CHECK(n.coverage_requirement->full_threshold_percent == 98.0);

  j["coverage_requirement"] = {{"mean_percent", 120}};
  CHECK(testing::mission_error(j) ==
        "m.json: /coverage_requirement/mean_percent: expected a percentage in [0, 100], got number 120");
  j["coverage_requirement"] = {{"full_runs_percent", 90}};
  CHECK(testing::mission_error(j) ==
        "m.json: /coverage_requirement/mean_percent: required key is missing (expected a number)");
  j["coverage_requirement"] = {{"mean_percent", 99}, {"runs", 0}};
  CHECK(testing::mission_error(j).find("m.json: /coverage_requirement/runs: expected an integer >= 1") == 0);
  j["coverage_requirement"] = {{"mean_percent", 99}, {"seed", 1.5}};
  CHECK(testing::mission_error(j) ==
        "m.json: /coverage_requirement/seed: expected an integer in [0, 9e15], got number 1.5");
  j["coverage_requirement"] = {{"mean_percent", 99}, {"max_operation_time_s", 3067}};
  CHECK(*parse_mission(j.dump(), "m.json").coverage_requirement->max_operation_time_s == 3067.0);
  j["coverage_requirement"] = {{"mean_percent", 99}, {"max_operation_time_s", 0}};
  CHECK(testing::mission_error(j) ==
        "m.json: /coverage_requirement/max_operation_time_s: expected a number > 0, got number 0");
  j["coverage_requirement"] = {{"mean_percent", 99}, {"confidence", 0.95}};
  CHECK(testing::mission_error(j).find("m.json: /coverage_requirement/confidence: unknown key") == 0);
}

TEST_CASE("bad missions are rejected with the JSON pointer and what was expected") {
  SUBCASE("self-intersecting polygon") {
    json j = testing::box_mission();
    j["area"]["polygon"] = {{0, 0}, {300, 350}, {300, 0}, {0, 350}};
    const std::string e = testing::mission_error(j);
    CHECK(e.find("m.json: /area/polygon: expected a simple polygon, but edges 0 and 2 intersect") == 0);
  }
  SUBCASE("zero bit rate") {
    json j = testing::box_mission();
    j["communication_areas"] =
        json::array({{{"polygon", {{0, 400}, {50, 400}, {50, 450}}}, {"bit_rate_bytes_per_s", 0}}});
    CHECK(testing::mission_error(j) ==
          "m.json: /communication_areas/0/bit_rate_bytes_per_s: expected a number > 0, got number 0");
  }
  SUBCASE("speed <= 0") {
    json j = testing::box_mission();
    j["vehicle"]["survey_speed_mps"] = -1.5;
    CHECK(testing::mission_error(j) == "m.json: /vehicle/survey_speed_mps: expected a number > 0, got number -1.5");
  }
  SUBCASE("sonar range below one leg's growth") {
    json j = testing::box_mission();
    j["navigation"]["growth_straight_per_m"] = 0.35;  // 122.5 m over a 350 m leg, swath 112 m
    CHECK(testing::mission_error(j).find(
              "m.json: /sonar: expected a sonar swath (112.000000 m) larger than the uncertainty after "
              "one leg (122.500000 m)") == 0);
  }
  SUBCASE("unknown key") {
    json j = testing::box_mission();
    j["vehicle"]["top_speed_mps"] = 2;
    CHECK(testing::mission_error(j).find(
              "m.json: /vehicle/top_speed_mps: unknown key (expected one of: home, max_climb_rate_mps, "
              "max_depth_m, max_dive_rate_mps, max_pitch_deg, max_speed_mps, min_turn_radius_m, navigation_grade, "
              "sensors, survey_speed_mps, transit_speed_mps)") == 0);
  }
  SUBCASE("wrong type") {
    json j = testing::box_mission();
    j["area"]["depth_m"] = "deep";
    CHECK(testing::mission_error(j) == "m.json: /area/depth_m: expected a number, got string \"deep\"");
  }
  SUBCASE("missing required key") {
    json j = testing::box_mission();
    j["vehicle"].erase("min_turn_radius_m");
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/min_turn_radius_m: required key is missing (expected a number)");
  }
  SUBCASE("bad point") {
    json j = testing::box_mission();
    j["start"]["position"] = {1, 2, 3};
    CHECK(testing::mission_error(j) == "m.json: /start/position: expected a point [x_m, y_m], got an array");
  }
  SUBCASE("data with nowhere to hand it over") {
    json j = testing::box_mission();
    j["data"] = {{"per_leg_bytes", 30}};
    CHECK(testing::mission_error(j).find("m.json: /data/per_leg_bytes: data must be handed over") == 0);
  }
  // Values each in range that break the problem's numbers (tests/bench/random_missions.py).
  SUBCASE("a turning radius beyond the coordinates' 1e8 m") {
    json j = testing::box_mission();
    j["vehicle"]["min_turn_radius_m"] = 1e300;  // made gps_segments loop until std::bad_alloc (exit 3)
    CHECK(testing::mission_error(j).find("m.json: /vehicle/min_turn_radius_m: expected at most 1e8 m") == 0);
    j["vehicle"]["min_turn_radius_m"] = 10;
    j["area"]["depth_m"] = 1.5e8;
    CHECK(testing::mission_error(j).find("m.json: /area/depth_m: expected at most 1e8 m") == 0);
  }
  SUBCASE("a speed, a swath or a bit rate that rounds down to 0 at generator.decimals") {
    json j = testing::box_mission();
    j["vehicle"]["survey_speed_mps"] = 1e-300;  // was 0 in the problem: "proved unsolvable"
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/survey_speed_mps: expected a speed of at least 0.010000 (generator.decimals "
          "= 2 digits; it is rounded down in the problem and would be 0), got 0.000000");
    j["vehicle"]["survey_speed_mps"] = 0.4;
    j["generator"]["decimals"] = 0;
    CHECK(testing::mission_error(j).find("m.json: /vehicle/survey_speed_mps: expected a speed of at least 1.000000") ==
          0);
    j["generator"]["decimals"] = 2;
    j["vehicle"]["transit_speed_mps"] = 0.004;
    CHECK(testing::mission_error(j).find("m.json: /vehicle/transit_speed_mps: expected a speed of at least 0.010000") ==
          0);
    j["vehicle"]["transit_speed_mps"] = 2.0;
    j["communication_areas"] =
        json::array({{{"polygon", {{0, 400}, {50, 400}, {50, 450}}}, {"bit_rate_bytes_per_s", 0.001}}});
    CHECK(testing::mission_error(j).find(
              "m.json: /communication_areas/0/bit_rate_bytes_per_s: expected a bit rate of at least "
              "0.010000") == 0);
    j["communication_areas"][0]["bit_rate_bytes_per_s"] = 0.01;  // the least that stays
    CHECK(parse_mission(j.dump(), "m.json").comm_areas[0].bit_rate_bytes_per_s == 0.01);
  }
  SUBCASE("a data threshold that rounds to the leg's data") {
    json j = testing::box_mission();
    j["communication_areas"] =
        json::array({{{"polygon", {{0, 400}, {50, 400}, {50, 450}}}, {"bit_rate_bytes_per_s", 10}}});
    j["data"] = {{"per_leg_bytes", 0.5}, {"threshold_bytes", 0.505}};
    j["generator"]["decimals"] = 0;  // 0.5 up to 1, 0.505 down to 0
    CHECK(testing::mission_error(j).find("m.json: /data/threshold_bytes: expected a threshold above per_leg_bytes at "
                                         "generator.decimals = 0 digits") == 0);
    j["generator"]["decimals"] = 3;  // 0.5 < 0.505
    CHECK(*parse_mission(j.dump(), "m.json").data_threshold_bytes == 0.505);
  }
  SUBCASE("GPS fixes that need more than 1e5 helix turns") {
    json j = testing::box_mission();
    j["gps"] = {{"allowed", true}};
    j["vehicle"]["max_pitch_deg"] = 1e-6;  // 2 x 10 / tan(1e-6 deg) = 1.15e9 m of track, radius 10 m
    CHECK(testing::mission_error(j) ==
          "m.json: /gps: expected GPS fixes a vehicle can fly: at /area/depth_m and "
          "/vehicle/max_pitch_deg a fix needs 1.14592e+09 m of track, more than 1e5 helix turns of "
          "/vehicle/min_turn_radius_m (set /gps/allowed false)");
    j["gps"]["allowed"] = false;  // no fix, no helix
    CHECK(parse_mission(j.dump(), "m.json").vehicle.max_pitch_rad > 0.0);
  }
  SUBCASE("not JSON at all") {
    try {
      parse_mission("{\"name\": ", "m.json");
      FAIL("no error");
    } catch (const model::InputError& e) {
      CHECK(std::string(e.what()).find("m.json: not valid JSON") == 0);
    }
  }
}

}  // namespace
}  // namespace auvplan::generator

namespace auvplan::generator {
namespace {

TEST_CASE("the vehicle described once: grade, sensor overrides, limits and current are read (issue 14)") {
  json j = testing::box_mission();
  j.erase("navigation");
  j["vehicle"]["navigation_grade"] = "fog_ins_dvl";
  j["vehicle"]["sensors"] = {{"gps_noise_m", 2.5}, {"dvl", true}, {"velocity_scale_sigma", 0.001}};
  j["vehicle"]["max_speed_mps"] = 2.0;
  j["vehicle"]["max_climb_rate_mps"] = 1.2;
  j["current"] = {{"east_mps", 0.2}, {"variation_sigma_mps", 0.05}};
  const Mission m = parse_mission(j.dump(), "m.json");
  CHECK(m.navigation.source == NavigationSource::Propagated);
  CHECK(m.navigation.grade == "fog_ins_dvl");
  CHECK(m.navigation.sensors.gps_noise_m == 2.5);
  CHECK(m.navigation.sensors.velocity_scale_sigma == 0.001);
  CHECK(m.navigation.sensors.heading_bias_walk_rad_rts ==
        find_navigation_grade("fog_ins_dvl")->sensors.heading_bias_walk_rad_rts);
  CHECK(m.vehicle.limits.max_speed_mps == 2.0);
  CHECK(m.vehicle.limits.max_climb_rate_mps == 1.2);
  CHECK(!m.vehicle.limits.max_dive_rate_mps);
  CHECK(m.current.east_mps == 0.2);
  CHECK(m.current.variation_time_constant_s == 600.0);
  CHECK(m.navigation.growth_straight_per_m > 0.0);  // propagated
}

TEST_CASE("a speed or manoeuvre beyond the vehicle's stated limits is an input error, never a silent cap") {
  SUBCASE("survey speed above the maximum speed") {
    json j = testing::box_mission();
    j["vehicle"]["survey_speed_mps"] = 2.5;
    j["vehicle"]["transit_speed_mps"] = 1.5;
    j["vehicle"]["max_speed_mps"] = 2.0;
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/survey_speed_mps: expected a speed the vehicle can fly, at most "
          "/vehicle/max_speed_mps = 2 m/s, got 2.5");
  }
  SUBCASE("transit speed above the maximum speed") {
    json j = testing::box_mission();
    j["vehicle"]["max_speed_mps"] = 1.8;  // survey 1.0, transit 2.0
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/transit_speed_mps: expected a speed the vehicle can fly, at most "
          "/vehicle/max_speed_mps = 1.8 m/s, got 2");
  }
  SUBCASE("a GPS fix climbs faster than the stated climb rate") {
    json j = testing::box_mission();
    j["gps"] = {{"allowed", true}};
    j["vehicle"]["max_climb_rate_mps"] = 0.5;  // 2 m/s at 30 degrees: 1 m/s
    CHECK(testing::mission_error(j).find(
              "m.json: /vehicle/max_pitch_deg: expected a climb the vehicle can fly: at "
              "/vehicle/max_pitch_deg and /vehicle/transit_speed_mps a GPS fix climbs at 1 m/s, above "
              "/vehicle/max_climb_rate_mps = 0.5 m/s") == 0);
  }
  SUBCASE("a survey deeper than the vehicle's rated depth") {
    json j = testing::box_mission();
    j["area"]["depth_m"] = 120;
    j["vehicle"]["max_depth_m"] = 100;
    CHECK(testing::mission_error(j) ==
          "m.json: /area/depth_m: expected a depth the vehicle can dive to, at most /vehicle/max_depth_m = 100 m, "
          "got 120");
  }
  SUBCASE("no limit stated: nothing caps what the mission asks") {
    json j = testing::box_mission();
    j["vehicle"]["survey_speed_mps"] = 2.5;
    j["vehicle"]["transit_speed_mps"] = 3.0;
    CHECK(testing::mission_error(j) == "");
  }
  SUBCASE("an unknown grade names the ones there are") {
    json j = testing::box_mission();
    j["vehicle"]["navigation_grade"] = "ring_laser";
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/navigation_grade: expected one of \"mems_ahrs_dvl\", \"fog_ins_dvl\", "
          "\"mems_ahrs_no_dvl\", got string \"ring_laser\"");
  }
  SUBCASE("neither growth numbers nor a grade") {
    json j = testing::box_mission();
    j.erase("navigation");
    CHECK(testing::mission_error(j).find("m.json: /navigation: required key is missing") == 0);
  }
  SUBCASE("a current as fast as the vehicle") {
    json j = testing::box_mission();
    j["current"] = {{"east_mps", 1.0}};
    CHECK(testing::mission_error(j).find("m.json: /current/east_mps: expected a current slower than the vehicle's") ==
          0);
  }
}

TEST_CASE("the vehicle's operational limits for its IMC plan: rated depth and home, named by pointer when bad") {
  json j = testing::box_mission();
  j["vehicle"]["max_depth_m"] = 50;
  j["vehicle"]["home"] = {{"lat_deg", 41.185}, {"lon_deg", -8.7062}, {"max_distance_m", 3000}};
  const Mission m = parse_mission(j.dump(), "m.json");
  CHECK(m.vehicle.limits.max_depth_m == 50.0);
  REQUIRE(m.vehicle.home.has_value());
  CHECK(m.vehicle.home->position.lat_deg == 41.185);
  CHECK(m.vehicle.home->max_distance_m == 3000.0);
  SUBCASE("a home without its radius") {
    j["vehicle"]["home"].erase("max_distance_m");
    CHECK(testing::mission_error(j).find("m.json: /vehicle/home/max_distance_m: ") == 0);
  }
  SUBCASE("a home latitude out of range") {
    j["vehicle"]["home"]["lat_deg"] = 141.185;
    CHECK(testing::mission_error(j) ==
          "m.json: /vehicle/home/lat_deg: expected a latitude within [-89, 89] degrees, got number 141.185");
  }
  SUBCASE("a rated depth that is not positive") {
    j["vehicle"]["max_depth_m"] = 0;
    CHECK(testing::mission_error(j).find("m.json: /vehicle/max_depth_m: expected a number > 0") == 0);
  }
}

}  // namespace
}  // namespace auvplan::generator
