#include "generator/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/centroid.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/intersections.h>
#include <CGAL/min_quadrilateral_2.h>

namespace auvplan::generator {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;
using Triangle = Kernel::Triangle_2;
using Polygon = CGAL::Polygon_2<Kernel>;

Polygon to_cgal(const Polygon2& polygon) {
  Polygon p;
  for (const Point2& v : polygon) p.push_back(Point(v.x_m, v.y_m));
  return p;
}

Point2 from_cgal(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(const Polygon2& polygon) {
  const std::size_t n = polygon.size();
  const auto edge = [&](std::size_t i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    return Segment(Point(a.x_m, a.y_m), Point(b.x_m, b.y_m));
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (edge(i).is_degenerate()) return std::pair{i, (i + 1) % n};
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
      if (!adjacent && CGAL::do_intersect(edge(i), edge(j))) return std::pair{i, j};
    }
  }
  // Adjacent edges meet in one vertex; they overlap when they are collinear and the boundary folds back there.
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t previous = (k + n - 1) % n;
    const Segment a = edge(previous), b = edge(k);
    if (CGAL::collinear(a.source(), a.target(), b.target()) && a.to_vector() * b.to_vector() < 0) {
      return std::pair{std::min(previous, k), std::max(previous, k)};
    }
  }
  if (n >= 3 && !to_cgal(polygon).is_simple()) return std::pair{std::size_t{0}, n - 1};
  return std::nullopt;
}

double polygon_area_m2(const Polygon2& polygon) {
  return std::abs(CGAL::to_double(to_cgal(polygon).area()));
}

std::pair<double, double> extent_along(const Polygon2& ring, Point2 axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Point2& p : ring) {
    const double x = p.x_m * axis.x_m + p.y_m * axis.y_m;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return {lo, hi};
}

double perimeter_m(const Polygon2& ring) {
  double sum = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
    sum += std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  }
  return sum;
}

Polygon2 min_area_rectangle(const Polygon2& polygon) {
  std::vector<Point> points;
  for (const Point2& v : polygon) points.emplace_back(v.x_m, v.y_m);
  std::vector<Point> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  Polygon rectangle;
  CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(rectangle));
  if (rectangle.is_clockwise_oriented()) rectangle.reverse_orientation();
  Polygon2 result;
  for (const Point& p : rectangle) result.push_back(from_cgal(p));
  return result;
}

Polygon2 convex_hull(const std::vector<Point2>& points) {
  std::vector<Point> in, out;
  for (const Point2& p : points) in.emplace_back(p.x_m, p.y_m);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(out));
  Polygon2 hull;
  for (const Point& p : out) hull.push_back(from_cgal(p));
  return hull;
}

Point2 centroid(const Polygon2& polygon) {
  // Fan triangulation with signed areas: the area-weighted mean of triangle centroids (correct for any simple polygon).
  const Point origin(polygon.front().x_m, polygon.front().y_m);
  double total = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const Triangle t(origin, Point(polygon[i].x_m, polygon[i].y_m), Point(polygon[i + 1].x_m, polygon[i + 1].y_m));
    const double a = CGAL::to_double(t.area());
    const Point c = CGAL::centroid(t);
    total += a;
    cx += a * CGAL::to_double(c.x());
    cy += a * CGAL::to_double(c.y());
  }
  return {cx / total, cy / total};
}

bool contains(const Polygon2& polygon, Point2 p) {
  return to_cgal(polygon).bounded_side(Point(p.x_m, p.y_m)) != CGAL::ON_UNBOUNDED_SIDE;
}

double distance_to_boundary_m(const Polygon2& polygon, Point2 p) {
  const Polygon poly = to_cgal(polygon);
  const Point q(p.x_m, p.y_m);
  double best = INFINITY;
  for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e) {
    best = std::min(best, std::sqrt(CGAL::to_double(CGAL::squared_distance(q, *e))));
  }
  return best;
}

double distance_to_polygon_m(const Polygon2& polygon, Point2 p) {
  return contains(polygon, p) ? 0.0 : distance_to_boundary_m(polygon, p);
}

bool strictly_inside(const Polygon2& outer, const Polygon2& inner) {
  const Polygon o = to_cgal(outer), i = to_cgal(inner);
  for (const Point& v : i) {
    if (o.bounded_side(v) != CGAL::ON_BOUNDED_SIDE) return false;
  }
  for (auto a = o.edges_begin(); a != o.edges_end(); ++a) {
    for (auto b = i.edges_begin(); b != i.edges_end(); ++b) {
      if (CGAL::do_intersect(*a, *b)) return false;
    }
  }
  return true;
}

std::optional<std::pair<double, double>> strip_extent(const Polygon2& polygon, Point2 along, Point2 across, double t_lo,
                                                      double t_hi) {
  const auto dot = [](Point2 a, Point2 b) { return a.x_m * b.x_m + a.y_m * b.y_m; };
  std::optional<std::pair<double, double>> out;
  const auto add = [&out](double s) {
    out = out ? std::pair{std::min(out->first, s), std::max(out->second, s)} : std::pair{s, s};
  };
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point2 p = polygon[i], q = polygon[(i + 1) % polygon.size()];
    const double tp = dot(p, across), tq = dot(q, across), sp = dot(p, along), sq = dot(q, along);
    // The edge's part with t in [t_lo, t_hi], as a parameter interval [f0, f1] of p -> q.
    double f0 = 0.0, f1 = 1.0;
    if (std::abs(tq - tp) < 1e-12) {
      if (tp < t_lo || tp > t_hi) continue;
    } else {
      const double fa = (t_lo - tp) / (tq - tp), fb = (t_hi - tp) / (tq - tp);
      f0 = std::max(f0, std::min(fa, fb));
      f1 = std::min(f1, std::max(fa, fb));
      if (f0 > f1) continue;
    }
    add(sp + f0 * (sq - sp));
    add(sp + f1 * (sq - sp));
  }
  return out;
}

}  // namespace auvplan::generator
