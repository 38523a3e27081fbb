// What a flown track imaged in the planner's model, the drift a fix reveals, and the re-plan of what is left
// (planner/cli/dispatch_replan.hpp).
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "generator/geodesy.hpp"
#include "generator/geometry.hpp"
#include "generator/imc_plan.hpp"
#include "planner/cli/dispatch_replan.hpp"
#include "tests/cli/fake_vehicle.hpp"

namespace {

using namespace auvplan;
using cli::TrackSample;

// A 400 x 300 m area with its origin at its south-west corner; no growth unless asked, a 1 m start uncertainty.
generator::Mission square(double growth_per_m = 0.0) {
  return generator::parse_mission(R"({
    "name": "square", "coordinates": "local_m", "origin": {"lat_deg": 41.18, "lon_deg": -8.72},
    "area": {"polygon": [[0, 0], [400, 0], [400, 300], [0, 300]], "depth_m": 10},
    "start": {"position": [-50, -50], "heading_deg": 0, "uncertainty_m": 1.0},
    "vehicle": {"survey_speed_mps": 1.0, "transit_speed_mps": 1.0, "min_turn_radius_m": 10, "max_pitch_deg": 20},
    "sonar": {"range_per_side_m": 50},
    "navigation": {"growth_straight_per_m": )" +
                                  std::to_string(growth_per_m) + R"(, "growth_turning_per_m": )" +
                                  std::to_string(growth_per_m) + R"(},
    "gps": {"allowed": true, "surface_distance_m": 20, "surface_time_s": 10, "fix_uncertainty_m": 2.0}})");
}

TrackSample at(const generator::Mission& m, double x, double y, double t, const std::string& man, bool leg) {
  const generator::LonLat g = generator::to_geographic(*m.origin, {x, y});
  TrackSample s;
  s.t_s = t;
  s.lat_deg = g.lat_deg;
  s.lon_deg = g.lon_deg;
  s.man_id = man;
  s.straight_leg = leg;
  return s;
}

// A north-going leg at x from y = -20 to 320, a sample every 10 m (one per 10 s).
void fly_leg(const generator::Mission& m, std::vector<TrackSample>& track, double x, const std::string& man) {
  const double t0 = track.empty() ? 0.0 : track.back().t_s + 10.0;
  for (int k = 0; k <= 34; ++k) track.push_back(at(m, x, -20.0 + 10.0 * k, t0 + 10.0 * k, man, true));
}

double imaged_m2(const generator::Mission& m, const std::vector<TrackSample>& track,
                 const std::vector<cli::PositionJump>& jumps = {}) {
  const cli::ImagedGround g = cli::imaged_ground(m, track, jumps);
  const generator::UncoveredRegion left = generator::uncovered_region(m.area, g.swaths, cli::kSliverWidthM);
  return left.area_m2 - left.uncovered_m2;
}

}  // namespace

TEST_CASE("imaged_ground: a leg images a band r - u wide, shortened by u at its ends, u the 3-sigma at its start") {
  const generator::Mission m = square();
  std::vector<TrackSample> track;
  fly_leg(m, track, 100.0, "1");
  // u = 1 m: the band is 100 - 1 = 99 m wide, from y = -19 to 319 (the whole 300 m of the area).
  CHECK(imaged_m2(m, track) == doctest::Approx(99.0 * 300.0).epsilon(1e-3));
  CHECK(cli::imaged_ground(m, track, {}).uncertainty_now_m == doctest::Approx(1.0));
  SUBCASE("with growth, the band keeps its start's u and the 3-sigma grows along") {
    const generator::Mission g = square(0.01);
    std::vector<TrackSample> t2;
    fly_leg(g, t2, 100.0, "1");
    CHECK(imaged_m2(g, t2) == doctest::Approx(99.0 * 300.0).epsilon(1e-3));
    CHECK(cli::imaged_ground(g, t2, {}).uncertainty_now_m == doctest::Approx(1.0 + 0.01 * 340.0));
  }
  SUBCASE("samples of no straight leg image nothing") {
    for (TrackSample& s : track) s.straight_leg = false;
    CHECK(imaged_m2(m, track) == doctest::Approx(0.0));
  }
}

TEST_CASE("imaged_ground: a fix's correction is spread back over the track since the previous fix") {
  const generator::Mission m = square();
  std::vector<TrackSample> track;
  fly_leg(m, track, 100.0, "1");
  // The estimate said x = 100 all along; at the surface after the leg a fix moves it 60 m east: the vehicle drifted
  // east at a constant rate, so the leg ran from x = 100 (at the start) to about 160 (at its end).
  TrackSample surfaced = at(m, 100.0, 330.0, track.back().t_s + 10.0, "2", false);
  surfaced.surface_fix = true;
  track.push_back(surfaced);
  TrackSample fixed = at(m, 160.0, 330.0, surfaced.t_s + 1.0, "2", false);
  fixed.surface_fix = true;
  track.push_back(fixed);
  const std::vector<cli::PositionJump> jumps{{fixed.t_s, "2", 60.0, 0.0}};
  const cli::ImagedGround g = cli::imaged_ground(m, track, jumps);
  // Without the correction the band is [50.5, 149.5]; with it, it leans east: at the top (y = 300, t = 320 s of
  // 351 s) the leg is at x = 100 + 60 x 320 / 351 = 154.7.
  const generator::UncoveredRegion left = generator::uncovered_region(m.area, g.swaths, cli::kSliverWidthM);
  const generator::Point2 top_east{154.7 + 45.0, 299.0}, bottom_west{100.0 - 45.0, 1.0}, top_west{100.0 - 45.0, 299.0};
  bool imaged_top_east = false, imaged_bottom_west = false, imaged_top_west = false;
  for (const auto& swath : g.swaths) {
    imaged_top_east = imaged_top_east || generator::contains(swath, top_east);
    imaged_bottom_west = imaged_bottom_west || generator::contains(swath, bottom_west);
    imaged_top_west = imaged_top_west || generator::contains(swath, top_west);
  }
  CHECK(imaged_top_east);
  CHECK(imaged_bottom_west);
  CHECK_FALSE(imaged_top_west);  // where the estimate had the leg imaging, the vehicle was 55 m east
  CHECK(left.uncovered_m2 == doctest::Approx(120000.0 - 99.0 * 300.0).epsilon(0.01));
}

TEST_CASE("default_replan_cross_track_m: the sonar's range less half the spacing of parallel legs") {
  imc::PlanSpecification plan = cli_test::small_plan();
  // small_plan: a leg north, a PopUp, a leg east: no parallel legs, half the range.
  const cli::PlannedRoute lone(plan, {cli_test::FakeVehicle::kHomeLatDeg, cli_test::FakeVehicle::kHomeLonDeg});
  CHECK(cli::default_replan_cross_track_m(lone, 50.0) == doctest::Approx(25.0));
  // A second leg north, 80 m east of the first: 50 - 40.
  imc::PlanManeuver parallel = plan.maneuvers.front();
  parallel.maneuver_id = "4";
  imc::FollowPath path = *parallel.data->get_if<imc::FollowPath>();
  path.points = {{200.0f, 80.0f, 0.0f}, {0.0f, 80.0f, 0.0f}};
  parallel.data = imc::Message(path);
  plan.maneuvers.push_back(parallel);
  const cli::PlannedRoute two(plan, {cli_test::FakeVehicle::kHomeLatDeg, cli_test::FakeVehicle::kHomeLonDeg});
  CHECK(cli::default_replan_cross_track_m(two, 50.0) == doctest::Approx(10.0).epsilon(1e-3));
}

TEST_CASE("replan_remaining: nothing left is no re-plan; what a missed lane leaves is planned from the vehicle") {
  const generator::Mission m = square();
  std::vector<TrackSample> track;
  for (double x : {45.0, 135.0, 225.0, 315.0, 395.0}) fly_leg(m, track, x, std::to_string(x));  // a maneuver each
  const imc::PlanLimits limits = generator::vehicle_plan_limits(m);
  const cli::Replan none = cli::replan_remaining(m, track, {}, limits, "square_r1", 5.0);
  CHECK(none.left.pieces.empty());
  CHECK(none.outcome == "the flown legs cover the area: nothing to re-plan");
  CHECK_FALSE(none.plan.has_value());
  // The leg at 225 dropped: a 90 m lane left in the middle.
  std::vector<TrackSample> missed;
  for (double x : {45.0, 135.0, 315.0, 395.0}) fly_leg(m, missed, x, std::to_string(x));
  const cli::Replan r = cli::replan_remaining(m, missed, {}, limits, "square_r1", 5.0);
  REQUIRE(r.left.pieces.size() == 1);
  CHECK(r.left.uncovered_m2 == doctest::Approx((265.5 - 184.5) * 300.0).epsilon(0.01));
  REQUIRE(r.mission.has_value());
  CHECK(r.mission->start.x_m == doctest::Approx(395.0).epsilon(1e-3));
  CHECK(r.mission->start.y_m == doctest::Approx(320.0).epsilon(1e-3));
  CHECK(r.mission->navigation.initial_uncertainty_m == doctest::Approx(1.0));
  REQUIRE(r.plan.has_value());
  CHECK(r.plan->plan_id == "square_r1");
  CHECK(r.legs >= 1);
}
