#include "generator/uncovered_region.hpp"

#include <cmath>
#include <utility>

#include "generator/geometry.hpp"

namespace auvplan::generator {

Polygon2 swath_rectangle(Point2 a, Point2 b, double half_width_m) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length = std::hypot(dx, dy);
  if (half_width_m <= 0.0 || length <= 0.0) return {};
  const double nx = -dy / length * half_width_m, ny = dx / length * half_width_m;  // to the left
  return {{a.x_m - nx, a.y_m - ny}, {b.x_m - nx, b.y_m - ny}, {b.x_m + nx, b.y_m + ny}, {a.x_m + nx, a.y_m + ny}};
}

double piece_area_m2(const SurveyArea& piece) {
  double a = polygon_area_m2(piece.outline);
  for (const Polygon2& h : piece.holes) a -= polygon_area_m2(h);
  return a;
}

namespace {

// The pieces of `region` that no strip images, less those of a mean width below min_width_m or an area below
// min_area_m2. The exact difference (CGAL, in area_region.cpp: the one place of the generator's Boolean set
// operations).
Region unimaged_pieces(const Region& region, const std::vector<Polygon2>& strips, double min_width_m,
                       double min_area_m2) {
  Region imaged;
  for (const Polygon2& s : strips) {
    if (s.size() >= 3) imaged.push_back({s, {}});
  }
  Region out;
  for (SurveyArea& piece : difference_regions(region, imaged)) {
    const double area = piece_area_m2(piece);
    if (area < min_area_m2 || 2.0 * area / perimeter_m(piece.outline) < min_width_m) continue;
    out.push_back(std::move(piece));
  }
  return out;
}

}  // namespace

Region unimaged_region(const Region& region, const std::vector<Polygon2>& strips, double min_width_m) {
  return unimaged_pieces(region, strips, min_width_m, min_width_m * min_width_m);
}

UncoveredRegion uncovered_region(const Polygon2& area, const std::vector<Polygon2>& swaths, double min_width_m) {
  UncoveredRegion region;
  region.area_m2 = polygon_area_m2(area);
  std::vector<Point2> hull_input;
  for (const SurveyArea& piece : unimaged_pieces({{area, {}}}, swaths, min_width_m, 0.0)) {
    const double piece_m2 = piece_area_m2(piece);
    region.uncovered_m2 += piece_m2;
    region.pieces.push_back(piece.outline);
    hull_input.insert(hull_input.end(), piece.outline.begin(), piece.outline.end());
  }
  region.hull = convex_hull(hull_input);
  return region;
}

}  // namespace auvplan::generator
