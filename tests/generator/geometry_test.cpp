#include "generator/geometry.hpp"

#include <cmath>
#include <numbers>

#include <doctest/doctest.h>

namespace auvplan::generator {
namespace {

double side(const Polygon2& r, std::size_t i) {
  const Point2 a = r[i], b = r[(i + 1) % r.size()];
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

TEST_CASE("the minimum rectangle of a rotated rectangle with a notch is the rectangle") {
  const double c = std::cos(0.5), s = std::sin(0.5);
  const auto rot = [&](double x, double y) { return Point2{c * x - s * y, s * x + c * y}; };
  const Polygon2 p{rot(0, 0), rot(200, 0), rot(200, 100), rot(100, 60), rot(0, 100)};
  const Polygon2 r = min_area_rectangle(p);
  REQUIRE(r.size() == 4);
  CHECK(polygon_area_m2(r) == doctest::Approx(20000.0));
  CHECK(std::max(side(r, 0), side(r, 1)) == doctest::Approx(200.0));
  CHECK(std::min(side(r, 0), side(r, 1)) == doctest::Approx(100.0));
}

TEST_CASE("self-intersections are found with their edge indices") {
  CHECK(!first_self_intersection({{0, 0}, {10, 0}, {10, 10}, {0, 10}}));
  const auto bowtie = first_self_intersection({{0, 0}, {10, 10}, {10, 0}, {0, 10}});
  REQUIRE(bowtie);
  CHECK(bowtie->first == 0);
  CHECK(bowtie->second == 2);
  CHECK(first_self_intersection({{0, 0}, {10, 0}, {5, 0}, {5, 5}}));    // folds back on itself
  CHECK(first_self_intersection({{0, 0}, {10, 0}, {10, 0}, {0, 10}}));  // repeated vertex
}

TEST_CASE("centroid, containment and distance to the border") {
  const Polygon2 square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Point2 c = centroid(square);
  CHECK(c.x_m == doctest::Approx(5.0));
  CHECK(c.y_m == doctest::Approx(5.0));
  CHECK(distance_to_boundary_m(square, c) == doctest::Approx(5.0));
  CHECK(contains(square, {9, 1}));
  CHECK(!contains(square, {11, 1}));
  // An L shape: area 300, centroid from the two rectangles (10x20 at (5,10), 10x10 at (15,5)).
  const Polygon2 l{{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}};
  const Point2 lc = centroid(l);
  CHECK(lc.x_m == doctest::Approx((200 * 5.0 + 100 * 15.0) / 300.0));
  CHECK(lc.y_m == doctest::Approx((200 * 10.0 + 100 * 5.0) / 300.0));
}

TEST_CASE("the extent along of a polygon's strip across, for legs clipped to their share of a cell") {
  // A right triangle (0,0) (100,0) (0,100): along x, across y; at across y the triangle spans x in [0, 100 - y].
  const Polygon2 triangle{{0, 0}, {100, 0}, {0, 100}};
  const Point2 along{1, 0}, across{0, 1};
  const auto low = strip_extent(triangle, along, across, 20.0, 40.0);
  REQUIRE(low);
  CHECK(low->first == doctest::Approx(0.0));
  CHECK(low->second == doctest::Approx(80.0));  // the strip's widest place, at y = 20
  const auto high = strip_extent(triangle, along, across, 60.0, 80.0);
  REQUIRE(high);
  CHECK(high->second == doctest::Approx(40.0));
  CHECK_FALSE(strip_extent(triangle, along, across, 120.0, 130.0));  // beyond it
  // Turned by 90 degrees (along y, across -x): the same triangle spans y in [0, 100 - x] at x.
  const auto turned = strip_extent(triangle, {0, 1}, {-1, 0}, -30.0, -10.0);
  REQUIRE(turned);
  CHECK(turned->first == doctest::Approx(0.0));
  CHECK(turned->second == doctest::Approx(90.0));
}

}  // namespace
}  // namespace auvplan::generator
