#include "planner/system/coverage_check.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>

namespace auvplan::system {

namespace {
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

Polygon to_cgal(const generator::Polygon2& p) {
  Polygon out;
  for (const auto& v : p) out.push_back(Kernel::Point_2(v.x_m, v.y_m));
  if (out.is_clockwise_oriented()) out.reverse_orientation();
  return out;
}

double area_of(const PolygonSet& set) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  double a = 0.0;
  for (const auto& p : parts) {
    a += CGAL::to_double(p.outer_boundary().area());
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += CGAL::to_double(h->area());  // holes are negative
  }
  return a;
}
}  // namespace

CoverageCheck check_coverage(const generator::Polygon2& area, const Realisation& r) {
  CoverageCheck c;
  const auto& L = r.layout;
  for (const RealisedLeg& leg : r.legs) {
    if (!leg.surveyed || leg.band_m <= 0.0) continue;
    const double lo = leg.across_m - leg.band_m / 2.0, hi = leg.across_m + leg.band_m / 2.0;
    c.swaths.push_back({L.leg_point(0.0, lo), L.leg_point(L.leg_length_m, lo), L.leg_point(L.leg_length_m, hi),
                        L.leg_point(0.0, hi)});
  }
  const Polygon target = to_cgal(area);
  c.area_m2 = std::abs(CGAL::to_double(target.area()));
  PolygonSet uncovered(target);
  for (const auto& s : c.swaths) uncovered.difference(to_cgal(s));
  c.uncovered_m2 = area_of(uncovered);
  c.covered = c.uncovered_m2 < 1e-6;
  return c;
}

}  // namespace auvplan::system
