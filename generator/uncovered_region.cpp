#include "generator/uncovered_region.hpp"

#include <cmath>

#include "generator/area_decomposition.hpp"
#include "generator/geometry.hpp"

namespace auvplan::generator {

Polygon2 swath_rectangle(Point2 a, Point2 b, double half_width_m) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length = std::hypot(dx, dy);
  if (half_width_m <= 0.0 || length <= 0.0) return {};
  const double nx = -dy / length * half_width_m, ny = dx / length * half_width_m;  // to the left
  return {{a.x_m - nx, a.y_m - ny}, {b.x_m - nx, b.y_m - ny}, {b.x_m + nx, b.y_m + ny}, {a.x_m + nx, a.y_m + ny}};
}

UncoveredRegion uncovered_region(const Polygon2& area, const std::vector<Polygon2>& swaths, double min_width_m) {
  UncoveredRegion region;
  region.area_m2 = polygon_area_m2(area);
  Region imaged;
  for (const Polygon2& swath : swaths) {
    if (swath.size() >= 3) imaged.push_back({swath, {}});
  }
  std::vector<Point2> hull_input;
  // The exact difference (CGAL, in area_region.cpp: the one place of the generator's Boolean set operations).
  for (const SurveyArea& piece : difference_regions({{area, {}}}, imaged)) {
    double piece_m2 = polygon_area_m2(piece.outline);
    for (const Polygon2& hole : piece.holes) piece_m2 -= polygon_area_m2(hole);
    if (2.0 * piece_m2 / perimeter_m(piece.outline) < min_width_m) continue;
    region.uncovered_m2 += piece_m2;
    region.pieces.push_back(piece.outline);
    hull_input.insert(hull_input.end(), piece.outline.begin(), piece.outline.end());
  }
  region.hull = convex_hull(hull_input);
  return region;
}

}  // namespace auvplan::generator
