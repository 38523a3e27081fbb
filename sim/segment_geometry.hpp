#pragma once
// Geometry of one path segment as the tracker needs it: the point, tangent and depth at a distance along it, and the
// projection of a point onto it. Straight: start to end. Arc and Helix: a circle about the centre, counter-clockwise
// for a positive signed radius; a helix's horizontal length can exceed one turn. SurfaceHold: a point.
#include "generator/path.hpp"

namespace auvplan::sim {

struct SegmentPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double depth_m = 0.0;
  double heading_rad = 0.0;  // tangent
};

// Horizontal length from the geometry (straight: distance; circle: the segment's length_m).
double segment_length(const generator::PathSegment& segment);
// The point at distance s along the segment (s clamped to [0, length]). With `clamp` false a circle's point is taken
// at any s (going round again; the depth still clamps), as for a helix's extra turn.
SegmentPoint segment_point(const generator::PathSegment& segment, double s_m, bool clamp = true);
// Distance along the segment of the point closest to (x, y). On a circle, of the candidates one turn apart the one
// closest to `hint_m` (the tracker's previous progress), so a helix is followed turn by turn; it may fall outside
// [0, length] by less than one turn so that the caller sees the vehicle has passed an end.
double segment_project(const generator::PathSegment& segment, double x_m, double y_m, double hint_m);
// Curvature (1/m, positive turning left) for arcs and helices, 0 otherwise.
double segment_curvature(const generator::PathSegment& segment);

}  // namespace auvplan::sim
