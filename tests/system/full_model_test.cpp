// The final layout of a plan (full_model.hpp): where the legs go across the rectangle.
#include "planner/system/full_model.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"
#include "model/error.hpp"
#include "planner/system/coverage_check.hpp"

using namespace auvplan;
using namespace auvplan::system;

namespace {

// The 600 x 350 m example with a 62 m range per side (4 legs of 600 m cover it when each is credited with the
// uncertainty it ends with: 4 x 124 - (38.56 + 3 x 33.75) = 356.2 m), growth 0.05 per m: a transit to the first
// leg and a GPS fix before each of the others.
generator::Mission four_leg_mission() {
  generator::Mission m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/coverage-600x350.json");
  m.sonar_range_per_side_m = 62.0;
  return m;
}

struct FourLegs {
  generator::Mission m = four_leg_mission();
  generator::GeneratedProblem g = generator::generate_problem(m);
  MissionPlan plan;
  FourLegs() {
    plan.leg_across = {43.75, 131.25, 218.75, 306.25};
    plan.visits = {{MoveKind::Transit, "", 0, true, true},
                   {MoveKind::Gps, "", 1, false, true},
                   {MoveKind::Gps, "", 2, true, true},
                   {MoveKind::Gps, "", 3, false, true}};
  }
};

}  // namespace

TEST_CASE("spread packing: edges and lanes share the swath beyond the area by the plan's 3-sigma need there") {
  const FourLegs f;
  const Realisation r = realise(f.m, f.g.layout, MissionAreas(f.m), f.plan);
  REQUIRE(r.converged);
  REQUIRE(r.legs.size() == 4);
  REQUIRE(operation_time_s(r).has_value());
  const double range = 62.0, l = 600.0, g = 0.05, width = 350.0, leg_growth = g * l;
  // Margins: swath beyond the first edge, overlaps of neighbouring swaths, swath beyond the last edge.
  std::vector<double> margin{range - r.legs[0].across_m};
  for (std::size_t i = 0; i + 1 < r.legs.size(); ++i)
    margin.push_back(2.0 * range - (r.legs[i + 1].across_m - r.legs[i].across_m));
  margin.push_back(r.legs[3].across_m + range - width);
  double sum = 0.0;
  for (double x : margin) sum += x;
  CHECK(sum == doctest::Approx(4 * 2.0 * range - width).epsilon(1e-9));  // 146 m in all

  // The plan's model at each end of the rectangle: u at the leg's start, + growth over run-in (u) and the leg.
  std::vector<double> u, at0, atl;
  for (const RealisedLeg& leg : r.legs) {
    const bool forward = f.plan.visits[static_cast<std::size_t>(leg.visit)].forward;
    const double near = leg.uncertainty_m * (1.0 + g), far = leg.uncertainty_m + g * (l + leg.uncertainty_m);
    u.push_back(leg.uncertainty_m);
    at0.push_back(forward ? near : far);
    atl.push_back(forward ? far : near);
  }
  // Eq. 4-1's minimum with the credit at the leg's end: half the credited uncertainty u + leg growth per neighbour.
  std::vector<double> minimum{(u[0] + leg_growth) / 2.0}, need{std::max(at0[0], atl[0])};
  for (std::size_t i = 1; i < 4; ++i) {
    minimum.push_back((u[i - 1] + u[i]) / 2.0 + leg_growth);
    need.push_back(std::max(at0[i - 1] + at0[i], atl[i - 1] + atl[i]));
  }
  minimum.push_back((u[3] + leg_growth) / 2.0);
  need.push_back(std::max(at0[3], atl[3]));
  // Every place keeps eq. 4-1's minimum (the bands still cover: the geometric check agrees), and the rest is shared
  // in proportion to need - minimum.
  const double ratio = (margin[0] - minimum[0]) / (need[0] - minimum[0]);
  CHECK(ratio > 0.1);
  for (std::size_t i = 0; i < margin.size(); ++i) {
    CHECK(margin[i] >= minimum[i]);
    CHECK((margin[i] - minimum[i]) / (need[i] - minimum[i]) == doctest::Approx(ratio).epsilon(2e-3));  // rounding units
  }
  CHECK(check_coverage(f.m.area, r).covered);
  // The numbers (regression values of the rule above): the first leg starts with 8.59 m (the start's 4.5 m + the
  // transit), the others with 3.75 m after their fixes; each ends 30 m higher.
  CHECK(u[0] == doctest::Approx(8.59).epsilon(1e-9));
  CHECK(u[3] == doctest::Approx(3.75).epsilon(1e-9));
  CHECK(margin[0] == doctest::Approx(21.64).epsilon(1e-3));
  CHECK(margin[1] == doctest::Approx(36.98).epsilon(1e-3));
  CHECK(margin[2] == doctest::Approx(34.24).epsilon(1e-3));
  CHECK(margin[3] == doctest::Approx(34.24).epsilon(1e-3));
  CHECK(margin[4] == doctest::Approx(18.90).epsilon(1e-3));
}

TEST_CASE("a last hand-over move may end at a leg already flown when the deadlock fix is off (random missions)") {
  // Found by tests/bench/random_missions.py: with the original domain (generator.deadlock_free false) and data to
  // hand over, the Task Planner ends with (transit_gps wp21 wp9), back to a flown leg's end; realise rejected it as
  // "names a bad or repeated leg" and `plan` exited 2 on a mission `generate` had accepted.
  FourLegs f;
  f.m.parameters.domain = model::SurveyDomainVariant::Original;
  f.m.data_per_leg_bytes = 1.0;
  f.g = generator::generate_problem(f.m);
  const Realisation without = realise(f.m, f.g.layout, MissionAreas(f.m), f.plan);
  MissionPlan plan = f.plan;
  plan.visits.push_back({MoveKind::Gps, "", 1, false, false});  // back to leg 1's entry, no survey
  const Realisation r = realise(f.m, f.g.layout, MissionAreas(f.m), plan);
  REQUIRE(r.validation.has_value());
  CHECK(r.validation->valid);
  REQUIRE(r.steps.size() == 9);
  CHECK(r.steps[8].action == "transit_gps");
  CHECK(r.steps[8].arguments[0] == r.steps[7].arguments[1]);
  CHECK(r.steps[8].arguments[1] == r.steps[2].arguments[1]);  // leg 1's entry (the survey's first waypoint)
  CHECK(r.steps[3].arguments[0] == r.steps[8].arguments[1]);
  REQUIRE(r.legs.size() == 4);
  CHECK(r.credited_width_m == doctest::Approx(without.credited_width_m));
  CHECK(r.end_data_bytes == 0.0);
  for (std::size_t i = 0; i < 4; ++i) CHECK(r.legs[i].across_m == doctest::Approx(without.legs[i].across_m));
  // Any other repetition is still an error.
  plan.visits.back().surveyed = true;
  CHECK_THROWS_AS(realise(f.m, f.g.layout, MissionAreas(f.m), plan), model::InputError);
}

TEST_CASE("cells (issue 16): the L's no-fix lawnmower realised cell by cell, bands packed to touch, valid, covered") {
  const generator::Mission m =
      generator::load_mission(std::string(AUVPLAN_SOURCE_DIR) + "/docs/examples/harbour-l-806x890.json");
  const generator::GeneratedProblem g = generator::generate_problem(m);
  REQUIRE(g.layout.cells.size() == 1);
  REQUIRE(g.layout.legs.size() == 6);
  // The lawnmower in the layout's names: leg k entered at its a end when k is even (cell_survey_planner.cpp).
  std::vector<verify::PlanStep> steps;
  std::string at = "start";
  for (std::size_t k = 0; k < g.layout.legs.size(); ++k) {
    const generator::Leg& leg = g.layout.legs[k];
    const std::string entry = k % 2 == 0 ? leg.a : leg.b, exit = k % 2 == 0 ? leg.b : leg.a;
    verify::PlanStep move, survey;
    move.action = "transit";
    move.arguments = {at, entry};
    survey.action = "survey";
    survey.arguments = {entry, exit};
    steps.push_back(move);
    steps.push_back(survey);
    at = exit;
  }
  const MissionPlan plan = to_mission_plan(steps, g.layout);
  REQUIRE(plan.layout_leg == std::vector<int>{0, 1, 2, 3, 4, 5});
  const Realisation r = realise_cells(m, g.layout, MissionAreas(m), plan);
  CHECK(r.converged);
  REQUIRE(r.validation.has_value());
  CHECK(r.validation->valid);
  // Equidistant at 134.33 m the bands 145.9 ... 128.5 m left gaps (docs/mission-format.md); packed, neighbours'
  // bands overlap by the same margin, and the outer bands reach past the cell's edges (x = 0, x = 806) by it.
  REQUIRE(r.legs.size() == 6);
  const generator::LayoutCell& cell = g.layout.cells[0];
  const double ax = -std::sin(cell.heading_rad), ay = std::cos(cell.heading_rad);  // the cell's across axis
  double t_lo = 1e300, t_hi = -1e300;
  for (const auto& p : cell.outline) {
    t_lo = std::min(t_lo, p.x_m * ax + p.y_m * ay);
    t_hi = std::max(t_hi, p.x_m * ax + p.y_m * ay);
  }
  CHECK(t_hi - t_lo == doctest::Approx(806.0));
  std::vector<RealisedLeg> legs = r.legs;
  std::sort(legs.begin(), legs.end(), [](const auto& x, const auto& y) { return x.across_m < y.across_m; });
  const double margin = legs[0].band_m / 2.0 - (legs[0].across_m - t_lo);
  CHECK(margin > 0.0);
  for (std::size_t k = 0; k + 1 < legs.size(); ++k) {
    const double overlap = (legs[k].band_m + legs[k + 1].band_m) / 2.0 - (legs[k + 1].across_m - legs[k].across_m);
    CHECK(overlap == doctest::Approx(margin).epsilon(1e-2));
  }
  CHECK(legs[5].across_m + legs[5].band_m / 2.0 - t_hi == doctest::Approx(margin).epsilon(1e-2));
  const CoverageCheck c = check_coverage(m, r);
  CHECK(c.covered);
  CHECK(c.area_m2 == doctest::Approx(538005.0));
  // The waypoints moved across only: every leg keeps its length (3 x 890 m, 3 x 445 m).
  for (const generator::Leg& leg : r.layout.legs) {
    const auto a = r.layout.find_waypoint(leg.a)->position, b = r.layout.find_waypoint(leg.b)->position;
    CHECK(std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) == doctest::Approx(leg.length_m));
  }
  // The path flies what the final problem counts, up to rounding.
  CHECK(r.path.duration_s() == doctest::Approx(*operation_time_s(r)).epsilon(0.01));
}
