#include "generator/lane_problem.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "generator/gps_path.hpp"
#include "generator/path_planner.hpp"
#include "model/error.hpp"
#include "model/pddl_writer.hpp"
#include "model/survey_domain.hpp"

namespace auvplan::generator {
namespace {

Mission coverage_example() {
  return load_mission(AUVPLAN_SOURCE_DIR "/docs/examples/coverage-600x350.json");
}

double value(const model::Number& n) {
  return n.value();
}

TEST_CASE("lane problem of the 600 x 350 m example: the spare swath shared by the edges and lanes at both ends") {
  const Mission m = coverage_example();
  for (const auto split : {LaneLayoutOptions::Split::Parallel, LaneLayoutOptions::Split::Joined}) {
    for (int extra = 0; extra <= 2; ++extra) {
      CAPTURE(extra);
      const GeneratedProblem g = generate_lane_problem(m, {split, extra});
      const int legs = 4 + extra;  // floor(350 / 100) + 1 + extra
      REQUIRE(g.data.legs.size() == static_cast<std::size_t>(legs));
      CHECK(g.options.lanes);
      const double spare = legs * 100.0 - 350.0;
      // At each end: the near edge (leg 0's overlap), the lanes (legs 1..n-1's) and the far edge add up to the spare
      // swath, rounded down by at most 0.01 m each.
      for (const bool at_start_of_leg0 : {true, false}) {
        double sum = 0.0;
        for (int i = 0; i < legs; ++i) {
          const auto& lane = g.data.legs[static_cast<std::size_t>(i)].lane;
          const bool leg_starts_there = (i % 2 == 0) == at_start_of_leg0;  // boustrophedon
          sum += value(leg_starts_there ? lane.overlap_start : lane.overlap_end);
        }
        const bool last_starts_there = ((legs - 1) % 2 == 0) == at_start_of_leg0;
        sum += value(last_starts_there ? g.data.lane_far_edge.start : g.data.lane_far_edge.end);
        CHECK(sum <= spare + 1e-9);
        CHECK(sum >= spare - 0.01 * (legs + 1) - 1e-9);
      }
      for (const auto& leg : g.data.legs) {
        CHECK(value(leg.lane.overlap_mid) ==
              doctest::Approx(0.5 * (value(leg.lane.overlap_start) + value(leg.lane.overlap_end))).epsilon(1e-3));
        if (split == LaneLayoutOptions::Split::Parallel) {
          CHECK(value(leg.lane.overlap_start) == doctest::Approx(value(leg.lane.overlap_end)));
        }
        REQUIRE(leg.lane.fix_mid);
        CHECK(value(leg.lane.fix_mid_uncertainty_m) >= m.gps.fix_uncertainty_m);
        CHECK(value(leg.lane.fix_mid_time_s) > m.gps.surface_time_s);
      }
    }
  }
}

TEST_CASE("lane problem: boustrophedon order, and only moves from a leg's end to the next leg's start") {
  const Mission m = coverage_example();
  const GeneratedProblem g = generate_lane_problem(m, {LaneLayoutOptions::Split::Parallel, 1});
  std::set<std::pair<std::string, std::string>> expected{{"start", g.data.legs.front().a}};
  for (std::size_t i = 0; i + 1 < g.data.legs.size(); ++i) expected.insert({g.data.legs[i].b, g.data.legs[i + 1].a});
  std::set<std::pair<std::string, std::string>> transits, gps;
  for (const auto& t : g.data.transits) transits.insert({t.from, t.to});
  for (const auto& t : g.data.gps_transits) gps.insert({t.from, t.to});
  CHECK(transits == expected);
  CHECK(gps == expected);
  // Leg i flown from wp2i when i is even, from wp2i+1 when odd: each next leg starts where the last one left.
  CHECK(g.data.legs[0].a == "wp0");
  CHECK(g.data.legs[1].a == "wp3");
  CHECK(g.data.legs[2].a == "wp4");
  // The leg's growth is the straight growth over its length, rounded up.
  CHECK(value(g.data.uncertainty_survey) >= m.navigation.growth_straight_per_m * 600.0);
  CHECK(value(g.data.uncertainty_survey) <= m.navigation.growth_straight_per_m * 600.0 + 0.01);
}

TEST_CASE("lane problem: across a fix the root-sum-square chord k = (sqrt(c^2 + u^2) - u) / c, rounded up") {
  const Mission m = coverage_example();  // no horizon: the cap is a swath, 100 m
  const GeneratedProblem g = generate_lane_problem(m, {LaneLayoutOptions::Split::Parallel, 1});
  const double cap = value(g.data.max_uncertainty);
  CHECK(cap == doctest::Approx(100.0));
  const auto chord = [&](double u) { return (std::sqrt(cap * cap + u * u) - u) / cap; };
  for (const auto& t : g.data.gps_transits) {
    const double u = value(t.uncertainty_m), k = value(t.lane_slope);
    CHECK(k >= chord(u) - 1e-12);
    CHECK(k <= chord(u) + 0.01);
    // The chord bounds the root-sum-square over [0, cap] (convexity), tight at both ends.
    for (const double a : {0.0, 10.0, 37.5, 100.0}) CHECK(std::sqrt(a * a + u * u) <= k * a + u + 1e-9);
    CHECK(k < 1.0);  // tighter than the plain sum
  }
  for (const auto& leg : g.data.legs) {
    CHECK(value(leg.lane.fix_mid_slope) >= chord(value(leg.lane.fix_mid_uncertainty_m)) - 1e-12);
  }
}

TEST_CASE("lane problem: a mid-leg fix is flown as half, GPS loop back over the split, half") {
  const Mission m = coverage_example();
  const GeneratedProblem g = generate_lane_problem(m, {LaneLayoutOptions::Split::Parallel, 1});
  const auto& leg0 = g.data.legs[0];
  const std::vector<PlanStep> plan{{"transit_gps", {"start", leg0.a}}, {"survey_fix_mid", {leg0.a, leg0.b}}};
  const PlannedPath p = plan_path(plan, g, m);
  std::vector<const PathSegment*> survey;
  for (const PathSegment& s : p.path.segments) {
    if (s.action == "(survey_fix_mid wp0 wp1)" && s.activity == Activity::Survey) survey.push_back(&s);
  }
  REQUIRE(survey.size() == 2);
  const double u = p.uncertainty_before[1], g_leg = g.layout.uncertainty_survey_m,
               uf = value(leg0.lane.fix_mid_uncertainty_m);
  CHECK(survey[0]->length_m == doctest::Approx(u + 300.0));
  const double back = u + g_leg / 2.0 + uf;
  CHECK(survey[1]->length_m == doctest::Approx(back + 300.0 + uf + g_leg / 2.0));
  // The second half restarts on the line `back` metres before the middle.
  CHECK(std::hypot(survey[1]->start.x_m - survey[0]->end.x_m, survey[1]->start.y_m - survey[0]->end.y_m) ==
        doctest::Approx(back));
  CHECK(survey[1]->start.heading_rad == doctest::Approx(survey[0]->end.heading_rad));
  // Between them a GPS fix at the surface.
  bool surfaced = false;
  for (const PathSegment& s : p.path.segments) surfaced = surfaced || s.activity == Activity::GpsFix;
  CHECK(surfaced);
}

TEST_CASE("lane problem: what the lane model does not cover yet is refused, naming the field") {
  Mission m = coverage_example();
  m.parameters.decomposition = GeneratorParameters::Decomposition::Cells;
  CHECK_THROWS_WITH_AS(generate_lane_problem(m), doctest::Contains("/generator/decomposition"), model::InputError);
  m = coverage_example();
  CHECK_THROWS_WITH_AS(generate_lane_problem(m, {LaneLayoutOptions::Split::Joined, -1}),
                       doctest::Contains("/generator/lanes/extra_legs"), model::InputError);
}

TEST_CASE(
    "lane problem with contacts: a revisit of each cluster in every turn, a reset with its root-sum-square slope") {
  Mission m = coverage_example();
  m.contacts.push_back({"c0", {640.0, 175.0}, 1.0, std::numbers::pi / 2.0});  // beyond the legs' far ends
  m.contacts.push_back({"c1", {-40.0, 175.0}, 1.0, std::numbers::pi / 2.0});  // and beyond their near ends
  const GeneratedProblem g = generate_lane_problem(m);
  REQUIRE(g.layout.revisit_areas.size() == 2);  // 680 m apart: two clusters
  const std::size_t legs = g.data.legs.size();
  REQUIRE(legs == 4);
  // Into every leg (from the start, then from the previous leg's end) through each area: nothing else.
  REQUIRE(g.data.revisits.size() == 2 * legs);
  std::set<std::string> into;
  for (std::size_t k = 0; k < g.data.revisits.size(); ++k) {
    const auto& r = g.data.revisits[k];
    const std::size_t leg = k / 2;
    CHECK(r.to == g.data.legs[leg].a);
    CHECK(r.from == (leg == 0 ? std::string("start") : g.data.legs[leg - 1].b));
    CHECK(r.via == g.layout.revisit_areas[k % 2].name);
    // The fused fix (1 m) and the growth after the contact: above the fix, below a swath.
    CHECK(value(r.uncertainty_m) > 1.0);
    CHECK(value(r.uncertainty_m) < 100.0);
    CHECK(value(r.lane_slope) > 0.0);
    CHECK(value(r.lane_slope) <= 1.0);
    into.insert(r.to);
  }
  CHECK(into.size() == legs);
  const std::string pddl = model::write_problem(g.problem, model::survey_domain(g.options));
  CHECK(pddl.find("(= (lane_slope_revisit wp1 wp3 r") != std::string::npos);
}

TEST_CASE("lane problem with data and a communication area: a pass in every turn, and the way home to hand over") {
  Mission m = coverage_example();
  m.data_per_leg_bytes = 1000.0;
  CommArea area;
  area.name = "c0";
  area.polygon = {{650.0, 150.0}, {700.0, 150.0}, {700.0, 200.0}, {650.0, 200.0}};
  area.bit_rate_bytes_per_s = 100.0;
  m.comm_areas.push_back(area);
  const GeneratedProblem g = generate_lane_problem(m);
  const std::size_t legs = g.data.legs.size();
  REQUIRE(legs == 4);
  REQUIRE(g.layout.comm_centres.size() == 1);
  // Into every leg through the area, and from the last leg's end home through it.
  REQUIRE(g.data.comms.size() == legs + 1);
  for (std::size_t k = 0; k < legs; ++k) {
    CHECK(g.data.comms[k].to == g.data.legs[k].a);
    CHECK(g.data.comms[k].via == "c0");
  }
  CHECK(g.data.comms.back().from == g.data.legs.back().b);
  CHECK(g.data.comms.back().to == "start");
  // The GPS fixes: into every leg, and the way home.
  REQUIRE(g.data.gps_transits.size() == legs + 1);
  CHECK(g.data.gps_transits.back().from == g.data.legs.back().b);
  CHECK(g.data.gps_transits.back().to == "start");
  CHECK(g.data.require_data_handover);
  // Without data, no way home: nothing needs handing over after the last leg.
  m.data_per_leg_bytes = 0.0;
  const GeneratedProblem no_data = generate_lane_problem(m);
  CHECK(no_data.data.gps_transits.size() == legs);
  CHECK(no_data.data.comms.size() == legs);
}

}  // namespace
}  // namespace auvplan::generator
