#pragma once
// What of a survey area the swaths imaged so far leave uncovered (the exact difference of area_decomposition.hpp):
// the re-plan of `auvplan dispatch --replan` surveys it.
#include <vector>

#include "generator/area_decomposition.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

// The rectangle a straight leg images, its across-track half width reduced by the position uncertainty it was flown
// with (eq. 4-1): from `a` to `b`, `half_width_m` to each side. Empty when half_width_m <= 0 or a == b.
Polygon2 swath_rectangle(Point2 a, Point2 b, double half_width_m);

struct UncoveredRegion {
  std::vector<Polygon2> pieces;  // the area minus the swaths, without slivers (outer boundaries, holes filled)
  double uncovered_m2 = 0.0;     // their area
  double area_m2 = 0.0;          // the survey area's
  Polygon2 hull;                 // the pieces' convex hull (empty with no pieces): one polygon to re-plan over
};

// The area minus the union of the swaths. Pieces whose mean width (2 x area / perimeter) is below min_width_m are
// slivers a swath's edge left along its neighbour's, not ground to survey again, and are dropped.
UncoveredRegion uncovered_region(const Polygon2& area, const std::vector<Polygon2>& swaths, double min_width_m);

// The part of the region that no strip images (exact, CGAL), without slivers (pieces whose mean width, 2 x area /
// perimeter, is below min_width_m, or whose area is below its square: rounding between strips that touch).
Region unimaged_region(const Region& region, const std::vector<Polygon2>& strips, double min_width_m = 0.01);

// A piece's area: its outline's less its holes'.
double piece_area_m2(const SurveyArea& piece);

}  // namespace auvplan::generator
