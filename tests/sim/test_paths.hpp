#pragma once
// Paths built by hand for the sim tests (the generator's planner is not used here): straight lines, arcs, helices,
// surface holds and a plain lawnmower (sonar-range spacing, no compensation, no fixes).
#include <cmath>
#include <string>

#include "generator/path.hpp"

namespace auvplan::sim::testing {

using generator::Activity;
using generator::Path;
using generator::PathSegment;

inline PathSegment straight(double x0, double y0, double x1, double y1, double depth0, double depth1, double speed,
                            Activity activity = Activity::Survey) {
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.activity = activity;
  const double heading = std::atan2(y1 - y0, x1 - x0);
  s.start = {x0, y0, heading};
  s.end = {x1, y1, heading};
  s.start_depth_m = depth0;
  s.end_depth_m = depth1;
  s.length_m = std::hypot(x1 - x0, y1 - y0);
  s.speed_mps = speed;
  s.duration_s = s.length_m / speed;
  return s;
}

// A circle piece about (cx, cy) from angle a0 through `sweep` radians (positive: counter-clockwise).
inline PathSegment circle(PathSegment::Kind kind, double cx, double cy, double radius, double a0, double sweep,
                          double depth0, double depth1, double speed, Activity activity = Activity::Transit) {
  PathSegment s;
  s.kind = kind;
  s.activity = activity;
  const double turn = sweep >= 0.0 ? 1.0 : -1.0;
  const double a1 = a0 + sweep;
  s.start = {cx + radius * std::cos(a0), cy + radius * std::sin(a0), std::remainder(a0 + turn * M_PI / 2, 2 * M_PI)};
  s.end = {cx + radius * std::cos(a1), cy + radius * std::sin(a1), std::remainder(a1 + turn * M_PI / 2, 2 * M_PI)};
  s.start_depth_m = depth0;
  s.end_depth_m = depth1;
  s.centre_x_m = cx;
  s.centre_y_m = cy;
  s.signed_radius_m = turn * radius;
  s.length_m = std::abs(sweep) * radius;
  s.speed_mps = speed;
  s.duration_s = s.length_m / speed;
  return s;
}

inline PathSegment surface_hold(double x, double y, double duration) {
  PathSegment s;
  s.kind = PathSegment::Kind::SurfaceHold;
  s.activity = Activity::GpsFix;
  s.start = {x, y, 0.0};
  s.end = {x, y, 0.0};
  s.duration_s = duration;
  return s;
}

// North-south legs over [0, width] x [0, height], spacing 2 * range, the first leg at x = range, joined by
// half-circle turns of radius `range` outside the area.
inline Path lawnmower(double width, double height, double range, double depth, double speed) {
  Path path;
  const int legs = static_cast<int>(std::ceil(width / (2.0 * range) - 1e-9));
  for (int i = 0; i < legs; ++i) {
    const double x = range + 2.0 * range * i;
    const bool north = i % 2 == 0;
    path.segments.push_back(north ? straight(x, 0.0, x, height, depth, depth, speed)
                                  : straight(x, height, x, 0.0, depth, depth, speed));
    if (i + 1 < legs) {
      // Turn right at the north end (clockwise about (x + range, height)), left at the south end.
      path.segments.push_back(north ? circle(PathSegment::Kind::Arc, x + range, height, range, M_PI, -M_PI, depth,
                                             depth, speed)
                                    : circle(PathSegment::Kind::Arc, x + range, 0.0, range, M_PI, M_PI, depth, depth,
                                             speed));
    }
  }
  return path;
}

}  // namespace auvplan::sim::testing
