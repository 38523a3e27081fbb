#include "sim/coverage.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <iterator>

#include "model/error.hpp"

namespace auvplan::sim {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

Polygon to_polygon(const Ring& ring) {
  Polygon p;
  for (const auto& v : ring) {
    if (p.is_empty() || p.container().back() != Kernel::Point_2(v.x_m, v.y_m))
      p.push_back(Kernel::Point_2(v.x_m, v.y_m));
  }
  if (p.size() > 1 && p.container().front() == p.container().back()) p.container().pop_back();
  return p;
}

Ring to_ring(const Polygon& p) {
  Ring ring;
  ring.reserve(p.size());
  for (auto it = p.vertices_begin(); it != p.vertices_end(); ++it) {
    ring.push_back({CGAL::to_double(it->x()), CGAL::to_double(it->y())});
  }
  return ring;
}

// Adds the swath as CGAL polygons, counter-clockwise; a non-simple strip falls back to hulls of its quadrilaterals.
void add_swath(const Ring& swath, std::vector<Polygon>& out) {
  Polygon p = to_polygon(swath);
  if (p.size() < 3) return;
  if (p.is_simple()) {
    if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
    if (p.orientation() == CGAL::COUNTERCLOCKWISE) out.push_back(std::move(p));
    return;
  }
  // The strip is forward along one edge and back along the other: quad i joins points i, i+1 of both edges.
  const std::size_t n = swath.size() / 2;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::vector<Kernel::Point_2> corners{{swath[i].x_m, swath[i].y_m},
                                               {swath[i + 1].x_m, swath[i + 1].y_m},
                                               {swath[2 * n - 2 - i].x_m, swath[2 * n - 2 - i].y_m},
                                               {swath[2 * n - 1 - i].x_m, swath[2 * n - 1 - i].y_m}};
    std::vector<Kernel::Point_2> hull;
    CGAL::convex_hull_2(corners.begin(), corners.end(), std::back_inserter(hull));
    if (hull.size() >= 3) out.emplace_back(hull.begin(), hull.end());
  }
}

double area_of(const PolygonSet& set, std::vector<Region>* regions) {
  std::vector<PolygonWithHoles> parts;
  set.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT total = 0;
  for (const auto& part : parts) {
    total += part.outer_boundary().area();
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) total += h->area();  // holes are clockwise
    if (regions) {
      Region r;
      r.outer = to_ring(part.outer_boundary());
      for (auto h = part.holes_begin(); h != part.holes_end(); ++h) r.holes.push_back(to_ring(*h));
      regions->push_back(std::move(r));
    }
  }
  return CGAL::to_double(total);
}

}  // namespace

double signed_area(const Ring& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2& a = ring[i];
    const Point2& b = ring[(i + 1) % ring.size()];
    twice += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  return 0.5 * twice;
}

namespace {

Polygon simple_ccw(const Ring& ring) {
  Polygon p = to_polygon(ring);
  if (p.size() < 3 || !p.is_simple() || p.orientation() == CGAL::COLLINEAR) {
    throw model::InputError("coverage: the survey area must be a simple polygon with at least three corners");
  }
  if (p.orientation() == CGAL::CLOCKWISE) p.reverse_orientation();
  return p;
}

CoverageResult coverage_of(const PolygonSet& boundary, const Kernel::FT& area, const std::vector<Ring>& swaths,
                           CoverageMap* map) {
  std::vector<Polygon> pieces;
  for (const auto& swath : swaths) add_swath(swath, pieces);
  PolygonSet imaged;
  imaged.join(pieces.begin(), pieces.end());

  PolygonSet covered(imaged);
  covered.intersection(boundary);

  CoverageResult result;
  result.area_m2 = CGAL::to_double(area);
  result.covered_m2 = area_of(covered, map ? &map->covered : nullptr);
  if (map) {
    PolygonSet uncovered(boundary);
    uncovered.difference(imaged);
    area_of(uncovered, &map->uncovered);
  }
  return result;
}

}  // namespace

CoverageResult compute_coverage(const Ring& area, const std::vector<Ring>& swaths, CoverageMap* map) {
  const Polygon boundary = simple_ccw(area);
  return coverage_of(PolygonSet(boundary), boundary.area(), swaths, map);
}

CoverageResult compute_coverage(const std::vector<Region>& region, const std::vector<Ring>& swaths, CoverageMap* map) {
  PolygonSet boundary;
  for (const Region& piece : region) {
    PolygonSet p(simple_ccw(piece.outer));
    for (const Ring& hole : piece.holes) p.difference(simple_ccw(hole));
    boundary.join(p);
  }
  std::vector<PolygonWithHoles> parts;
  boundary.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT area = 0;
  for (const auto& part : parts) {
    area += part.outer_boundary().area();
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) area += h->area();  // holes are clockwise
  }
  return coverage_of(boundary, area, swaths, map);
}

}  // namespace auvplan::sim
