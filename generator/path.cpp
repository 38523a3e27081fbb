#include "generator/path.hpp"

#include <algorithm>
#include <cmath>

#include "generator/dubins.hpp"

namespace auvplan::generator {
namespace {

// Horizontal pose after s metres along the segment.
Pose2 pose_along(const PathSegment& seg, double s) {
  switch (seg.kind) {
    case PathSegment::Kind::Straight: return advance(seg.start, 0, 1.0, s);
    case PathSegment::Kind::Arc:
    case PathSegment::Kind::Helix:
      return advance(seg.start, seg.signed_radius_m > 0.0 ? 1 : -1, std::abs(seg.signed_radius_m), s);
    case PathSegment::Kind::SurfaceHold: return seg.start;
  }
  return seg.start;
}

}  // namespace

double Path::length_m() const {
  double s = 0.0;
  for (const PathSegment& seg : segments) s += seg.length_m;
  return s;
}

double Path::duration_s() const {
  double t = 0.0;
  for (const PathSegment& seg : segments) t += seg.duration_s;
  return t;
}

std::vector<PathSample> Path::sample(double spacing_m) const {
  std::vector<PathSample> out;
  if (segments.empty()) return out;
  const double spacing = spacing_m > 0.0 ? spacing_m : 1.0;
  double t0 = 0.0;
  const PathSegment& first = segments.front();
  out.push_back({first.start.x_m, first.start.y_m, first.start_depth_m, first.start.heading_rad, 0.0, 0});
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const PathSegment& seg = segments[i];
    const auto at = [&](double s) {
      const Pose2 p = pose_along(seg, s);
      const double f = seg.length_m > 0.0 ? s / seg.length_m : 1.0;
      const double depth = seg.start_depth_m + f * (seg.end_depth_m - seg.start_depth_m);
      const double t = t0 + (seg.length_m > 0.0 ? f * seg.duration_s : seg.duration_s);
      out.push_back({p.x_m, p.y_m, depth, p.heading_rad, t, i});
    };
    const auto steps = static_cast<long>(std::floor(seg.length_m / spacing));
    for (long k = 1; k <= steps; ++k) {
      const double s = static_cast<double>(k) * spacing;
      if (s < seg.length_m - 1e-9) at(s);
    }
    at(seg.length_m);
    t0 += seg.duration_s;
  }
  return out;
}

}  // namespace auvplan::generator
