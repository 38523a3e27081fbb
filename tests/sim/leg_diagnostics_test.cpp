// Where coverage is lost: the per-leg comparison with the plan's 3-sigma, the loss breakdown, and a noise-free
// lawnmower with minimum-radius turns that covers its area (legs imaged straight over their full length).
#include <doctest/doctest.h>

#include <cmath>

#include "sim/leg_diagnostics.hpp"
#include "sim/monte_carlo.hpp"
#include "tests/sim/test_paths.hpp"

namespace {

using namespace auvplan::sim;
using namespace auvplan::sim::testing;

// Samples every 5 m along a straight from (x0, y) to (x1, y), the estimate `est_dy` north of the truth.
void add_leg(Trajectory& t, std::size_t segment, double x0, double x1, double y, double est_dy) {
  const int n = static_cast<int>(std::abs(x1 - x0) / 5.0);
  for (int i = 0; i <= n; ++i) {
    TrajectorySample s;
    s.true_x_m = s.est_x_m = x0 + (x1 - x0) * i / n;
    s.true_y_m = y;
    s.est_y_m = y + est_dy;
    s.true_heading_rad = s.est_heading_rad = x1 > x0 ? 0.0 : M_PI;
    s.cov_yy_m2 = 1.0;
    s.segment = segment;
    s.sonar_on = true;
    t.samples.push_back(s);
  }
  TrajectorySample off = t.samples.back();
  off.segment = segment + 1;
  off.sonar_on = false;
  t.samples.push_back(off);
}

}  // namespace

TEST_CASE("the plan's 3-sigma model grows per metre straight and turning and resets at a GPS hold") {
  Path path;
  path.segments.push_back(straight(0, 0, 100, 0, 10, 10, 1.0));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 100, 10, 10, -M_PI / 2, M_PI, 10, 10, 1.0));
  path.segments.push_back(surface_hold(100, 20, 10));
  path.segments.push_back(straight(100, 20, 0, 20, 10, 10, 1.0));
  const auto u = planned_uncertainty(path, {2.0, 0.01, 0.1, 1.0});
  REQUIRE(u.size() == 5);
  CHECK(u[0] == doctest::Approx(2.0));
  CHECK(u[1] == doctest::Approx(3.0));                 // + 0.01 x 100
  CHECK(u[2] == doctest::Approx(3.0 + M_PI));          // + 0.1 x 10 pi
  CHECK(u[3] == doctest::Approx(1.0));                 // the fix
  CHECK(u[4] == doctest::Approx(2.0));
}

TEST_CASE("a 10 m gap between two legs and a 20 m strip beyond the last: the loss by place, per-leg offsets") {
  // Legs at y = 50 (east) and y = 160 (west), range 50: swaths [0, 100] and [110, 210] over a 600 x 230 m area.
  Path path;
  path.segments.push_back(straight(0, 50, 600, 50, 10, 10, 1.0));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 600, 105, 55, -M_PI / 2, M_PI, 10, 10, 1.0));
  path.segments.push_back(straight(600, 160, 0, 160, 10, 10, 1.0));
  Trajectory t;
  add_leg(t, 0, 0, 600, 50, 0.0);
  add_leg(t, 2, 600, 0, 160, 1.0);  // estimate 1 m north of the truth: 1 m navigation error to the leg's left
  const Ring area{{0, 0}, {600, 0}, {600, 230}, {0, 230}};
  SwathParams swath;
  swath.range_m = 50.0;
  CoverageMap map;
  const CoverageResult c = compute_coverage(area, swath_polygons(t, swath, TrackSource::True), &map);
  CHECK(c.covered_m2 == doctest::Approx(600.0 * 200.0));
  const RunDiagnostics d = diagnose_run(path, t, map, {0.0, 0.01, 0.0, 0.0});
  // Cells within 15 m of the leg ends are "leg ends": 10 x 30 of the gap and 20 x 30 of the strip.
  CHECK(d.loss.between_legs_m2 == doctest::Approx(10.0 * 570.0));
  CHECK(d.loss.outer_edges_m2 == doctest::Approx(20.0 * 570.0));
  CHECK(d.loss.leg_ends_m2 == doctest::Approx(900.0));
  REQUIRE(d.legs.size() == 2);
  CHECK(d.legs[0].segment == 0);
  CHECK(d.legs[1].segment == 2);
  CHECK(d.legs[0].planned_3sigma_end_m == doctest::Approx(6.0));
  CHECK(d.legs[1].planned_3sigma_start_m == doctest::Approx(6.0));  // the arc adds nothing in this model
  CHECK(d.legs[1].true_offset_max_m == doctest::Approx(0.0));
  CHECK(d.legs[1].navigation_error_end_m == doctest::Approx(1.0));  // true minus estimate, to the left of westward
  CHECK(d.legs[1].filter_3sigma_end_m == doctest::Approx(3.0));
  CHECK(d.legs[0].imaged_from_m == doctest::Approx(0.0));
  CHECK(d.legs[0].imaged_to_m == doctest::Approx(600.0));
  CHECK(d.legs_outside_plan == 0);
  CHECK(d.legs_outside_filter == 0);
}

TEST_CASE("without noise a lawnmower with minimum-radius turns covers its area to within 0.1 %") {
  // Legs 50 m apart (range 25) joined by 10 m quarter turns and a 30 m straight outside the area: the tracker
  // reaches each leg's start on its line, flies it straight to the end and only then turns.
  const double range = 25.0, rho = 10.0, length = 300.0, depth = 10.0, v = 1.2;
  Path path;
  for (int i = 0; i < 4; ++i) {
    const double y = range + 2.0 * range * i;
    const bool east = i % 2 == 0;
    path.segments.push_back(east ? straight(0, y, length, y, depth, depth, v) : straight(length, y, 0, y, depth, depth, v));
    if (i == 3) break;
    const double x = east ? length : 0.0;
    const double sign = east ? 1.0 : -1.0;  // left turns at the east end, right turns at the west end
    const double a0 = east ? -M_PI / 2 : -M_PI / 2;
    path.segments.push_back(circle(PathSegment::Kind::Arc, x, y + rho, rho, east ? a0 : a0, sign * M_PI / 2, depth,
                                   depth, v));
    const double xs = x + sign * rho;
    path.segments.push_back(straight(xs, y + rho, xs, y + 2 * range - rho, depth, depth, v, Activity::Transit));
    path.segments.push_back(circle(PathSegment::Kind::Arc, x, y + 2 * range - rho, rho, east ? 0.0 : M_PI,
                                   sign * M_PI / 2, depth, depth, v));
  }
  SurveyScenario s;
  s.area = {{0, 0}, {length, 0}, {length, 200}, {0, 200}};
  s.swath.range_m = range;
  s.simulation.step_s = 0.1;
  s.simulation.initial_position_sigma_m = 0.0;
  s.simulation.vehicle.min_turn_radius_m = rho;
  s.simulation.sensors = SensorParams{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 7.5, 1.0, 0.3};
  Trajectory t;
  const RunResult r = evaluate_run(path, s, 1, &t);
  REQUIRE(r.completed);
  CoverageMap map;
  compute_coverage(s.area, swath_polygons(t, s.swath, TrackSource::True), &map);
  const RunDiagnostics d = diagnose_run(path, t, map, {});
  MESSAGE("noise-free coverage " << 100.0 * r.coverage << " %\n" << format_diagnostics(d));
  CHECK(r.coverage > 0.999);
  REQUIRE(d.legs.size() == 4);
  for (const auto& leg : d.legs) {
    CHECK(leg.true_offset_max_m < 0.8);  // the entry transient off a minimum-radius turn
    CHECK(std::abs(leg.true_offset_end_m) < 0.01);
    CHECK(leg.imaged_to_m > 299.5);
  }
}

namespace {

LegDiagnostic imaged_leg(std::size_t segment, double offset_start, double offset_end) {
  LegDiagnostic l;
  l.segment = segment;
  l.imaged = true;
  l.true_offset_start_m = offset_start;
  l.true_offset_end_m = offset_end;
  return l;
}

}  // namespace

TEST_CASE("a lane's opening at the joined and the far end, from the true offsets of the two lines") {
  // Line 0 east along y = 0, a turn, line 2 west along y = 100 (its left is south).
  Path path;
  path.segments.push_back(straight(0, 0, 600, 0, 10, 10, 1.0));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 600, 50, 50, -M_PI / 2, M_PI, 10, 10, 1.0));
  path.segments.push_back(straight(600, 100, 0, 100, 10, 10, 1.0));
  RunDiagnostics run;
  // Line 0 ends 2 m north of its line; line 2 starts 3 m north of its own (offset -3): 1 m apart more at x = 600.
  // At x = 0: line 0 1 m north, line 2 0.5 m south: 1.5 m closer.
  run.legs = {imaged_leg(0, 1.0, 2.0), imaged_leg(2, -3.0, 0.5)};
  LaneOpeningProfile lanes;
  lanes.add(path, run);
  CHECK(lanes.lanes() == 1);
  CHECK(lanes.joined_3sigma_m() == doctest::Approx(3.0));
  CHECK(lanes.far_3sigma_m() == doctest::Approx(4.5));
  // A second run: 3 m more apart at the joined end, the far end unchanged: 3 x RMS over both.
  run.legs = {imaged_leg(0, 0.0, 4.0), imaged_leg(2, -7.0, 0.0)};
  lanes.add(path, run);
  CHECK(lanes.lanes() == 2);
  CHECK(lanes.joined_3sigma_m() == doctest::Approx(3.0 * std::sqrt((1.0 + 9.0) / 2.0)));
  CHECK(lanes.far_3sigma_m() == doctest::Approx(3.0 * std::sqrt(1.5 * 1.5 / 2.0)));
}

TEST_CASE("a line split by a mid-leg fix counts once; a pair with a line between them is not a lane") {
  SUBCASE("split line") {
    Path path;
    path.segments.push_back(straight(0, 0, 300, 0, 10, 10, 1.0));
    path.segments.push_back(straight(290, 0, 600, 0, 10, 10, 1.0));  // restarted 10 m behind the split
    path.segments.push_back(straight(600, 100, 0, 100, 10, 10, 1.0));
    RunDiagnostics run;
    run.legs = {imaged_leg(0, 1.0, 9.0), imaged_leg(1, 0.5, 2.0), imaged_leg(2, -3.0, 0.5)};
    LaneOpeningProfile lanes;
    lanes.add(path, run);
    CHECK(lanes.lanes() == 1);
    CHECK(lanes.joined_3sigma_m() == doctest::Approx(3.0));  // the second half's end against line 2's start
    CHECK(lanes.far_3sigma_m() == doctest::Approx(4.5));     // the first half's start against line 2's end
  }
  SUBCASE("a line between") {
    Path path;
    path.segments.push_back(straight(0, 0, 600, 0, 10, 10, 1.0));
    path.segments.push_back(straight(600, 200, 0, 200, 10, 10, 1.0));
    path.segments.push_back(straight(0, 100, 600, 100, 10, 10, 1.0));
    RunDiagnostics run;
    run.legs = {imaged_leg(0, 0.0, 0.0), imaged_leg(1, 0.0, 2.0), imaged_leg(2, 0.0, 0.0)};
    LaneOpeningProfile lanes;
    lanes.add(path, run);
    CHECK(lanes.lanes() == 1);  // only lines 1 and 2 are neighbours
    // Line 1 (west at y = 200, left is south) ends 2 m south at x = 0, towards line 2: the lane closes by 2 m there.
    CHECK(lanes.joined_3sigma_m() == doctest::Approx(6.0));
    CHECK(lanes.far_3sigma_m() == doctest::Approx(0.0));
  }
}
