#include "sim/segment_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace auvplan::sim {

using generator::PathSegment;

namespace {

bool is_circle(const PathSegment& s) {
  return (s.kind == PathSegment::Kind::Arc || s.kind == PathSegment::Kind::Helix) && s.signed_radius_m != 0.0;
}

double depth_at(const PathSegment& seg, double s, double length) {
  if (length <= 0.0) return seg.end_depth_m;
  return seg.start_depth_m + (seg.end_depth_m - seg.start_depth_m) * (s / length);
}

}  // namespace

double segment_length(const PathSegment& seg) {
  if (seg.kind == PathSegment::Kind::SurfaceHold) return 0.0;
  if (is_circle(seg)) return seg.length_m;
  return std::hypot(seg.end.x_m - seg.start.x_m, seg.end.y_m - seg.start.y_m);
}

double segment_curvature(const PathSegment& seg) { return is_circle(seg) ? 1.0 / seg.signed_radius_m : 0.0; }

SegmentPoint segment_point(const PathSegment& seg, double s_m, bool clamp) {
  const double length = segment_length(seg);
  double s = std::clamp(s_m, 0.0, length);
  SegmentPoint p;
  p.depth_m = depth_at(seg, s, length);
  if (is_circle(seg)) {
    if (!clamp) s = s_m;
    const double radius = std::abs(seg.signed_radius_m);
    const double turn = seg.signed_radius_m > 0.0 ? 1.0 : -1.0;
    const double angle0 = std::atan2(seg.start.y_m - seg.centre_y_m, seg.start.x_m - seg.centre_x_m);
    const double angle = angle0 + turn * s / radius;
    p.x_m = seg.centre_x_m + radius * std::cos(angle);
    p.y_m = seg.centre_y_m + radius * std::sin(angle);
    p.heading_rad = std::remainder(angle + turn * M_PI / 2.0, 2.0 * M_PI);
    return p;
  }
  if (length <= 0.0) {
    p.x_m = seg.end.x_m;
    p.y_m = seg.end.y_m;
    p.heading_rad = seg.end.heading_rad;
    return p;
  }
  const double f = s / length;
  p.x_m = seg.start.x_m + f * (seg.end.x_m - seg.start.x_m);
  p.y_m = seg.start.y_m + f * (seg.end.y_m - seg.start.y_m);
  p.heading_rad = std::atan2(seg.end.y_m - seg.start.y_m, seg.end.x_m - seg.start.x_m);
  return p;
}

double segment_project(const PathSegment& seg, double x_m, double y_m, double hint_m) {
  const double length = segment_length(seg);
  if (length <= 0.0) return 0.0;
  if (is_circle(seg)) {
    const double radius = std::abs(seg.signed_radius_m);
    const double turn = seg.signed_radius_m > 0.0 ? 1.0 : -1.0;
    const double angle0 = std::atan2(seg.start.y_m - seg.centre_y_m, seg.start.x_m - seg.centre_x_m);
    const double angle = std::atan2(y_m - seg.centre_y_m, x_m - seg.centre_x_m);
    const double circumference = 2.0 * M_PI * radius;
    // Arc length from the start to the point, then the candidate one whole turn apart that is nearest the hint.
    const double base = std::remainder(turn * (angle - angle0), 2.0 * M_PI) * radius;
    const double k = std::round((hint_m - base) / circumference);
    return base + k * circumference;
  }
  const double dx = seg.end.x_m - seg.start.x_m;
  const double dy = seg.end.y_m - seg.start.y_m;
  return ((x_m - seg.start.x_m) * dx + (y_m - seg.start.y_m) * dy) / length;
}

}  // namespace auvplan::sim
