#include "generator/uncovered_region.hpp"

#include <cmath>
#include <list>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/convex_hull_2.h>

namespace auvplan::generator {
namespace {

// Exact constructions: the differences' vertices are intersection points of nearly parallel swath edges.
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

Polygon to_cgal(const Polygon2& polygon) {
  Polygon p;
  for (const Point2& v : polygon) p.push_back(Point(v.x_m, v.y_m));
  if (p.size() >= 3 && p.is_clockwise_oriented()) p.reverse_orientation();
  return p;
}

Polygon2 from_cgal(const Polygon& polygon) {
  Polygon2 out;
  for (const Point& v : polygon.vertices()) out.push_back({CGAL::to_double(v.x()), CGAL::to_double(v.y())});
  return out;
}

double perimeter_m(const Polygon& polygon) {
  double sum = 0.0;
  for (auto e = polygon.edges_begin(); e != polygon.edges_end(); ++e) {
    sum += std::sqrt(CGAL::to_double(e->squared_length()));
  }
  return sum;
}

}  // namespace

Polygon2 swath_rectangle(Point2 a, Point2 b, double half_width_m) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length = std::hypot(dx, dy);
  if (half_width_m <= 0.0 || length <= 0.0) return {};
  const double nx = -dy / length * half_width_m, ny = dx / length * half_width_m;  // to the left
  return {{a.x_m - nx, a.y_m - ny}, {b.x_m - nx, b.y_m - ny}, {b.x_m + nx, b.y_m + ny}, {a.x_m + nx, a.y_m + ny}};
}

UncoveredRegion uncovered_region(const Polygon2& area, const std::vector<Polygon2>& swaths, double min_width_m) {
  UncoveredRegion region;
  const Polygon outline = to_cgal(area);
  region.area_m2 = std::abs(CGAL::to_double(outline.area()));
  CGAL::Polygon_set_2<Kernel> remaining(outline);
  for (const Polygon2& swath : swaths) {
    if (swath.size() >= 3) remaining.difference(to_cgal(swath));
  }
  std::list<PolygonWithHoles> pieces;
  remaining.polygons_with_holes(std::back_inserter(pieces));
  std::vector<Point> hull_input;
  for (const PolygonWithHoles& piece : pieces) {
    double piece_m2 = CGAL::to_double(piece.outer_boundary().area());
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) piece_m2 -= std::abs(CGAL::to_double(h->area()));
    const double mean_width_m = 2.0 * piece_m2 / perimeter_m(piece.outer_boundary());
    if (mean_width_m < min_width_m) continue;
    region.uncovered_m2 += piece_m2;
    region.pieces.push_back(from_cgal(piece.outer_boundary()));
    hull_input.insert(hull_input.end(), piece.outer_boundary().vertices_begin(), piece.outer_boundary().vertices_end());
  }
  std::vector<Point> hull;
  CGAL::convex_hull_2(hull_input.begin(), hull_input.end(), std::back_inserter(hull));
  for (const Point& p : hull) region.hull.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return region;
}

}  // namespace auvplan::generator
