#pragma once
// Coverage of a survey area by swaths: area(area ∩ union of swaths) / area(area), computed exactly with CGAL's
// Boolean set operations (CGAL stays inside coverage.cpp). Optionally returns the covered and uncovered regions for
// plots.
#include <vector>

#include "sim/swaths.hpp"

namespace auvplan::sim {

struct Region {
  Ring outer;
  std::vector<Ring> holes;
};

struct CoverageMap {
  std::vector<Region> covered;    // area ∩ swaths
  std::vector<Region> uncovered;  // area minus swaths
};

struct CoverageResult {
  double area_m2 = 0.0;
  double covered_m2 = 0.0;
  double fraction() const { return area_m2 > 0.0 ? covered_m2 / area_m2 : 0.0; }
};

// `area` must be a simple polygon with at least three vertices (either orientation), else model::InputError.
// Swaths that are not simple polygons (a leg whose heading swung more than its sample spacing allows) are replaced by
// the union of the convex hulls of their consecutive quadrilaterals.
CoverageResult compute_coverage(const Ring& area, const std::vector<Ring>& swaths, CoverageMap* map = nullptr);

// The same over a real survey region (issue 16): pieces with holes (an area minus its holes and no-go zones; the
// pieces' interiors disjoint). Each ring must be simple (else model::InputError); area_m2 is the region's.
CoverageResult compute_coverage(const std::vector<Region>& region, const std::vector<Ring>& swaths,
                                CoverageMap* map = nullptr);

// Area of a simple polygon (shoelace), positive when counter-clockwise.
double signed_area(const Ring& ring);

}  // namespace auvplan::sim
