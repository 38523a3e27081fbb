// The tracker without noise: it follows straight lines, arcs and helices with a small, stated error.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/guidance.hpp"
#include "sim/simulation.hpp"
#include "tests/sim/test_paths.hpp"

namespace {

using namespace auvplan::sim;
using namespace auvplan::sim::testing;

SimulationParams noise_free() {
  SimulationParams p;
  p.step_s = 0.1;
  p.record_interval_s = 0.5;
  p.initial_position_sigma_m = 0.0;
  p.sensors = SensorParams{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 7.5, 1.0, 0.3};
  return p;
}

}  // namespace

TEST_CASE("the tracker follows a straight line within 10 cm without noise") {
  Path path;
  path.segments.push_back(straight(0.0, 0.0, 600.0, 200.0, 20.0, 20.0, 1.5));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  const double heading = std::atan2(200.0, 600.0);
  double worst = 0.0;
  for (const auto& s : t.samples) {
    worst = std::max(worst, std::abs(-std::sin(heading) * s.true_x_m + std::cos(heading) * s.true_y_m));
    CHECK(s.true_depth_m == doctest::Approx(20.0).epsilon(0.001));
  }
  MESSAGE("largest cross-track error on the straight: " << worst << " m");
  CHECK(worst < 0.1);  // the start-up transient; it settles under 2 cm within 10 s
  // It ends where the straight ends, at the planned speed (632.5 m at 1.5 m/s = 421.6 s).
  CHECK(t.operation_time_s == doctest::Approx(421.6).epsilon(0.005));
}

// The carrot sits on the arc's tangent at the projected point (line-of-sight guidance) and the curvature feeds the
// yaw rate forward, so the vehicle settles on the arc itself (a carrot ON the circle would settle on the inner circle
// of radius sqrt(R^2 - L^2), 28.91 m here).
TEST_CASE("the tracker follows a 30 m arc within 10 cm without noise") {
  Path path;
  path.segments.push_back(straight(-60.0, -30.0, 0.0, -30.0, 10.0, 10.0, 1.5, Activity::Transit));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 0.0, 0.0, 30.0, -M_PI / 2, M_PI, 10.0, 10.0, 1.5));
  path.segments.push_back(straight(0.0, 30.0, -60.0, 30.0, 10.0, 10.0, 1.5, Activity::Transit));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  double worst = 0.0;
  int on_arc = 0;
  for (const auto& s : t.samples) {
    if (s.segment != 1) continue;
    ++on_arc;
    worst = std::max(worst, std::abs(std::hypot(s.true_x_m, s.true_y_m) - 30.0));
  }
  MESSAGE("largest radial error on the arc: " << worst << " m over " << on_arc << " samples");
  CHECK(on_arc > 100);
  CHECK(worst < 0.1);
  double settled = 0.0;  // radius half way round
  for (const auto& s : t.samples) {
    if (s.segment == 1 && s.true_x_m > 0.0 && std::abs(s.true_y_m) < 1.5) settled = std::hypot(s.true_x_m, s.true_y_m);
  }
  CHECK(settled == doctest::Approx(30.0).epsilon(0.001));
  // Back on the straight after the arc, the cross-track error settles under 5 cm.
  const auto& last = t.samples.back();
  CHECK(std::abs(last.true_y_m - 30.0) < 0.05);
}

// A survey leg is flown straight to its very end: the carrot does not move into the turn that follows, so the
// vehicle is still on the leg's line, heading along it, when the projection passes the end.
TEST_CASE("a survey leg is flown straight to its end; the turn after it starts there") {
  Path path;
  path.segments.push_back(straight(0.0, 0.0, 200.0, 0.0, 10.0, 10.0, 1.2));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 200.0, 10.0, 10.0, -M_PI / 2, M_PI, 10.0, 10.0, 1.2));
  path.segments.push_back(straight(200.0, 20.0, 0.0, 20.0, 10.0, 10.0, 1.2));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  double worst_on_leg = 0.0;
  double last_x = 0.0;
  for (const auto& s : t.samples) {
    if (s.segment != 0) continue;
    if (s.true_x_m > 20.0) worst_on_leg = std::max(worst_on_leg, std::abs(s.true_y_m));
    last_x = s.true_x_m;
  }
  MESSAGE("largest offset on the first leg after 20 m: " << worst_on_leg << " m; leg left at x = " << last_x);
  CHECK(worst_on_leg < 0.02);
  CHECK(last_x > 199.0);
}

TEST_CASE("a helix ascent to the surface, a hold and a fix: the hold waits for its duration at the surface") {
  Path path;
  path.segments.push_back(straight(0.0, -20.0, 50.0, -20.0, 30.0, 30.0, 1.5, Activity::Transit));
  // Two turns of radius 20 m (251 m) climbing 30 m: a slope of 0.12, inside the 20-degree pitch limit.
  path.segments.push_back(
      circle(PathSegment::Kind::Helix, 50.0, 0.0, 20.0, -M_PI / 2, 4 * M_PI, 30.0, 0.0, 1.5, Activity::GpsFix));
  path.segments.push_back(surface_hold(50.0, -20.0, 20.0));
  path.segments.push_back(straight(50.0, -20.0, 150.0, -20.0, 0.0, 0.0, 1.5, Activity::Transit));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  double hold_start = -1.0;
  double hold_end = -1.0;
  for (const auto& s : t.samples) {
    if (s.segment == 2 && hold_start < 0.0) hold_start = s.time_s;
    if (s.segment == 3 && hold_end < 0.0) hold_end = s.time_s;
  }
  REQUIRE(hold_start > 0.0);
  CHECK(hold_end - hold_start > 19.99);
  CHECK(hold_end - hold_start < 30.0);
  CHECK(t.samples.back().true_depth_m < 0.3);
}

TEST_CASE("a helix steeper than the pitch limit allows takes extra turns") {
  Path path;
  // One turn of radius 15 m (94 m) climbing 40 m: slope 0.42 needs 23 degrees, more than the 20-degree limit.
  path.segments.push_back(circle(PathSegment::Kind::Helix, 0.0, 0.0, 15.0, -M_PI / 2, 2 * M_PI, 40.0, 0.0, 1.5));
  path.segments.push_back(straight(0.0, -15.0, 50.0, -15.0, 0.0, 0.0, 1.5, Activity::Transit));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  double helix_end = 0.0;
  for (const auto& s : t.samples) {
    if (s.segment == 0) helix_end = s.time_s;
  }
  const double planned = 2 * M_PI * 15.0 / 1.5;  // 62.8 s
  MESSAGE("helix took " << helix_end << " s, planned " << planned << " s");
  CHECK(helix_end > planned + 30.0);  // at least half a turn more
  CHECK(t.samples.back().true_depth_m < 1.0);
}

TEST_CASE("a climb planned at the pitch limit takes its planned time: no extra turn where the next piece continues") {
  // As the generator plans a GPS climb (gps_path.hpp): through the water at v and the pitch limit, horizontally
  // v cos(theta). The vehicle lags such a slope by about its pitch response (1.5-2.6 m at 2.5 m/s); before issue 14
  // each helix piece then went round once more (38 s here).
  SimulationParams p = noise_free();
  p.vehicle.max_speed_mps = 3.0;
  p.guidance.default_speed_mps = 2.5;
  const double theta = p.vehicle.max_pitch_rad, v = 2.5, h = v * std::cos(theta), r = 15.0;
  const double first_end = 40.0 - 2 * M_PI * r * std::tan(theta);  // one turn up to 5.7 m
  const double second_sweep = first_end / std::tan(theta) / r;     // the rest of the climb
  Path path;
  path.segments.push_back(straight(0.0, -r, 50.0, -r, 40.0, 40.0, v, Activity::Transit));
  path.segments.push_back(
      circle(PathSegment::Kind::Helix, 50.0, 0.0, r, -M_PI / 2, 2 * M_PI, 40.0, first_end, h, Activity::GpsFix));
  path.segments.push_back(
      circle(PathSegment::Kind::Helix, 50.0, 0.0, r, -M_PI / 2, second_sweep, first_end, 0.0, h, Activity::GpsFix));
  const auto& top = path.segments.back().end;
  path.segments.push_back(surface_hold(top.x_m, top.y_m, 10.0));
  path.segments.push_back(straight(top.x_m, top.y_m, top.x_m + 60.0 * std::cos(top.heading_rad),
                                   top.y_m + 60.0 * std::sin(top.heading_rad), 0.0, 0.0, v, Activity::Transit));
  const Trajectory t = simulate(path, p, 1);
  REQUIRE(t.completed);
  std::vector<double> enter(path.segments.size() + 1, -1.0);
  for (const auto& s : t.samples) {
    if (enter[s.segment] < 0.0) enter[s.segment] = s.time_s;
  }
  enter.back() = t.operation_time_s;
  for (std::size_t k = 1; k <= 2; ++k) {
    CAPTURE(k);
    CHECK(enter[k + 1] - enter[k] < path.segments[k].duration_s + 5.0);  // a turn more would be 38 s
  }
  MESSAGE("flown " << t.operation_time_s << " s, planned " << path.duration_s() << " s");
  CHECK(t.operation_time_s < 1.03 * path.duration_s());
  CHECK(t.operation_time_s > 0.97 * path.duration_s());
}

TEST_CASE("a communication stop holds at the path's depth; the vehicle does not surface for it") {
  Path path;
  path.segments.push_back(straight(0.0, 0.0, 100.0, 0.0, 20.0, 20.0, 1.5, Activity::Transit));
  PathSegment hold = surface_hold(100.0, 0.0, 30.0);
  hold.activity = Activity::Communicate;
  hold.start_depth_m = hold.end_depth_m = 20.0;
  path.segments.push_back(hold);
  path.segments.push_back(straight(100.0, 0.0, 200.0, 0.0, 20.0, 20.0, 1.5, Activity::Transit));
  const Trajectory t = simulate(path, noise_free(), 1);
  REQUIRE(t.completed);
  double shallowest = 1e9, hold_start = -1.0, hold_end = -1.0;
  for (const auto& s : t.samples) {
    shallowest = std::min(shallowest, s.true_depth_m);
    if (s.segment == 1 && hold_start < 0.0) hold_start = s.time_s;
    if (s.segment == 2 && hold_end < 0.0) hold_end = s.time_s;
  }
  CHECK(shallowest > 19.0);
  CHECK(hold_end - hold_start == doctest::Approx(30.0).epsilon(0.02));
  CHECK(t.operation_time_s < 1.03 * path.duration_s());
}

TEST_CASE(
    "a helix climb to a GPS fix at the pitch limit: the vehicle surfaces on the turn's circle and flies on along it") {
  // As the generator plans a GPS transit between two adjacent legs (gps_path.hpp): a helix up at the pitch limit to
  // the surface, the hold where it surfaces, the rest of the turn at the surface on the same circle. The vehicle
  // lags the climb by its pitch response (about 2 m here) and finishes it in the hold; before issue 14's steep
  // missions it did so, and coasted there, on a straight tangent, so it left the circle by 10-20 m and the arc after
  // the hold took twice its planned time (untuned mission 56: +5.5 % over the whole mission).
  SimulationParams p = noise_free();
  const double theta = 28.9 * M_PI / 180.0, v = 2.15, r = 7.7, z = 41.2, hold_s = 7.7;
  p.vehicle.max_pitch_rad = theta;
  p.vehicle.min_turn_radius_m = r;
  p.vehicle.max_speed_mps = 2.5;
  p.guidance.default_speed_mps = v;
  const double climb_sweep = z / std::tan(theta) / r;  // 74.6 m, 1.54 turns
  const double arc_sweep = 22.0 / r;
  Path path;
  path.segments.push_back(straight(-60.0, -r, 0.0, -r, z, z, v, Activity::Transit));
  path.segments.push_back(circle(PathSegment::Kind::Helix, 0.0, 0.0, r, -M_PI / 2, climb_sweep, z, 0.0,
                                 v * std::cos(theta), Activity::GpsFix));
  const auto top = path.segments.back().end;
  path.segments.push_back(surface_hold(top.x_m, top.y_m, hold_s));
  path.segments.push_back(
      circle(PathSegment::Kind::Arc, 0.0, 0.0, r, -M_PI / 2 + climb_sweep, arc_sweep, 0.0, 0.0, v, Activity::GpsFix));
  const auto out = path.segments.back().end;
  path.segments.push_back(straight(out.x_m, out.y_m, out.x_m + 40.0 * std::cos(out.heading_rad),
                                   out.y_m + 40.0 * std::sin(out.heading_rad), 0.0, 0.0, v, Activity::Transit));
  const Trajectory t = simulate(path, p, 1);
  REQUIRE(t.completed);
  std::vector<double> enter(path.segments.size() + 1, -1.0);
  double off_circle = 0.0;  // during the hold and the arc
  for (const auto& s : t.samples) {
    if (enter[s.segment] < 0.0) enter[s.segment] = s.time_s;
    if (s.segment == 2 || s.segment == 3)
      off_circle = std::max(off_circle, std::abs(std::hypot(s.true_x_m, s.true_y_m) - r));
  }
  enter.back() = t.operation_time_s;
  const double hold = enter[3] - enter[2], arc = enter[4] - enter[3];
  MESSAGE("hold " << hold << " s (planned " << hold_s << "), arc " << arc << " s (planned "
                  << path.segments[3].duration_s << "), off the circle up to " << off_circle << " m; flown "
                  << t.operation_time_s << " s, planned " << path.duration_s() << " s");
  CHECK(off_circle < 2.0);                         // 10-20 m on the tangent
  CHECK(hold < hold_s + 4.0);                      // the rest of the climb: the lag at the pitch limit
  CHECK(arc < path.segments[3].duration_s + 4.0);  // the start from rest (surge tau 3 s)
  CHECK(t.operation_time_s < 1.03 * path.duration_s());
  CHECK(t.operation_time_s > 0.98 * path.duration_s());
}

// Two legs joined by a GPS transit: climb, half turn at the surface, the hold for the fix, descent. The tracker is
// given the estimate directly: at the hold, then, as the hold ends, the estimate a fix moved 15 m across the legs.
// The rest of the transit is re-planned from there to the second leg's start (generator::rejoin_segments), and the
// tracker reports the planned index of the segment it replaces. (Flown in the closed loop, the rejoin takes untuned
// mission 2's legs from 93.2 % to 100 % within the planned 3-sigma: docs/simulation.md.)
TEST_CASE("after a fix moves the estimate, the rest of the transit is re-planned from there to the next leg") {
  Path path;
  const double z = 9.0, v = 1.5, r = 15.0, a = 16.0, slow = v * std::cos(std::atan(z / a));
  path.segments.push_back(straight(0.0, 0.0, 300.0, 0.0, z, z, v));
  path.segments.push_back(straight(300.0, 0.0, 300.0 + a, 0.0, z, 0.0, slow, Activity::GpsFix));
  path.segments.push_back(circle(PathSegment::Kind::Arc, 300.0 + a, r, r, -M_PI / 2, M_PI, 0.0, 0.0, v));
  path.segments.push_back(surface_hold(300.0 + a, 2 * r, 20.0));
  path.segments.push_back(straight(300.0 + a, 2 * r, 300.0, 2 * r, 0.0, z, slow, Activity::GpsFix));
  path.segments.push_back(straight(300.0, 2 * r, 0.0, 2 * r, z, z, v));
  const auto run = [&](double rejoin_radius) {
    GuidanceParams params;
    params.default_speed_mps = v;
    params.rejoin_turn_radius_m = rejoin_radius;
    params.rejoin_max_pitch_rad = 0.6;
    Tracker tracker(path, params);
    NavigationEstimate at_hold;
    at_hold.position = Eigen::Vector3d(300.0 + a - 0.5, 2 * r, 0.0);  // just past the arc
    at_hold.heading_rad = M_PI;
    NavigationEstimate climbed = at_hold;
    climbed.position = Eigen::Vector3d(300.0 + a + 0.5, 0.0, 0.0);  // just past the climb
    climbed.heading_rad = 0.0;
    tracker.update(climbed, 0.0, 0.1);
    REQUIRE(tracker.segment() == 2);
    tracker.update(at_hold, 0.0, 0.1);  // past the arc: the hold
    REQUIRE(tracker.segment() == 3);
    NavigationEstimate fixed = at_hold;
    fixed.position.y() += 15.0;
    fixed.gps_fixes = 1;
    tracker.update(fixed, 20.5, 0.1);  // the hold ends with the fix
    return tracker;
  };
  const Tracker steered = run(0.0);
  CHECK(steered.flown_segments() == path.segments);
  const Tracker replanned = run(8.0);
  CHECK(replanned.segment() == 4);  // the first planned segment replaced
  const auto& flown = replanned.flown_segments();
  REQUIRE(flown.size() > path.segments.size() - 1);
  CHECK(flown.front() == path.segments.front());
  CHECK(flown[3] == path.segments[3]);
  CHECK(flown.back() == path.segments.back());
  const PathSegment& first = flown[4];
  const PathSegment& last = flown[flown.size() - 2];
  CHECK(first.start.x_m == doctest::Approx(300.0 + a - 0.5));
  CHECK(first.start.y_m == doctest::Approx(2 * r + 15.0));
  CHECK(first.start_depth_m == 0.0);
  CHECK(last.end.x_m == doctest::Approx(300.0));
  CHECK(last.end.y_m == doctest::Approx(2 * r));
  CHECK(last.end_depth_m == doctest::Approx(z));
  CHECK(std::cos(last.end.heading_rad - M_PI) == doctest::Approx(1.0));
  // A fix long after the hold (on the next leg) re-plans nothing: the transit it could change is flown.
  Tracker late = run(8.0);
  NavigationEstimate on_leg;
  on_leg.position = Eigen::Vector3d(200.0, 2 * r, z);
  on_leg.heading_rad = M_PI;
  on_leg.gps_fixes = 2;
  const std::size_t before = late.flown_segments().size();
  for (int k = 0; k < 10; ++k) late.update(on_leg, 30.0 + k, 0.1);
  CHECK(late.flown_segments().size() == before);
}
