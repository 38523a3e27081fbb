#pragma once
// Planar geometry of polygons in the local frame (computed with CGAL in geometry.cpp; CGAL stays there).
#include <optional>
#include <utility>

#include "generator/mission.hpp"

namespace auvplan::generator {

// The first pair of non-adjacent edges (indices i < j, edge i runs from vertex i to i+1) that intersect, or
// nullopt when the polygon is simple. Repeated vertices count as intersections.
std::optional<std::pair<std::size_t, std::size_t>> first_self_intersection(const Polygon2& polygon);
double polygon_area_m2(const Polygon2& polygon);  // absolute value
double perimeter_m(const Polygon2& ring);         // closed: the last vertex joins the first
// The least and the greatest coordinate of the ring's vertices along unit `axis`: its extent that way.
std::pair<double, double> extent_along(const Polygon2& ring, Point2 axis);
// The minimum-area enclosing rectangle (CGAL::min_rectangle_2 of the convex hull), counter-clockwise corners.
Polygon2 min_area_rectangle(const Polygon2& polygon);
Point2 centroid(const Polygon2& polygon);  // area centroid
// The convex hull of the points, counter-clockwise (empty for no points).
Polygon2 convex_hull(const std::vector<Point2>& points);
bool contains(const Polygon2& polygon, Point2 p);  // inside or on the boundary
double distance_to_boundary_m(const Polygon2& polygon, Point2 p);
// 0 inside or on the boundary, else the distance to the boundary.
double distance_to_polygon_m(const Polygon2& polygon, Point2 p);
// Whether `inner` lies strictly inside `outer`: every vertex in its interior and no edges meeting.
bool strictly_inside(const Polygon2& outer, const Polygon2& inner);
// The extent along unit `along` of the part of `polygon` whose coordinate along unit `across` lies in [t_lo, t_hi]
// (the interval a leg across at [t_lo, t_hi] must span to image the polygon's strip); nullopt if that part is empty.
std::optional<std::pair<double, double>> strip_extent(const Polygon2& polygon, Point2 along, Point2 across, double t_lo,
                                                      double t_hi);

}  // namespace auvplan::generator
