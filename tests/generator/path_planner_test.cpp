#include "generator/path_planner.hpp"

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "model/error.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

std::vector<PlanStep> lawnmower_plan(int legs) {
  std::vector<PlanStep> plan;
  std::string at = "start";
  for (int i = 0; i < legs; ++i) {
    const std::string a = "wp" + std::to_string(2 * i), b = "wp" + std::to_string(2 * i + 1);
    const std::string entry = i % 2 == 0 ? a : b, exit = i % 2 == 0 ? b : a;
    plan.push_back({"transit", {at, entry}});
    plan.push_back({"survey", {entry, exit}});
    at = exit;
  }
  return plan;
}

void check_continuous(const Path& path) {
  for (std::size_t i = 1; i < path.segments.size(); ++i) {
    const PathSegment& a = path.segments[i - 1];
    const PathSegment& b = path.segments[i];
    CHECK(b.start.x_m == doctest::Approx(a.end.x_m).scale(1));
    CHECK(b.start.y_m == doctest::Approx(a.end.y_m).scale(1));
    CHECK(std::abs(std::remainder(b.start.heading_rad - a.end.heading_rad, 2 * std::numbers::pi)) < 1e-6);
    CHECK(b.start_depth_m == doctest::Approx(a.end_depth_m).scale(1));
  }
}

TEST_CASE("plan steps are parsed from action strings and IPC plan lines") {
  const PlanStep s = parse_plan_step("0.000: (TRANSIT_REVISIT wp1 wp3 r0)  [12.5]");
  CHECK(s.schema == "transit_revisit");
  CHECK(s.arguments == std::vector<std::string>{"wp1", "wp3", "r0"});
  CHECK(parse_plan_text("; cost 12\n(survey wp0 wp1)\n\n(transit wp1 wp3)\n").size() == 2);
  CHECK_THROWS_AS(parse_plan_step("(fly wp0 wp1)"), model::InputError);
  CHECK_THROWS_AS(parse_plan_step("(survey wp0)"), model::InputError);
}

TEST_CASE("the lawnmower plan of the box: straight compensated legs, Dubins turns, continuous") {
  const Mission m = parse_mission(testing::box_mission().dump());
  const GeneratedProblem g = generate_problem(m);
  const PlannedPath p = plan_path(lawnmower_plan(5), g, m);
  check_continuous(p.path);
  // Predicted uncertainty before each survey (unrounded): 2, 2 + 14 + 2.857, ...
  CHECK(p.uncertainty_before[1] == doctest::Approx(2.0));
  CHECK(p.uncertainty_before[3] == doctest::Approx(2.0 + 14.0 + 0.04 * (std::numbers::pi * 10 + 40)));
  int legs = 0;
  for (const PathSegment& s : p.path.segments) {
    if (!s.sonar_on()) continue;
    ++legs;
    CHECK(std::abs(std::cos(s.start.heading_rad)) < 1e-9);  // north or south
    CHECK(s.speed_mps == 1.0);
  }
  CHECK(legs == 5);
  // Leg 0 extended by u = 2 m at both ends.
  const PathSegment* first = nullptr;
  for (const PathSegment& s : p.path.segments) {
    if (s.sonar_on() && first == nullptr) first = &s;
  }
  REQUIRE(first != nullptr);
  CHECK(first->length_m == doctest::Approx(354.0));
  CHECK(first->start.y_m == doctest::Approx(-2.0));
  // Re-spacing: strips proportional to 112 - u_i over 300 m, u_i the uncertainty at leg i's end (the domain's
  // credit); leg 0's strip is 96 * 300 / 311.43.
  const double predicted = 560.0 - (16.0 + 32.857 + 49.714 + 66.571 + 83.428);
  CHECK(p.predicted_width_m == doctest::Approx(predicted).epsilon(1e-3));
  CHECK(first->start.x_m == doctest::Approx(96.0 * 300.0 / predicted / 2.0).epsilon(1e-3));
  // Time: the legs take (l + 2u) / v as the survey action says.
  double survey_time = 0.0;
  for (const PathSegment& s : p.path.segments) survey_time += s.sonar_on() ? s.duration_s : 0.0;
  double expected = 0.0;
  for (std::size_t i = 1; i < 10; i += 2) expected += 350.0 + 2.0 * p.uncertainty_before[i];
  CHECK(survey_time == doctest::Approx(expected));
  // Samples every 5 m, ending at the path's end at its duration.
  const auto samples = p.path.sample(5.0);
  CHECK(samples.back().time_s == doctest::Approx(p.path.duration_s()));
  CHECK(samples.size() > static_cast<std::size_t>(p.path.length_m() / 5.0));
}

TEST_CASE("GPS, revisit and communication steps become their 3-D and loitering paths") {
  nlohmann::json j = testing::box_mission();
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"fix_uncertainty_m", 1}};
  j["contacts"] = {{{"position", {150, -60}}, {"uncertainty_m", 3}, {"heading_deg", 90}}};
  j["communication_areas"] = {
      {{"name", "c0"}, {"polygon", {{350, 100}, {450, 100}, {450, 160}, {350, 160}}}, {"bit_rate_bytes_per_s", 1}}};
  j["data"] = {{"per_leg_bytes", 100}};
  j["generator"]["nearest_connections"] = 10;
  const Mission m = parse_mission(j.dump());
  const GeneratedProblem g = generate_problem(m);
  const std::vector<PlanStep> plan{{"transit", {"start", "wp0"}},      {"survey", {"wp0", "wp1"}},
                                   {"transit_gps", {"wp1", "wp3"}},   {"survey", {"wp3", "wp2"}},
                                   {"transit_revisit", {"wp2", "wp4", "r0"}}, {"survey", {"wp4", "wp5"}},
                                   {"transit_comm", {"wp5", "wp7", "c0"}}};
  const PlannedPath p = plan_path(plan, g, m, {true, false});
  check_continuous(p.path);
  bool surfaced = false, revisit = false;
  double loiter = 0.0;
  for (const PathSegment& s : p.path.segments) {
    surfaced = surfaced || (s.activity == Activity::GpsFix && s.end_depth_m == 0.0);
    revisit = revisit || (s.activity == Activity::Revisit && s.kind == PathSegment::Kind::Straight);
    if (s.activity == Activity::Communicate) loiter += s.duration_s;
  }
  CHECK(surfaced);
  CHECK(revisit);
  // Two legs of 100 bytes since the GPS fix reset the data, at 1 byte/s: >= 200 s of circling, whole turns of 31.4 s.
  CHECK(loiter >= 200.0);
  CHECK(loiter < 200.0 + 2 * std::numbers::pi * 10.0 / 2.0);
  for (const Move& move : g.layout.gps_transits) {
    if (move.from == "wp1" && move.to == "wp3") CHECK(p.uncertainty_before[3] == doctest::Approx(move.uncertainty_m));
  }
  CHECK_THROWS_AS(plan_path({{"survey", {"wp0", "wp3"}}}, g, m), model::InputError);
  CHECK_THROWS_AS(plan_path({{"transit", {"wp1", "wp3"}}}, g, m), model::InputError);  // not at wp1
}

}  // namespace
}  // namespace auvplan::generator
