// The certificate checks its model (planner/cli/model_check.cpp, issue 14): the certified plan flown in the
// mission's simulated vehicle against the 3-sigma and the time it was planned with; and `plan` not certifying a plan
// whose model does not hold. Margins, not exact counts: the GCC release and the clang ASan builds differ slightly.
#include "planner/cli/model_check.hpp"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "generator/gps_path.hpp"
#include "generator/mission.hpp"
#include "planner/system/full_model.hpp"
#include "planner/system/planning_system.hpp"
#include "tests/cli/run_program.hpp"

namespace auvplan::cli {
namespace {

// The thesis's 12.5 m example (docs/examples/thesis-12.5m-gps.json, 310 x 356 m, 4 legs, 1.2 m/s) with the
// calibrated sensor grade named. growth < 0: the grade's growth is propagated; otherwise it is overridden with it.
nlohmann::json graded_mission(double growth) {
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["vehicle"]["navigation_grade"] = "mems_ahrs_dvl";
  j["start"]["uncertainty_m"] = 4.5;
  if (growth < 0.0) {
    j.erase("navigation");
  } else {
    j["navigation"] = {{"growth_straight_per_m", growth}, {"growth_turning_per_m", growth}};
  }
  return j;
}

struct Planned {
  generator::Mission mission;
  generator::Path path;
  double time_s = 0.0;
};

Planned planned(const nlohmann::json& j) {
  Planned p{generator::parse_mission(j.dump(), "graded.json"), {}, 0.0};
  system::SystemOptions options;
  options.time_limit_s = 5.0;
  const system::SystemResult r = system::plan_mission(p.mission, options);
  REQUIRE(r.status == system::SystemResult::Status::Planned);
  p.path = r.final->path;
  p.time_s = system::operation_time_s(*r.final).value_or(0.0);
  return p;
}

sim::MonteCarloConfig two_threads() {
  return sim::MonteCarloConfig{0, 1, 2, false};
}

}  // namespace

TEST_CASE("model check fails where the mission overrides its grade's growth with a number far below it") {
  // mems_ahrs_dvl's propagated growth is of the order of 0.05 per m over the survey (docs/simulation.md); 0.002
  // credits a 3-sigma a twentieth of the truth.
  const Planned p = planned(graded_mission(0.002));
  const ModelCheck c = check_model(p.mission, p.path, p.time_s, 6, two_threads());
  CAPTURE(model_check_text(c));
  CHECK(c.verdict == ModelCheck::Verdict::DoesNotHold);
  CHECK(c.runs_completed == 6);
  CHECK(c.legs >= 6 * 4);
  CHECK(c.legs_within_percent() < 60.0);  // 3.8 % measured on 20 runs
  REQUIRE_FALSE(c.reasons.empty());
  CHECK(c.reasons.front().find("within the planned 3-sigma") != std::string::npos);
  const nlohmann::json j = model_check_json(c);
  CHECK(j["verdict"] == "does not hold");
  CHECK(j["legs_within_3sigma"] == c.legs_within);
}

TEST_CASE("model check holds on a mission whose numbers are propagated from its grade; flown time within 2 %") {
  const Planned p = planned(graded_mission(-1.0));
  const ModelCheck c = check_model(p.mission, p.path, p.time_s, 6, two_threads());
  CAPTURE(model_check_text(c));
  CHECK(c.verdict == ModelCheck::Verdict::Holds);
  CHECK(c.legs_within_percent() >= 99.0);  // 100 % measured on 20 runs
  CHECK(c.planned_time_s == doctest::Approx(p.time_s));
  CHECK(std::abs(c.time_error_percent()) < 1.5);  // +0.35 % measured: the plan's time is the flown time
  CHECK(c.coverage_mean > 0.99);
  CHECK(c.coverage_min <= c.coverage_mean);
  CHECK(c.reasons.empty());
}

TEST_CASE("an old growth-only mission is flown by a vehicle matched to its numbers: the model holds") {
  // docs/examples/thesis-12.5m-gps.json gives only growth numbers (0.0177 / 0.025 per m, the thesis's): the
  // simulated vehicle is the calibrated grade scaled to meet them at the no-fix lawnmower's length.
  std::ifstream in(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/thesis-12.5m-gps.json");
  const Planned p = planned(nlohmann::json::parse(in));
  REQUIRE(p.mission.navigation.source == generator::NavigationSource::GrowthOnly);
  CHECK(p.mission.navigation.simulated_noise_scale < 0.5);  // the thesis's drift is a fraction of the calibrated
  const ModelCheck c = check_model(p.mission, p.path, p.time_s, 6, two_threads());
  CAPTURE(model_check_text(c));
  CHECK(c.verdict == ModelCheck::Verdict::Holds);
  CHECK(c.legs_within_percent() >= 99.0);
  CHECK(std::abs(c.time_error_percent()) < 2.0);
}

TEST_CASE("a deep GPS transit at a steep pitch (untuned mission 56's vehicle): the flown time is the planned") {
  // mems_ahrs_no_dvl at 2.09 / 2.15 m/s, 41.2 m deep, 28.9 degrees, 7.7 m turns: every turn between two legs is a
  // GPS transit with a helix up to the surface, a hold, the rest of the turn at the surface and a descent. The
  // vehicle lags the climb at the pitch limit by its pitch response; before the tracker kept to the turn's circle
  // while it surfaced and held there, such a mission flew +5.5 % (the untuned benchmark, seed 14).
  const nlohmann::json j = {{"name", "steep_gps"},
                            {"coordinates", "local_m"},
                            {"area", {{"polygon", {{0, 0}, {200, 0}, {200, 360}, {0, 360}}}, {"depth_m", 41.2}}},
                            {"start", {{"position", {0, -40}}, {"heading_deg", 90}, {"uncertainty_m", 3.35}}},
                            {"vehicle",
                             {{"navigation_grade", "mems_ahrs_no_dvl"},
                              {"survey_speed_mps", 2.09},
                              {"transit_speed_mps", 2.15},
                              {"max_speed_mps", 2.5},
                              {"min_turn_radius_m", 7.7},
                              {"max_pitch_deg", 28.9}}},
                            {"sonar", {{"range_per_side_m", 73.4}}},
                            {"gps", {{"allowed", true}, {"surface_distance_m", 14.5}, {"surface_time_s", 7.7}}}};
  const generator::Mission m = generator::parse_mission(j.dump(), "steep_gps.json");
  // Five legs 28 m apart, alternately north and south, joined by GPS transits as the generator plans them.
  generator::Path path;
  double planned_transits_s = 0.0;
  const double leg_m = 360.0, spacing_m = 28.0, z = m.depth_m;
  for (int k = 0; k < 5; ++k) {
    const bool north = k % 2 == 0;
    const double x = k * spacing_m, y0 = north ? 0.0 : leg_m, y1 = north ? leg_m : 0.0;
    const generator::Pose2 start{x, y0, north ? M_PI / 2 : -M_PI / 2};
    if (k > 0) {
      const generator::GpsTransit g = generator::plan_gps_transit(path.segments.back().end, start, m);
      planned_transits_s += g.time_s;
      CHECK(g.helix());
      for (const auto& seg : generator::gps_segments(g, m, "(transit_gps)")) path.segments.push_back(seg);
    }
    generator::PathSegment leg;
    leg.kind = generator::PathSegment::Kind::Straight;
    leg.activity = generator::Activity::Survey;
    leg.start = start;
    leg.end = {x, y1, start.heading_rad};
    leg.start_depth_m = leg.end_depth_m = z;
    leg.length_m = leg_m;
    leg.speed_mps = m.vehicle.survey_speed_mps;
    leg.duration_s = leg_m / leg.speed_mps;
    leg.action = "(survey)";
    path.segments.push_back(leg);
  }
  // The segments carry the transits' planned times (their holds included).
  CHECK(path.duration_s() == doctest::Approx(5 * leg_m / m.vehicle.survey_speed_mps + planned_transits_s));
  const ModelCheck c = check_model(m, path, path.duration_s(), 6, two_threads());
  CAPTURE(model_check_text(c));
  REQUIRE(c.runs_completed == 6);
  MESSAGE("planned " << c.planned_time_s << " s, flown " << c.flown_time_mean_s << " s");
  CHECK(std::abs(c.time_error_percent()) < 2.0);
}

TEST_CASE(
    "model check names what it does not test: the contact revisits, which the simulated vehicle fuses nothing from") {
  Planned p = planned(graded_mission(-1.0));
  const ModelCheck plain = check_model(p.mission, p.path, p.time_s, 1, two_threads());
  CHECK(plain.untested.empty());
  CHECK(model_check_text(plain).find("not tested") == std::string::npos);
  // The way in marked as a revisit, as the Path Planner marks transit_revisit's segments.
  const auto way_in = std::find_if(p.path.segments.begin(), p.path.segments.end(), [](const generator::PathSegment& s) {
    return s.activity != generator::Activity::Survey;
  });
  REQUIRE(way_in != p.path.segments.end());
  way_in->activity = generator::Activity::Revisit;
  way_in->action = "(transit_revisit start wp0 r0)";
  const ModelCheck c = check_model(p.mission, p.path, p.time_s, 1, two_threads());
  REQUIRE(c.untested.size() == 1);
  CHECK(c.untested.front().find("1 contact revisit (SLAM)") == 0);
  CHECK(model_check_json(c)["untested"].size() == 1);
  CHECK(model_check_text(c).find("; not tested: 1 contact revisit") != std::string::npos);
}

TEST_CASE("model check: the flown operation time off the planned is a reason of its own; 0 runs skip it") {
  const Planned p = planned(graded_mission(-1.0));
  // The same runs against a planned time 5 % short of the plan's: the time no longer holds, the legs still do.
  const ModelCheck c = check_model(p.mission, p.path, 0.95 * p.time_s, 3, two_threads());
  CHECK(c.verdict == ModelCheck::Verdict::DoesNotHold);
  REQUIRE(c.reasons.size() == 1);
  CHECK(c.reasons.front().find("flown operation time") != std::string::npos);
  CHECK(c.time_error_percent() > 3.0);
  const ModelCheck skipped = check_model(p.mission, p.path, p.time_s, 0, two_threads());
  CHECK(skipped.verdict == ModelCheck::Verdict::Skipped);
  CHECK(skipped.runs_completed == 0);
}

TEST_CASE("model check stopped by a limit claims nothing") {
  const Planned p = planned(graded_mission(0.002));
  sim::MonteCarloConfig config = two_threads();
  config.deadline = std::chrono::steady_clock::now();  // already past: no run starts
  const ModelCheck c = check_model(p.mission, p.path, p.time_s, 6, config);
  CHECK(c.verdict == ModelCheck::Verdict::Stopped);
  CHECK(c.stopped_by == "timeout");
  REQUIRE_FALSE(c.reasons.empty());
  CHECK(c.reasons.front().find("claims nothing") != std::string::npos);
  CHECK_FALSE(model_check_json(c).contains("legs_within_percent"));
}

TEST_CASE("plan: a plan whose model check fails is not certified, with the reason on stderr and in the certificate") {
  const auto dir = (std::filesystem::temp_directory_path() / "auvplan-model-check-test").string();
  std::filesystem::create_directories(dir);
  const std::string mission = dir + "/override.json";
  std::ofstream(mission) << graded_mission(0.002).dump();
  const auto r = cli_test::run_auvplan(
      {"plan", mission, "-o", dir + "/out", "--model-check", "6", "--time-limit", "60", "--json"});  // ASan is slow
  CAPTURE(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("not certified for coverage") != std::string::npos);
  CHECK(r.err.find("within the planned 3-sigma") != std::string::npos);
  const auto summary = nlohmann::json::parse(r.out);
  CHECK(summary["certified"] == false);
  CHECK(summary["model_check"]["verdict"] == "does not hold");
  std::ifstream in(dir + "/out/certificate.json");
  const auto certificate = nlohmann::json::parse(in);
  CHECK(certificate["verdict"] == "not certified");
  CHECK(certificate["final_problem"]["valid"] == true);  // the validator's verdict stands; the coverage claim not
  CHECK(certificate["model_check"]["runs_completed"] == 6);
  REQUIRE(certificate["not_certified_because"].size() >= 1);
  std::ifstream svg(dir + "/out/report.svg");
  std::stringstream report;
  report << svg.rdbuf();
  CHECK(report.str().find("model check: does not hold") != std::string::npos);
  CHECK(report.str().find("legs within the planned 3-sigma") != std::string::npos);
  // --model-check 0 skips it: the certificate stands on the validator and the geometry alone, as before.
  const auto skipped = cli_test::run_auvplan({"plan", mission, "-o", dir + "/out", "--model-check", "0", "--json"});
  CHECK(skipped.exit_code == 0);
  CHECK(nlohmann::json::parse(skipped.out)["model_check"]["verdict"] == "skipped");
  std::filesystem::remove_all(dir);
}

}  // namespace auvplan::cli
