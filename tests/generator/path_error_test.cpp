// The joint error covariance of marked instants along a flown path (generator/path_error.cpp), against closed forms.
#include "generator/path_error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace auvplan::generator {
namespace {

constexpr double kSpeed = 1.0;

PathSegment straight(const Pose2& from, double length, double depth = 20.0) {
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.start = from;
  s.end = {from.x_m + length * std::cos(from.heading_rad), from.y_m + length * std::sin(from.heading_rad),
           from.heading_rad};
  s.start_depth_m = s.end_depth_m = depth;
  s.length_m = length;
  s.speed_mps = kSpeed;
  s.duration_s = length / kSpeed;
  return s;
}

// A half circle turning left from `from`.
PathSegment half_circle(const Pose2& from, double radius) {
  PathSegment s;
  s.kind = PathSegment::Kind::Arc;
  s.start = from;
  s.centre_x_m = from.x_m - radius * std::sin(from.heading_rad);
  s.centre_y_m = from.y_m + radius * std::cos(from.heading_rad);
  s.end = {from.x_m - 2.0 * radius * std::sin(from.heading_rad), from.y_m + 2.0 * radius * std::cos(from.heading_rad),
           from.heading_rad + std::numbers::pi};
  s.signed_radius_m = radius;
  s.start_depth_m = s.end_depth_m = 20.0;
  s.length_m = std::numbers::pi * radius;
  s.speed_mps = kSpeed;
  s.duration_s = s.length_m / kSpeed;
  return s;
}

PathSegment surface_hold(const Pose2& at, double seconds) {
  PathSegment s;
  s.kind = PathSegment::Kind::SurfaceHold;
  s.start = s.end = at;
  s.duration_s = seconds;
  return s;
}

// East 100 m, a half circle of radius 50 to the left, west 100 m: points at along x on the two legs are 100 m apart
// across, 100 + 50 pi + (100 - x) s apart in time (at 1 m/s).
Path out_and_back() {
  Path p;
  p.segments.push_back(straight({0.0, 0.0, 0.0}, 100.0));
  p.segments.push_back(half_circle(p.segments.back().end, 50.0));
  p.segments.push_back(straight(p.segments.back().end, 100.0));
  return p;
}

NavigationSensors silent() {
  NavigationSensors s;
  s.heading_noise_rad = s.heading_bias_initial_rad = s.heading_bias_walk_rad_rts = 0.0;
  s.velocity_noise_mps = s.velocity_scale_sigma = 0.0;
  return s;
}

const Eigen::Vector2d kEast(1.0, 0.0), kNorth(0.0, 1.0);

TEST_CASE("path errors: the same instant twice differs by nothing; the start's error is the start's") {
  const NavigationSensors s;  // the calibrated grade
  ErrorCovariance P0 = ErrorCovariance::Zero();
  P0(0, 0) = P0(1, 1) = 4.0;
  const PathErrors e = propagate_path_errors(s, {}, P0, out_and_back(), {0.0, 120.0, 120.0});
  CHECK(e.relative_three_sigma(1, 2, kNorth) == doctest::Approx(0.0).epsilon(1e-9));
  CHECK(e.absolute_three_sigma(0, kNorth) == doctest::Approx(6.0));
  CHECK(e.absolute_three_sigma(1, kNorth) > 6.0);
  CHECK(e.fixes == 0);
}

TEST_CASE("path errors: only the pairs asked for are kept, with the values of the full computation") {
  const NavigationSensors s;
  const std::vector<double> times{10.0, 60.0, 150.0, 250.0};
  const PathErrors all = propagate_path_errors(s, {}, ErrorCovariance::Zero(), out_and_back(), times);
  const MarkPairs wanted{{3, 1}};
  const PathErrors some = propagate_path_errors(s, {}, ErrorCovariance::Zero(), out_and_back(), times, &wanted);
  CHECK(some.cross.size() == 1);
  CHECK(all.cross.size() == 6);
  CHECK(some.relative_three_sigma(1, 3, kNorth) == doctest::Approx(all.relative_three_sigma(1, 3, kNorth)));
  CHECK(some.relative_three_sigma(3, 1, kEast) == doctest::Approx(all.relative_three_sigma(1, 3, kEast)));
  CHECK(some.absolute_three_sigma(0, kNorth) == doctest::Approx(all.absolute_three_sigma(0, kNorth)));
  CHECK_THROWS_AS(some.relative_three_sigma(0, 2, kNorth), std::out_of_range);
}

TEST_CASE("path errors: a heading bias displaces two legs joined by a turn together across the track") {
  // Only an initial heading bias (sigma b): the error grown between two instants is -J b D, D the displacement
  // between them. Along x = 30 on the two legs D = (0, 100): across-track (north) nothing, along-track b * 100.
  NavigationSensors s = silent();
  s.heading_bias_initial_rad = 0.01;
  ErrorCovariance P0 = ErrorCovariance::Zero();
  P0(2, 2) = 0.01 * 0.01;
  const double t1 = 30.0, t2 = 100.0 + 50.0 * std::numbers::pi + 70.0;
  const PathErrors e = propagate_path_errors(s, {}, P0, out_and_back(), {t1, t2});
  CHECK(e.relative_three_sigma(0, 1, kNorth) == doctest::Approx(0.0).epsilon(1e-6).scale(1.0));
  CHECK(e.relative_three_sigma(0, 1, kEast) == doctest::Approx(3.0 * 0.01 * 100.0).epsilon(0.01));
  // Each leg's absolute error: b times the distance from the start, across its own track.
  CHECK(e.absolute_three_sigma(0, kNorth) == doctest::Approx(3.0 * 0.01 * 30.0).epsilon(0.01));
}

TEST_CASE("path errors: white velocity noise adds with the time between the two instants") {
  NavigationSensors s = silent();
  s.velocity_noise_mps = 0.05;
  const double t1 = 30.0, t2 = 250.0;
  const PathErrors e = propagate_path_errors(s, {}, ErrorCovariance::Zero(), out_and_back(), {t1, t2});
  const double expected = 3.0 * 0.05 * std::sqrt(s.sample_period_s * (t2 - t1));
  CHECK(e.relative_three_sigma(0, 1, kNorth) == doctest::Approx(expected).epsilon(1e-6));
  CHECK(e.relative_three_sigma(1, 0, kEast) == doctest::Approx(expected).epsilon(1e-6));
}

TEST_CASE("path errors: a fix at the surface corrects the vehicle's error, never a recorded one") {
  const NavigationSensors s;  // GPS 1.5 m per axis, first reading 7.5 s after reaching the surface, then each second
  Path p;
  p.segments.push_back(straight({0.0, 0.0, 0.0}, 200.0));
  PathSegment up = straight(p.segments.back().end, 10.0, 0.0);
  up.start_depth_m = 20.0;  // climbs to the surface over 10 m
  p.segments.push_back(up);
  p.segments.push_back(surface_hold(p.segments.back().end, 20.0));
  PathSegment down = straight(p.segments.back().end, 10.0, 20.0);
  down.start_depth_m = 0.0;
  p.segments.push_back(down);
  p.segments.push_back(straight(p.segments.back().end, 100.0));
  const double before = 200.0, after = 240.0, later = 340.0;
  const PathErrors e = propagate_path_errors(s, {}, ErrorCovariance::Zero(), p, {before, after, later});
  Path prefix;
  prefix.segments.push_back(p.segments.front());
  const PathErrors unfixed = propagate_path_errors(s, {}, ErrorCovariance::Zero(), prefix, {before});
  CHECK(e.fixes >= 13);  // 20 s at the surface (and the climb's last metres), from 7.5 s on
  CHECK(e.fixes <= 15);
  CHECK(e.absolute_three_sigma(0, kNorth) == doctest::Approx(unfixed.absolute_three_sigma(0, kNorth)));
  CHECK(e.absolute_three_sigma(1, kNorth) < 3.0 * 1.5);  // within the GPS's own 3-sigma after 13 readings
  // Across the fix the two errors are nearly independent: the difference is about their root sum of squares.
  const double a = e.absolute_three_sigma(0, kNorth), b = e.absolute_three_sigma(1, kNorth);
  CHECK(e.relative_three_sigma(0, 1, kNorth) == doctest::Approx(std::hypot(a, b)).epsilon(0.1));
  CHECK(e.absolute_three_sigma(2, kNorth) > b);
}

TEST_CASE("path errors: without a DVL the current's variation and mean drift add with the time between") {
  NavigationSensors s = silent();
  s.velocity_over_ground = false;
  CurrentDescription c;
  c.east_mps = 0.03;
  c.north_mps = 0.04;
  const PathErrors e = propagate_path_errors(s, c, ErrorCovariance::Zero(), out_and_back(), {30.0, 130.0});
  CHECK(e.relative_three_sigma(0, 1, kNorth) == doctest::Approx(0.05 * 100.0));
  CHECK(e.absolute_three_sigma(0, kNorth) == doctest::Approx(0.05 * 30.0));
}

}  // namespace
}  // namespace auvplan::generator
