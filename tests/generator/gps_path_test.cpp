#include "generator/gps_path.hpp"

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

Mission gps_mission() {
  nlohmann::json j = testing::box_mission();
  j["gps"] = {{"allowed", true}, {"surface_distance_m", 20}, {"surface_time_s", 5}, {"fix_uncertainty_m", 1.5}};
  return parse_mission(j.dump());  // depth 10 m, pitch 30 deg, radius 10 m, transit 2 m/s
}

TEST_CASE("eq. 5-1: helix exactly when d_total < 2 z / tan(theta) + d_gps") {
  const double boundary = 2.0 * 10.0 / std::tan(std::numbers::pi / 6) + 20.0;  // 54.641 m
  CHECK(needs_helix(boundary - 1e-6, 10.0, std::numbers::pi / 6, 20.0));
  CHECK(!needs_helix(boundary, 10.0, std::numbers::pi / 6, 20.0));
  const Mission m = gps_mission();
  const GpsTransit simple = plan_gps_transit({0, 0, 0}, {boundary + 0.01, 0, 0}, m);
  CHECK(!simple.helix());
  CHECK(simple.length_m == doctest::Approx(boundary + 0.01));
  const GpsTransit helix = plan_gps_transit({0, 0, 0}, {boundary - 0.01, 0, 0}, m);
  CHECK(helix.helix());
  CHECK(helix.loops == 1);
  CHECK(helix.length_m == doctest::Approx(boundary - 0.01 + 2.0 * std::numbers::pi * 10.0));
}

TEST_CASE("the GPS path's segments end at any magnitude (a 1e300 m radius looped until bad_alloc)") {
  // Found by tests/bench/random_missions.py: the per-piece loop advanced by s + (length - done) - s, which is 0 when
  // s is huge, so it never reached the piece's end. The reader now bounds the radius; the path is finite anyway.
  Mission m = gps_mission();
  m.vehicle.min_turn_radius_m = 1e300;
  GpsTransit g = plan_gps_transit({0, 0, 0}, {0, 100, 0}, m);  // a U-turn of radius 1e300: L, R arcs
  const auto segs = gps_segments(g, m, "(transit_gps a b)");
  CHECK(segs.size() <= 12);
  CHECK(segs.size() >= 3);
  double length = 0.0;
  for (const auto& s : segs) length += s.length_m;
  CHECK(length == doctest::Approx(g.length_m));
}

// The time the vehicle spends at the surface in a GPS transit: the hold plus the level segments at depth 0.
double surface_time_s(const std::vector<PathSegment>& segs) {
  double t = 0.0;
  for (const auto& s : segs) {
    if (s.kind == PathSegment::Kind::SurfaceHold || (s.start_depth_m == 0.0 && s.end_depth_m == 0.0)) t += s.duration_s;
  }
  return t;
}

TEST_CASE("a GPS transit stays at the surface at least the sensors' time to a fix, with one hold where it surfaces") {
  // Issue 14: the fix the plan credits must happen in the vehicle, whose first fix comes gps_time_to_fix_s after
  // surfacing. Without a surface time of its own and with a short surface run the hold makes up the difference.
  Mission m = gps_mission();
  m.gps.surface_time_s = 0.0;
  m.gps.surface_distance_m = 4.0;  // 2 s at 2 m/s
  m.navigation.sensors.gps_time_to_fix_s = 12.0;
  for (const double distance : {100.0, 40.0, 10.0}) {  // a simple fix and helices
    CAPTURE(distance);
    const GpsTransit g = plan_gps_transit({0, 0, 0}, {distance, 0, 0}, m);
    const auto segs = gps_segments(g, m, "(transit_gps a b)");
    CHECK(surface_time_s(segs) >= 12.0 - 1e-9);
    double total = 0.0;
    int holds = 0;
    for (const auto& s : segs) {
      total += s.duration_s;
      holds += s.kind == PathSegment::Kind::SurfaceHold ? 1 : 0;
    }
    CHECK(holds == 1);
    CHECK(total == doctest::Approx(g.time_s));  // the problem's time is the path's
  }
  // A long surface run needs no hold beyond the mission's surface time (0 here): the hold is still there, of 0 s.
  m.gps.surface_distance_m = 60.0;  // 30 s at 2 m/s
  const GpsTransit g = plan_gps_transit({0, 0, 0}, {200, 0, 0}, m);
  CHECK(g.hold_s == 0.0);
  CHECK(surface_time_s(gps_segments(g, m, "(transit_gps a b)")) >= 60.0 / 2.0);
  // The mission's surface time stands where it is longer than the time to a fix.
  m.gps.surface_time_s = 20.0;
  CHECK(plan_gps_transit({0, 0, 0}, {200, 0, 0}, m).hold_s == 20.0);
}

TEST_CASE("the surface run's first metres, flown while the vehicle finishes its lagging climb, give no fix time") {
  // The vehicle lags a climb at the pitch limit by its depth lag (VehicleResponse: twice the pitch time constant,
  // 4 s) and flies on along the path meanwhile, so it reaches the surface v cos(theta) x 4 s = 6.93 m into the
  // surface run. Untuned mission 30 (issue 14) planned 1.18 s of hold and 6.32 s of surface run for a 7.5 s time to
  // a fix; the vehicle was at the surface for 6 s and got no fix.
  Mission m = gps_mission();
  REQUIRE(m.vehicle.response.depth_lag_s() == doctest::Approx(4.0));
  m.gps.surface_time_s = 0.0;
  m.gps.surface_distance_m = 20.0;  // 10 s at 2 m/s
  m.navigation.sensors.gps_time_to_fix_s = 12.0;
  const double late_s = std::cos(std::numbers::pi / 6) * 4.0;  // 3.46 s of the run under water
  for (const double distance : {100.0, 40.0, 10.0}) {          // a simple fix and helices
    CAPTURE(distance);
    const GpsTransit g = plan_gps_transit({0, 0, 0}, {distance, 0, 0}, m);
    const auto segs = gps_segments(g, m, "(transit_gps a b)");
    CHECK(surface_time_s(segs) - late_s >= 12.0 - 1e-9);
    double total = 0.0;
    for (const auto& s : segs) total += s.duration_s;
    CHECK(total == doctest::Approx(g.time_s));
  }
  const GpsTransit simple = plan_gps_transit({0, 0, 0}, {100, 0, 0}, m);
  const double run_s = (100.0 - 2.0 * simple.climb_m) / 2.0;  // 32.7 s: no hold needed
  CHECK(simple.hold_s == 0.0);
  CHECK(run_s > 12.0 + late_s);
  const GpsTransit tight = plan_gps_transit({0, 0, 0}, {2.0 * simple.climb_m + 20.0, 0, 0}, m);  // run of 20 m
  CHECK_FALSE(tight.helix());
  CHECK(tight.hold_s == doctest::Approx(12.0 - (20.0 - 2.0 * late_s) / 2.0));  // 5.46 s (2 s before)
  // At the surface there is no climb to lag.
  Mission surface = m;
  surface.depth_m = 0.0;
  CHECK(plan_gps_transit({0, 0, 0}, {20.0, 0, 0}, surface).hold_s == doctest::Approx(12.0 - 10.0));
}

TEST_CASE("simple fix: time at pitch, surface hold, reset = fix + growth while descending") {
  const Mission m = gps_mission();
  const GpsTransit g = plan_gps_transit({0, 0, 0}, {100, 0, 0}, m);
  const double a = 10.0 / std::tan(std::numbers::pi / 6);  // 17.32 m up and 17.32 m down
  CHECK(g.climb_m == doctest::Approx(a));
  const double sloped_time = 2 * a / (2.0 * std::cos(std::numbers::pi / 6));
  CHECK(g.time_s == doctest::Approx(sloped_time + (100 - 2 * a) / 2.0 + 5.0));
  CHECK(g.reset_uncertainty_m == doctest::Approx(1.5 + 0.04 * a));
  const auto segs = gps_segments(g, m, "(transit_gps a b)");
  REQUIRE(segs.size() == 4);  // climb, hold, surface, descent
  CHECK(segs[0].start_depth_m == doctest::Approx(10.0));
  CHECK(segs[0].end_depth_m == doctest::Approx(0.0));
  CHECK(segs[1].kind == PathSegment::Kind::SurfaceHold);
  CHECK(segs[1].duration_s == 5.0);
  CHECK(segs[3].end_depth_m == doctest::Approx(10.0));
  double t = 0.0;
  for (const auto& s : segs) t += s.duration_s;
  CHECK(t == doctest::Approx(g.time_s));
}

TEST_CASE("helix fix: climbs on full turns at the minimum radius and arrives at depth with the goal pose") {
  const Mission m = gps_mission();
  const GpsTransit g = plan_gps_transit({0, 0, 0}, {30, 0, 0}, m);
  REQUIRE(g.helix());
  const auto segs = gps_segments(g, m, "(transit_gps a b)");
  bool has_helix = false;
  double length = 0.0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    has_helix = has_helix || segs[i].kind == PathSegment::Kind::Helix;
    length += segs[i].length_m;
    if (i > 0) {
      CHECK(segs[i].start.x_m == doctest::Approx(segs[i - 1].end.x_m).scale(1));
      CHECK(segs[i].start.y_m == doctest::Approx(segs[i - 1].end.y_m).scale(1));
      CHECK(segs[i].start_depth_m == doctest::Approx(segs[i - 1].end_depth_m).scale(1));
    }
    // never steeper than the maximum pitch
    if (segs[i].length_m > 0) {
      CHECK(std::abs(segs[i].end_depth_m - segs[i].start_depth_m) / segs[i].length_m <=
            std::tan(std::numbers::pi / 6) + 1e-9);
    }
  }
  CHECK(has_helix);
  CHECK(length == doctest::Approx(g.length_m));
  CHECK(segs.back().end.x_m == doctest::Approx(30.0));
  CHECK(segs.back().end.y_m == doctest::Approx(0.0).scale(1));
  CHECK(segs.back().end_depth_m == doctest::Approx(10.0));
}


TEST_CASE("a transit re-planned after a fix: from the surface to the leg's start at depth, descending at the pitch") {
  const RejoinLimits limits{8.0, 0.4, 1.5, 40.0};
  const Pose2 from{0.0, 0.0, 0.0}, to{-60.0, 50.0, M_PI};
  const std::vector<PathSegment> segs = rejoin_segments(from, to, 12.0, limits, "(transit_gps a b)");
  REQUIRE(!segs.empty());
  CHECK(segs.front().start.x_m == doctest::Approx(0.0));
  CHECK(segs.front().start_depth_m == 0.0);
  CHECK(segs.back().end.x_m == doctest::Approx(-60.0).epsilon(1e-9));
  CHECK(segs.back().end.y_m == doctest::Approx(50.0).epsilon(1e-9));
  CHECK(std::cos(segs.back().end.heading_rad - M_PI) == doctest::Approx(1.0));
  CHECK(segs.back().end_depth_m == doctest::Approx(12.0));
  // The descent: 12 / tan(0.4) = 28.4 m at the end, each sloped piece at 1.5 cos(0.4) m/s; level pieces at 1.5.
  double sloped = 0.0, total = 0.0;
  for (const auto& s : segs) {
    total += s.length_m;
    const bool level = s.start_depth_m == s.end_depth_m;
    if (!level) sloped += s.length_m;
    CHECK(s.speed_mps == doctest::Approx(level ? 1.5 : 1.5 * std::cos(0.4)));
    CHECK(s.activity == Activity::GpsFix);
  }
  CHECK(sloped == doctest::Approx(12.0 / std::tan(0.4)));
  // A U-turn onto a line 50 m across joins it early: the half circle of 8 m, then straight along the leg's line.
  CHECK(segs.back().kind == PathSegment::Kind::Straight);
  CHECK(total < 60.0 + 50.0 + 1.0);
}

TEST_CASE("a re-planned transit shorter than its descent goes round first: a helix down") {
  const RejoinLimits limits{10.0, 0.3, 1.2, 0.0};
  const Pose2 from{0.0, 0.0, 0.0}, to{20.0, 0.0, 0.0};
  const std::vector<PathSegment> segs = rejoin_segments(from, to, 30.0, limits, "(transit_gps a b)");
  double total = 0.0;
  bool helix = false;
  for (const auto& s : segs) {
    total += s.length_m;
    helix = helix || s.kind == PathSegment::Kind::Helix;
  }
  // 20 m straight ahead against a descent of 30 / tan(0.3) = 96.7 m: two full turns of 62.8 m first.
  CHECK(helix);
  CHECK(total == doctest::Approx(20.0 + 2 * 2 * M_PI * 10.0));
  CHECK(segs.back().end_depth_m == doctest::Approx(30.0));
  CHECK(segs.front().start_depth_m == 0.0);
}

}  // namespace
}  // namespace auvplan::generator
