// The exact part of area_decomposition.hpp: Boolean set operations and Minkowski growth with CGAL's exact kernel.
#include <cmath>
#include <numbers>
#include <vector>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include "generator/area_decomposition.hpp"

namespace auvplan::generator {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

constexpr int kGrowthSides = 16;

Polygon to_exact(const Polygon2& ring) {
  Polygon p;
  for (const Point2& v : ring) p.push_back(Point(v.x_m, v.y_m));
  if (p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

Polygon2 to_ring(const Polygon& p) {
  Polygon2 ring;
  for (const Point& v : p) ring.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
  return ring;
}

PolygonSet to_set(const Region& region) {
  PolygonSet set;
  for (const SurveyArea& piece : region) {
    PolygonSet p(to_exact(piece.outline));
    for (const Polygon2& hole : piece.holes) p.difference(to_exact(hole));
    set.join(p);
  }
  return set;
}

Region to_region(const PolygonSet& set) {
  std::vector<PolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  Region region;
  for (const PolygonWithHoles& p : pieces) {
    SurveyArea piece{to_ring(p.outer_boundary()), {}};
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) piece.holes.push_back(to_ring(*h));
    region.push_back(std::move(piece));
  }
  return region;
}

Kernel::FT set_area(const PolygonSet& set) {
  std::vector<PolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  Kernel::FT a = 0;
  for (const PolygonWithHoles& p : pieces) {
    a += p.outer_boundary().area();
    for (auto h = p.holes_begin(); h != p.holes_end(); ++h) a += h->area();  // holes are clockwise: negative
  }
  return a;
}

// The zone grown by `clearance`: the zone joined with every edge swept by the 16-gon (the convex hull of the
// 16-gon at both ends), which is the zone's Minkowski sum with the 16-gon.
PolygonSet grow(const Polygon2& zone, double clearance) {
  PolygonSet set(to_exact(zone));
  if (clearance <= 0.0) return set;
  const double radius = clearance / std::cos(std::numbers::pi / kGrowthSides);
  for (std::size_t i = 0; i < zone.size(); ++i) {
    const Point2 a = zone[i], b = zone[(i + 1) % zone.size()];
    std::vector<Point> points;
    for (int k = 0; k < kGrowthSides; ++k) {
      const double angle = 2.0 * std::numbers::pi * (k + 0.5) / kGrowthSides;
      const double dx = radius * std::cos(angle), dy = radius * std::sin(angle);
      points.emplace_back(a.x_m + dx, a.y_m + dy);
      points.emplace_back(b.x_m + dx, b.y_m + dy);
    }
    Polygon hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    set.join(hull);
  }
  return set;
}

PolygonSet grown_set(const Mission& m) {
  PolygonSet set;
  for (const NoGoZone& z : m.no_go) set.join(grow(z.polygon, z.clearance_m));
  return set;
}

}  // namespace

Region grown_no_go(const Mission& m) {
  return to_region(grown_set(m));
}

Region surveyed_region(const Mission& m) {
  PolygonSet set = to_set(m.areas);
  set.difference(grown_set(m));
  return to_region(set);
}

double region_area_m2(const Region& region) {
  return CGAL::to_double(set_area(to_set(region)));
}

double difference_area_m2(const Region& a, const Region& b) {
  PolygonSet set = to_set(a);
  set.difference(to_set(b));
  return CGAL::to_double(set_area(set));
}

Region difference_regions(const Region& a, const Region& b) {
  PolygonSet set = to_set(a);
  set.difference(to_set(b));
  return to_region(set);
}

Region intersect_regions(const Region& a, const Region& b) {
  PolygonSet set = to_set(a);
  set.intersection(to_set(b));
  return to_region(set);
}

Region join_regions(const Region& a, const Region& b) {
  PolygonSet set = to_set(a);
  set.join(to_set(b));
  return to_region(set);
}

}  // namespace auvplan::generator
