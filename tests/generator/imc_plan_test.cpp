#include "generator/imc_plan.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include <doctest/doctest.h>

#include "generator/path_planner.hpp"
#include "generator/imc/codec.hpp"
#include "generator/imc/json.hpp"
#include "generator/imc/plan_check.hpp"
#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

TEST_CASE("an IMC PlanSpecification with FollowPath per step and a PopUp for the GPS fix") {
  nlohmann::json j = testing::box_mission();
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}};
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"surface_time_s", 30}, {"fix_uncertainty_m", 1}};
  const Mission m = parse_mission(j.dump());
  const GeneratedProblem g = generate_problem(m);
  const std::vector<PlanStep> plan{{"transit", {"start", "wp0"}},
                                   {"survey", {"wp0", "wp1"}},
                                   {"transit_gps", {"wp1", "wp3"}},
                                   {"survey", {"wp3", "wp2"}}};
  const PlannedPath p = plan_path(plan, g, m);
  const auto doc = nlohmann::json::parse(to_imc_plan(m, p.path, "box"));
  CHECK(doc["abbrev"] == "PlanSpecification");
  const auto& man = doc["maneuvers"];
  REQUIRE(man.size() == 6);  // transit, survey, climb, popup, descent, survey
  CHECK(man[0]["data"]["abbrev"] == "FollowPath");
  // The climb to the surface as planned: its last point at depth 0.
  const auto& climb = man[2]["data"];
  CHECK(climb["abbrev"] == "FollowPath");
  CHECK(climb["z"].get<double>() + climb["points"].back()["z"].get<double>() == doctest::Approx(0.0).epsilon(0.01));
  CHECK(climb["points"].front()["z"].get<double>() == 0.0);
  // The fix at the surface: z 0 (DUNE's PopUp goes back down to its z), the hold alone (the 20 m surface run is its
  // way to lat/lon).
  CHECK(man[3]["data"]["abbrev"] == "PopUp");
  CHECK(man[3]["data"]["flags"] == "FLG_WAIT_AT_SURFACE");
  CHECK(man[3]["data"]["z"].get<double>() == 0.0);
  CHECK(man[3]["data"]["duration"].get<int>() >= 30);
  CHECK(man[3]["data"]["duration"].get<int>() < 30 + 10);
  CHECK(man[4]["data"]["abbrev"] == "FollowPath");
  CHECK(doc["transitions"].size() == 5);
  // The survey leg: points north of its reference, at constant depth, lat/lon in radians.
  const auto& leg = man[1]["data"];
  CHECK(leg["lat"].get<double>() == doctest::Approx(41.0 * 3.14159265 / 180.0).epsilon(1e-4));
  CHECK(leg["points"].back()["x"].get<double>() > 350.0);
  CHECK(leg["points"].back()["z"].get<double>() == 0.0);
  CHECK(leg["speed"].get<double>() == doctest::Approx(1.0));
  // Without an origin there is nothing to georeference.
  const Mission local = parse_mission(testing::box_mission().dump());
  CHECK_THROWS_AS(to_imc_plan(local, p.path, "box"), model::InputError);
}

TEST_CASE("the binary packet and the JSON form hold the same PlanSpecification") {
  nlohmann::json j = testing::box_mission();
  j["origin"] = {{"lat_deg", 41.185}, {"lon_deg", -8.7062}};
  const Mission m = parse_mission(j.dump());
  const GeneratedProblem g = generate_problem(m);
  const std::vector<PlanStep> plan{{"transit", {"start", "wp0"}}, {"survey", {"wp0", "wp1"}}};
  const PlannedPath p = plan_path(plan, g, m);
  const imc::PlanSpecification spec = imc_plan(m, p.path, "box");
  const imc::Packet packet = imc::decode(to_imc_packet(m, p.path, "box"));
  CHECK(packet.header.mgid == imc::PlanSpecification::kId);
  CHECK(packet.header.timestamp == 0.0);
  CHECK(packet.message == imc::Message(spec));
  CHECK(nlohmann::json::parse(to_imc_plan(m, p.path, "box")) == imc::to_json(spec));
  REQUIRE(spec.maneuvers.size() == 2);
  const auto* leg = spec.maneuvers[1].data->get_if<imc::FollowPath>();
  REQUIRE(leg != nullptr);
  CHECK(leg->z_units == imc::ZUnits::Depth);
  CHECK(leg->z == 10.0f);
  CHECK(leg->lat == doctest::Approx(41.185 * 3.14159265358979 / 180.0).epsilon(1e-5));
  // The level straight leg (350 m and its run-in, due north) by its two ends, in centimetres from the reference.
  REQUIRE(leg->points.size() == 2);
  CHECK(leg->points.front() == imc::PathPoint{0.0f, 0.0f, 0.0f});
  CHECK(leg->points.back().x > 350.0f);
  CHECK(std::abs(leg->points.back().y) < 0.02f);
  CHECK(leg->points.back().z == 0.0f);
  // The transit turns (Dubins arcs): a point every 10 m or less there, none twice in a row.
  const auto* transit = spec.maneuvers[0].data->get_if<imc::FollowPath>();
  REQUIRE(transit != nullptr);
  CHECK(transit->points.size() > 3);
  for (std::size_t i = 1; i < transit->points.size(); ++i) {
    const imc::PathPoint& a = transit->points[i - 1];
    const imc::PathPoint& b = transit->points[i];
    CHECK(std::hypot(b.x - a.x, b.y - a.y, b.z - a.z) > 0.0f);
  }
  CHECK(spec.transitions.size() == 1);
  CHECK(spec.transitions[0].conditions == "ManeuverIsDone");
}

TEST_CASE("a maneuver longer than IMC's uint16_t timeout gets the largest one, 65535 s") {
  nlohmann::json j = testing::box_mission();
  j["origin"] = {{"lat_deg", 41.185}, {"lon_deg", -8.7062}};
  j["vehicle"]["survey_speed_mps"] = 0.01;  // the 350 m leg takes 35000 s: twice that and 60 s exceed 65535
  const Mission m = parse_mission(j.dump());
  const PlannedPath p = plan_path({{"transit", {"start", "wp0"}}, {"survey", {"wp0", "wp1"}}}, generate_problem(m), m);
  const imc::PlanSpecification spec = imc_plan(m, p.path, "slow");
  REQUIRE(spec.maneuvers.size() == 2);
  CHECK(spec.maneuvers[0].data->get_if<imc::FollowPath>()->timeout < 65535);  // the transit at 2 m/s
  CHECK(spec.maneuvers[1].data->get_if<imc::FollowPath>()->timeout == 65535);
}

TEST_CASE("the vehicle plan passes its checks against the mission's limits; one beyond its home's radius fails") {
  nlohmann::json j = testing::box_mission();
  j["origin"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}};
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"surface_time_s", 30}, {"fix_uncertainty_m", 1}};
  const std::vector<PlanStep> plan{{"transit", {"start", "wp0"}},
                                   {"survey", {"wp0", "wp1"}},
                                   {"transit_gps", {"wp1", "wp3"}},
                                   {"survey", {"wp3", "wp2"}}};
  const auto issues = [&](const nlohmann::json& mission) {
    const Mission m = parse_mission(mission.dump());
    const PlannedPath p = plan_path(plan, generate_problem(m), m);
    return imc::check_plan(imc_plan(m, p.path, "box"), vehicle_plan_limits(m));
  };
  // No limits stated: the survey depth (and a centimetre of rounding), no home.
  CHECK(issues(j).empty());
  const imc::PlanLimits defaults = vehicle_plan_limits(parse_mission(j.dump()));
  CHECK(defaults.max_depth_m == doctest::Approx(j["area"]["depth_m"].get<double>() + 0.01));
  CHECK_FALSE(defaults.home.has_value());
  SUBCASE("home near, rated deep enough") {
    j["vehicle"]["max_depth_m"] = 100;
    j["vehicle"]["home"] = {{"lat_deg", 41.0}, {"lon_deg", -8.7}, {"max_distance_m", 2000}};
    CHECK(issues(j).empty());
  }
  SUBCASE("a home 5 km away with a 2 km radius") {
    j["vehicle"]["home"] = {{"lat_deg", 41.045}, {"lon_deg", -8.7}, {"max_distance_m", 2000}};
    const auto found = issues(j);
    REQUIRE_FALSE(found.empty());
    CHECK(found.front().where.find("maneuver 1 (FollowPath)") == 0);
    CHECK(found.front().what.find("m from home, beyond the 2000 m allowed") != std::string::npos);
  }
}

}  // namespace
}  // namespace auvplan::generator
