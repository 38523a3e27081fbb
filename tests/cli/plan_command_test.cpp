// auvplan plan --simulate: the certified path and the lawnmower flown as `auvplan simulate` flies them.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "generator/imc/codec.hpp"
#include "generator/imc/json.hpp"
#include "tests/cli/run_program.hpp"

namespace {

using auvplan::cli_test::run_auvplan;

const std::string kMission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json";

std::string output_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("auvplan-plan-test-" + name)).string();
}

// The one IMC packet a file holds.
auvplan::imc::Packet decode_file(const std::string& path) {
  const std::string text = auvplan::cli_test::slurp(path);
  return auvplan::imc::decode(std::vector<std::uint8_t>(text.begin(), text.end()));
}

}  // namespace

TEST_CASE("plan --simulate N: the same runs as simulate --runs N, in the summary and beside the certificate") {
  const std::string dir = output_dir("simulate");
  const auto r = run_auvplan({"plan", kMission, "-o", dir, "--simulate", "4", "--time-limit", "60", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  REQUIRE(summary.contains("simulated_coverage"));
  const auto& simulated = summary["simulated_coverage"];
  CHECK(simulated["runs"] == 4);
  CHECK(simulated["runs_completed"] == 4);
  CHECK(simulated["stopped_by"] == "none");
  const auto s = run_auvplan({"simulate", kMission, "--runs", "4", "--seed", "1", "--json"});
  REQUIRE(s.exit_code == 0);
  const auto reference = nlohmann::json::parse(s.out)["paths"];
  for (const char* path : {"planned", "lawnmower"}) {
    CAPTURE(path);
    const auto& got = simulated["paths"][path];
    CHECK(got["coverage_mean"].get<double>() == doctest::Approx(reference[path]["coverage_mean"].get<double>()));
    CHECK(got["runs_full"] == reference[path]["runs_full"]);
    CHECK(got["operation_time_mean_s"].get<double>() ==
          doctest::Approx(reference[path]["operation_time_mean_s"].get<double>()));
    CHECK(got["coverage_mean"].get<double>() > 90.0);
    CHECK(got["coverage_mean"].get<double>() <= 100.0);
  }
  std::ifstream in(dir + "/certificate.json");
  const auto certificate = nlohmann::json::parse(in);
  CHECK(certificate["verdict"] == "certified");  // the runs are evidence beside the verdict, not part of it
  CHECK(certificate["simulated_coverage"]["paths"] == simulated["paths"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan of a georeferenced mission writes the IMC PlanSpecification as a packet and in its JSON form") {
  const std::string dir = output_dir("imc");
  const auto r = run_auvplan(
      {"plan", std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/lonlat-pentagon.json", "-o", dir, "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(nlohmann::json::parse(r.out)["vehicle_plan"] == dir + "/vehicle_plan.imc");
  const auvplan::imc::Packet packet = decode_file(dir + "/vehicle_plan.imc");
  const auto* spec = packet.message.get_if<auvplan::imc::PlanSpecification>();
  REQUIRE(spec != nullptr);
  CHECK(spec->plan_id == "lonlat_pentagon");
  CHECK(spec->maneuvers.size() >= 2);
  CHECK(spec->start_man_id == "1");
  std::ifstream json_in(dir + "/vehicle_plan.imc.json");
  CHECK(nlohmann::json::parse(json_in) == auvplan::imc::to_json(packet.message));
  // The limits it was checked against, for dispatch: no rated depth stated, so the survey depth and a centimetre.
  std::ifstream limits_in(dir + "/vehicle_limits.json");
  const auto limits = nlohmann::json::parse(limits_in);
  CHECK(limits["max_depth_m"].get<double>() == doctest::Approx(25.01));
  CHECK_FALSE(limits.contains("home"));
  // The console's map beside it: the pentagon (5 vertices, contoured) and the start.
  CHECK(nlohmann::json::parse(r.out)["map"] == dir + "/map.imc");
  const auvplan::imc::Packet map_packet = decode_file(dir + "/map.imc");
  const auto* map = map_packet.message.get_if<auvplan::imc::Map>();
  REQUIRE(map != nullptr);
  REQUIRE(map->features.size() == 2);
  CHECK(map->features[0].id == "area0");
  CHECK(map->features[0].feature_type == auvplan::imc::MapFeatureType::ContouredPolygon);
  CHECK(map->features[0].feature.size() == 5);
  CHECK(map->features[1].feature_type == auvplan::imc::MapFeatureType::StartLocation);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan refuses to write a vehicle plan that fails the checks before sending: exit 1, what and where") {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/lonlat-pentagon.json");
  nlohmann::json mission = nlohmann::json::parse(in);
  // A home 35 km north of the survey with a 5 km radius: the wrong place (or degrees mistaken somewhere).
  mission["vehicle"]["home"] = {{"lat_deg", 41.5}, {"lon_deg", -8.72}, {"max_distance_m", 5000}};
  mission["vehicle"]["max_depth_m"] = 100;
  const std::string file = auvplan::cli_test::temporary_file("far-home.json", mission.dump());
  const std::string dir = output_dir("far-home");
  // A plan from an earlier run in the same directory does not survive: dispatch would send it.
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/vehicle_plan.imc") << "an earlier plan";
  std::ofstream(dir + "/selected_vehicle_plan.imc") << "an earlier selected plan";
  const auto r = run_auvplan({"plan", file, "-o", dir, "--json", "--model-check", "0"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("the vehicle plan is not written: it fails the checks before sending") != std::string::npos);
  CHECK(r.err.find("vehicle_plan.imc: maneuver 1 (FollowPath): is ") != std::string::npos);
  CHECK(r.err.find("m from home, beyond the 5000 m allowed") != std::string::npos);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["vehicle_plan"] == "not written: it fails the checks before sending");
  CHECK_FALSE(summary["vehicle_plan_issues"].empty());
  CHECK_FALSE(std::filesystem::exists(dir + "/vehicle_plan.imc"));
  CHECK_FALSE(std::filesystem::exists(dir + "/selected_vehicle_plan.imc"));
  CHECK(std::filesystem::exists(dir + "/vehicle_limits.json"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan without --simulate flies nothing; a negative count is bad input") {
  const std::string dir = output_dir("plain");
  const auto r = run_auvplan({"plan", kMission, "-o", dir, "--json"});
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(nlohmann::json::parse(r.out).contains("simulated_coverage"));
  std::filesystem::remove_all(dir);
  const auto bad = run_auvplan({"plan", kMission, "-o", dir, "--simulate", "-1"});
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--simulate") != std::string::npos);
}

namespace {

// 350 m legs over a 300 m wide area with GPS fixes; the requirement: every one of 6 runs (seeds 5..10) covers all of
// it. With the plan's time the flown time (issue 14) and legs credited with the uncertainty they end with, the
// certified plan (fixes in the turns) covers most runs in full; `optimistic` names the calibrated grade and credits
// it less than half its growth (0.02 per m). With the edge left free (and the area 330 m wide), the certified plan
// along the other edge (5 legs of 330 m) is the cheapest candidate: 1793.92 s planned against 1867.95 s for 5 legs of
// 350 m.
std::string requirement_mission(bool data, bool fix_edge = true, double mean_percent = 100.0, bool optimistic = false) {
  nlohmann::json j = nlohmann::json::parse(R"({"name": "small",
    "area": {"polygon": [[0, 0], [350, 0], [350, 300], [0, 300]], "depth_m": 10},
    "start": {"position": [-30, -30], "heading_deg": 90, "uncertainty_m": 4.5},
    "vehicle": {"survey_speed_mps": 1.2, "transit_speed_mps": 1.2, "min_turn_radius_m": 10, "max_pitch_deg": 20,
                "navigation_grade": "mems_ahrs_dvl"},
    "sonar": {"range_per_side_m": 50},
    "navigation": {"growth_straight_per_m": 0.05},
    "gps": {"allowed": true, "surface_distance_m": 20, "surface_time_s": 10, "fix_uncertainty_m": 1.0},
    "coverage_requirement": {"mean_percent": 100, "full_threshold_percent": 100, "full_runs_percent": 100,
                             "runs": 6, "seed": 5}})");
  if (data) {  // every candidate is planned longer than the bound
    j["data"] = {{"per_leg_bytes", 1000}};
    j["coverage_requirement"]["max_operation_time_s"] = 1000;
  }
  if (fix_edge)
    j["generator"] = {{"legs_along", "longest_edge"}};  // else the other edge's candidates too
  else
    j["area"]["polygon"] = {{0, 0}, {350, 0}, {350, 330}, {0, 330}};  // where the other edge's 5 legs are cheaper
  if (optimistic) {
    j["vehicle"]["navigation_grade"] = "mems_ahrs_dvl";
    j["navigation"]["growth_straight_per_m"] = 0.02;
  }
  if (mean_percent < 100.0) {
    j["coverage_requirement"]["mean_percent"] = mean_percent;
    j["coverage_requirement"]["full_runs_percent"] = 0;
  }
  const std::string name = std::string("requirement") + (data ? "-data" : "") + (fix_edge ? "" : "-free-edge") +
                           (mean_percent < 100.0 ? "-mean" : "") + (optimistic ? "-optimistic" : "") + ".json";
  return auvplan::cli_test::temporary_file(name, j.dump());
}

nlohmann::json read_json(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("plan with a coverage requirement selects the cheapest candidate that meets it and writes its path") {
  const std::string dir = output_dir("requirement");
  // The model check would (rightly) refuse to certify the optimistic model; here the requirement's runs decide. The
  // figures differ in the last digits between the GCC and clang builds (at 0bb1537 the certified plan meets it in both,
  // 99.996 % mean against 99.9956 %, and no other candidate is flown; the lane plan's files are tested by `plan
  // --lanes` below), so the rule is asserted, not the winner: candidates flown cheapest first, the first that meets
  // selected, its path written.
  nlohmann::json j = read_json(requirement_mission(false, true, 100.0, true));
  j["coverage_requirement"]["mean_percent"] = 99.99;
  j["coverage_requirement"]["full_threshold_percent"] = 99.97;
  const std::string mission = auvplan::cli_test::temporary_file("requirement-optimistic-99.99.json", j.dump());
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["coverage_requirement"]["verdict"] == "met");
  const auto requirement = read_json(dir + "/certificate.json")["coverage_requirement"];
  const auto& candidates = requirement["candidates"];
  REQUIRE(!candidates.empty());
  CHECK(candidates[0]["name"] == "certified_plan");
  for (std::size_t i = 0; i + 1 < candidates.size(); ++i) {
    CHECK(candidates[i]["meets"] == false);
    CHECK(candidates[i]["planned_operation_time_s"].get<double>() <=
          candidates[i + 1]["planned_operation_time_s"].get<double>());
  }
  CHECK(candidates.back()["meets"] == true);
  const std::string selected = summary["coverage_requirement"]["selected"];
  CHECK(selected == candidates.back()["name"].get<std::string>());
  CHECK(requirement["flown_path"] == selected);
  // Only certified plans are candidates: the mid-leg pattern is one of the lane model's plans now, not a path of its
  // own.
  for (const auto& c : candidates) {
    CHECK((c["name"] == "certified_plan" || c["name"] == "lane_plan"));
    CHECK(c["basis"].get<std::string>().find("validated") != std::string::npos);
  }
  CHECK(requirement["admitted"].get<std::string>().find("certified plans only") == 0);
  CHECK(requirement["why"].get<std::string>().find(selected + ": the cheapest certified candidate") == 0);
  if (selected == "lane_plan") {
    // The lane plan to fly is written beside the certified plan's, which stays as it is, and validates from its files.
    CHECK(candidates.back()["coverage_mean"].get<double>() >= 99.99);
    CHECK(read_json(dir + "/selected_path.geojson")["type"] == "FeatureCollection");
    CHECK(std::filesystem::exists(dir + "/selected_actions.json"));
    CHECK(read_json(dir + "/certificate.json")["lane_plan"]["validation"]["result"].get<std::string>().find(
              "valid, metric = ") == 0);
    const auto v = run_auvplan(
        {"validate", dir + "/selected_domain.pddl", dir + "/selected_problem.pddl", dir + "/selected_plan.pddl"});
    CAPTURE(v.out);
    CHECK(v.exit_code == 0);
  } else {
    CHECK(selected == "certified_plan");
    CHECK_FALSE(std::filesystem::exists(dir + "/selected_path.geojson"));
  }
  CHECK(std::filesystem::exists(dir + "/path.geojson"));
  CHECK(std::filesystem::exists(dir + "/plan.pddl"));

  // simulate flies the same selection as its planned path.
  const auto s = run_auvplan({"simulate", mission, "--runs", "2", "--baseline", "none", "--json"});
  REQUIRE(s.exit_code == 0);
  const auto simulated = nlohmann::json::parse(s.out);
  CHECK(simulated["planned_path"] == selected);
  CHECK(simulated["coverage_requirement"]["candidates"] == requirement["candidates"]);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan --lanes: the lane model's plan is the one to fly, written beside the certified plan and validated") {
  const std::string dir = output_dir("lanes");
  std::filesystem::remove_all(dir);
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/coverage-600x350.json";
  // --time-limit 30: the lane model gets 4 s for its 32 layouts, enough for each call's certificate under the
  // sanitizers too (with the default 4 s limit its share is 0.9 s, and a slow build may stop a search unproven).
  const auto r =
      run_auvplan({"plan", mission, "-o", dir, "--lanes", "--time-limit", "30", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["flown_path"] == "lane_plan");
  // 5 legs along the 600 m edge, each with a GPS fix in its middle (docs/benchmarks.md, "The lane model").
  CHECK(summary["lane_plan"]["operation_time_s"].get<double>() == doctest::Approx(4238.04));
  CHECK(summary["lane_plan"]["legs"] == 5);
  CHECK(summary["lane_plan"]["lane_geometry"] == true);
  CHECK(summary["lane_plan"]["validation"] == "valid, metric = 4238.04");
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["flown_path"] == "lane_plan");
  CHECK(certificate["lane_plan"]["flown"] == true);
  CHECK(certificate["lane_plan"]["fixes_mid_leg"] == 5);
  // The vehicle's error model on both: the lane plan's lanes hold at 3-sigma (0.76 m to spare at a leg's run-out);
  // the thesis-model plan's far edge has 18.47 m of swath beyond it for 47.26 m of 3-sigma (24 of 75 places).
  const auto& lane_errors = certificate["lane_plan"]["error_model_check"];
  CHECK(lane_errors["holds"] == true);
  CHECK(lane_errors["sections_checked"] == 4 * 9 + 2 * 9 + 5 * 2);  // 4 lanes and 2 edges at 9 places, 5 legs x 2 ends
  CHECK(lane_errors["least_margin_m"].get<double>() == doctest::Approx(0.76).epsilon(0.02));
  const auto& certified_errors = certificate["error_model_check"];
  CHECK(certified_errors["holds"] == false);
  CHECK(certified_errors["violations"] == 24);
  CHECK(certified_errors["least_margin_m"].get<double>() == doctest::Approx(-28.78).epsilon(0.01));
  // The summary shows both verdicts beside the certificate's, so a disagreement is not hidden in certificate.json.
  CHECK(summary["error_model_check"]["holds"] == false);
  CHECK(summary["error_model_check"]["violations"] == 24);
  CHECK(summary["lane_plan"]["error_model_check_holds"] == true);
  // The chosen layout's claim, proven by the search, is certified by the independent checker; a search a slow build
  // stops before its proof makes no claim (and the plan stays validated).
  const auto& chosen = certificate["lane_plan"]["layouts"][certificate["lane_plan"]["chosen"].get<std::size_t>()];
  CHECK(chosen["status"] == "solved");
  if (chosen["optimal"] == true) CHECK(chosen["certificate"] == "certified");
  // The files to fly validate together, read back by the validator as any other PDDL; the certified plan's too.
  const auto v = run_auvplan(
      {"validate", dir + "/selected_domain.pddl", dir + "/selected_problem.pddl", dir + "/selected_plan.pddl"});
  CAPTURE(v.out);
  CHECK(v.exit_code == 0);
  CHECK(run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"}).exit_code == 0);
  CHECK(read_json(dir + "/selected_path.geojson")["type"] == "FeatureCollection");
  CHECK(std::filesystem::exists(dir + "/selected_actions.json"));
  std::ifstream drawing(dir + "/selected_path.svg");
  const std::string svg((std::istreambuf_iterator<char>(drawing)), std::istreambuf_iterator<char>());
  CHECK(svg.rfind("<svg", 0) == 0);
  CHECK(svg.find("<polyline") != std::string::npos);  // the path flown
  // The lane model's domain and the thesis-model one differ: the lane plan does not validate against the other.
  CHECK(run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/selected_plan.pddl"}).exit_code ==
        1);

  // A mission the lane model does not cover: exit 2, naming the field.
  const auto cells = run_auvplan({"plan", std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/harbour-l-806x890.json",
                                  "-o", dir, "--lanes", "--model-check", "0"});
  CHECK(cells.exit_code == 2);
  CHECK(cells.err.find("--lanes: the lane model does not cover the mission") != std::string::npos);
  CHECK(cells.err.find("/generator/decomposition") != std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan with a coverage requirement no candidate meets: exit 1, the reason, the certified plan's outputs") {
  const std::string dir = output_dir("requirement-unmet");
  const auto r = run_auvplan({"plan", requirement_mission(true), "-o", dir, "--json"});
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("the coverage requirement is not met by any candidate") != std::string::npos);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["coverage_requirement"]["verdict"] == "not met");
  CHECK(summary["coverage_requirement"]["selected"].is_null());
  const auto requirement = read_json(dir + "/certificate.json")["coverage_requirement"];
  CHECK(requirement["candidates"].empty());  // nothing is flown
  // Both certified candidates, the lane plan (its data handed over on the way home) too, are planned above the bound.
  REQUIRE(requirement["not_applicable"].size() == 2);
  CHECK(requirement["not_applicable"][0]["name"] == "certified_plan");
  CHECK(requirement["not_applicable"][1]["name"] == "lane_plan");
  for (const auto& n : requirement["not_applicable"])
    CHECK(n["reason"].get<std::string>().find("> max_operation_time_s 1000.0 s") != std::string::npos);
  CHECK(requirement["why"].get<std::string>().find("no certified candidate was flown; the cheapest above "
                                                   "max_operation_time_s 1000.0 s is planned at ") == 0);
  CHECK(requirement["flown_path"] == "certified_plan");
  CHECK_FALSE(std::filesystem::exists(dir + "/selected_path.geojson"));
  CHECK(std::filesystem::exists(dir + "/path.geojson"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("plan with a coverage requirement and a free leg direction: the other edge's certified plan is output") {
  const std::string dir = output_dir("requirement-free-edge");
  const auto r = run_auvplan({"plan", requirement_mission(false, false, 99.9), "-o", dir, "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["coverage_requirement"]["selected"] == "certified_plan_other_edge");
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["verdict"] == "certified");
  const auto& candidates = certificate["coverage_requirement"]["candidates"];
  REQUIRE(candidates.size() == 1);  // the cheapest meets it: nothing else is flown
  CHECK(candidates[0]["planned_operation_time_s"].get<double>() == doctest::Approx(1793.92).epsilon(1e-4));
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(1793.92).epsilon(1e-4));
  CHECK_FALSE(std::filesystem::exists(dir + "/selected_path.geojson"));
  // The files written are the selected plan's, and they validate together.
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CAPTURE(v.out);
  CHECK(v.exit_code == 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE(
    "plan of the L-shaped harbour over its cell: validated, covered over the real region, cheaper than the rectangle") {
  // --model-check 0: the example's navigation numbers (a growth per metre, no grade) understate the simulated
  // vehicle's error, for the rectangle as for the cells (83.3 % of the legs within the 3-sigma): not the cells' doing.
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/harbour-l-806x890.json";
  const std::string dir = output_dir("cells");
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--time-limit", "4", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 6);
  CHECK(summary["iterations"] == 0);  // Algorithm 3.1's sub-problems are rectangles: cells are planned once
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["final_problem"]["valid"] == true);
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["area_m2"].get<double>() == doctest::Approx(538005.0));  // the L, not its rectangle
  CHECK(certificate["no_go"]["zones"] == 0);
  // Against the same mission over its bounding rectangle (measured 3578.41 s against 4239.23 s).
  std::ifstream in(mission);
  nlohmann::json rectangle = nlohmann::json::parse(in);
  rectangle["generator"]["decomposition"] = "bounding_rectangle";
  const std::string rect_file = output_dir("cells-rectangle") + ".json";
  std::ofstream(rect_file) << rectangle.dump();
  const auto rr = run_auvplan({"plan", rect_file, "-o", output_dir("cells-rectangle-out"), "--time-limit", "4",
                               "--model-check", "0", "--json"});
  REQUIRE(rr.exit_code == 0);
  const double cells = summary["operation_time_s"].get<double>();
  const double rect = nlohmann::json::parse(rr.out)["operation_time_s"].get<double>();
  CHECK(cells == doctest::Approx(3578.41).epsilon(1e-3));
  CHECK(rect == doctest::Approx(4239.23).epsilon(1e-3));
  CHECK(cells < 0.85 * rect);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CHECK(v.exit_code == 0);
}

TEST_CASE("plan of the wreck example: validated, covered over the region around the zone, clear of the zone") {
  // The cells west and east of the wreck get legs along the zone's side (north-south): legs towards it would stop a
  // turning radius before the grown zone and leave the strips beside it unimaged (3843.24 m^2 before).
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/wreck-600x400.json";
  const std::string dir = output_dir("wreck");
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--time-limit", "10", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 6);
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(1803.47).epsilon(1e-3));
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["verdict"] == "certified");
  CHECK(certificate["final_problem"]["valid"] == true);
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["uncovered_m2"].get<double>() < 1e-6);
  // 600 x 400 less the wreck grown by 20 m (the 16-gon sum of a 100 m square).
  CHECK(certificate["coverage"]["area_m2"].get<double>() == doctest::Approx(220726.96).epsilon(1e-6));
  CHECK(certificate["no_go"]["zones"] == 1);
  CHECK(certificate["no_go"]["clear"] == true);
  CHECK(certificate["no_go"]["samples"].get<int>() > 1000);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CHECK(v.exit_code == 0);
}

TEST_CASE("plan of a random area with two oblique no-go zones: one sweep, its lines beside the zones, certified") {
  // Seed 16, mission 3 of tests/bench/random_areas.py: a 6-vertex outline, one hole, two zones. In cells around the
  // zones its legs stopped a turning radius before each grown zone and a headland pass imaged the strips' corners
  // (19 legs, 3752.7 s). Now the area is one sweep whose 4 lines pass beside both zones (zone_free_lines): no split
  // line, no pass, 1982.99 s (its bounding rectangle's plan, the zones ignored: 1735.3 s).
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/tests/cli/data/random-area-oblique-zones.json";
  const std::string dir = output_dir("random-area-oblique");
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--time-limit", "10", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 4);
  CHECK(summary["actions"]["survey"] == 4);
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(1982.99).epsilon(1e-3));
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["final_problem"]["valid"] == true);
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["uncovered_m2"].get<double>() < 1e-6);
  CHECK(certificate["no_go"]["zones"] == 2);
  CHECK(certificate["no_go"]["clear"] == true);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CHECK(v.exit_code == 0);
}

TEST_CASE("plan of a random area with an acute corner and a zone: one sweep beside the zone, covered at once") {
  // Seed 16, mission 26 of tests/bench/random_areas.py: in cells, the full model's packed bands left 2.28 m^2 at the
  // outline's vertex (-143.77, -159.16) and a re-plan with one more leg per such cell covered it (7 -> 9 legs,
  // 1859.3 s). Now one sweep of 4 lines beside the zone covers it in the first plan: 1391.95 s.
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/tests/cli/data/random-area-acute-corner.json";
  const std::string dir = output_dir("random-area-corner");
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--time-limit", "10", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 4);
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(1391.95).epsilon(1e-3));
  const auto certificate = read_json(dir + "/certificate.json");
  REQUIRE(certificate["task_plans"].size() == 1);  // the first plan's realisation covers
  CHECK(certificate["final_problem"]["valid"] == true);
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["uncovered_m2"].get<double>() < 1e-6);
  CHECK(certificate["no_go"]["clear"] == true);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CHECK(v.exit_code == 0);
}

TEST_CASE("plan of a random area with 4 holes and a no-go zone (tests/bench/random_areas.py): every leg, covered") {
  // Seed 16, mission 8: a 10-vertex star-shaped outline, 4 holes, one zone. Before every leg was asked for, the plan
  // skipped legs (the width sum of 14 cells was met by the narrow cells' legs), and packing moved a leg into the zone;
  // now the area is one sweep whose legs run over the holes and pass beside the zone: 3 legs (1189.59 s; before
  // the lines beside the zones 4 legs, 1417.69 s; its bounding rectangle's plan, the holes and zone ignored,
  // 1391.16 s).
  const std::string mission = std::string(AUVPLAN_SOURCE_DIR) + "/tests/cli/data/random-area-holes-zone.json";
  const std::string dir = output_dir("random-area");
  const auto r = run_auvplan({"plan", mission, "-o", dir, "--time-limit", "10", "--model-check", "0", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 3);  // every leg of the generated layout
  CHECK(summary["actions"]["survey"] == 3);
  CHECK(summary["optimality"]["kind"] == "proven");
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(1189.59).epsilon(1e-3));
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["final_problem"]["valid"] == true);
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["uncovered_m2"].get<double>() < 1e-6);
  CHECK(certificate["no_go"]["zones"] == 1);
  CHECK(certificate["no_go"]["clear"] == true);
  const auto v = run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"});
  CHECK(v.exit_code == 0);
}

TEST_CASE("plan of a channel narrower than one sonar swath: one leg down it, certified and covered") {
  // The 600 x 350 m example cut to a 600 x 20 m channel (swath 100 m): the reader used to reject any area not wider
  // than a swath, though one leg covers it (eq. 4-1: 50 m per side less the 3-sigma).
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/coverage-600x350.json");
  nlohmann::json mission = nlohmann::json::parse(in);
  mission["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 20}, {0, 20}};
  const std::string file = auvplan::cli_test::temporary_file("channel-600x20.json", mission.dump());
  const std::string dir = output_dir("channel");
  const auto r = run_auvplan({"plan", file, "-o", dir, "--time-limit", "10", "--model-check", "5", "--json"});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == true);
  CHECK(summary["legs"] == 1);
  CHECK(summary["model_check"]["verdict"] == "holds");
  CHECK(summary["error_model_check"]["holds"] == true);
  // The leg's length and run-in / run-out at 1.2 m/s, and the transit from the start (-30, -30).
  CHECK(summary["operation_time_s"].get<double>() == doctest::Approx(554.84).epsilon(1e-3));
  const auto certificate = read_json(dir + "/certificate.json");
  CHECK(certificate["coverage"]["covered"] == true);
  CHECK(certificate["coverage"]["uncovered_m2"].get<double>() < 1e-6);
  CHECK(run_auvplan({"validate", dir + "/domain.pddl", dir + "/problem.pddl", dir + "/plan.pddl"}).exit_code == 0);
  std::filesystem::remove_all(dir);
}
