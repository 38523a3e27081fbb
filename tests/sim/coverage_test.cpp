// Coverage by CGAL Boolean operations against analytic areas and against a fine raster.
#include <doctest/doctest.h>

#include <cmath>

#include "model/error.hpp"
#include "sim/coverage.hpp"

namespace {

using namespace auvplan::sim;

Ring rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

double region_area(const std::vector<Region>& regions) {
  double total = 0.0;
  for (const auto& r : regions) {
    total += std::abs(signed_area(r.outer));
    for (const auto& h : r.holes) total -= std::abs(signed_area(h));
  }
  return total;
}

bool inside(const Ring& ring, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2& a = ring[i];
    const Point2& b = ring[j];
    if ((a.y_m > y) != (b.y_m > y) && x < (b.x_m - a.x_m) * (y - a.y_m) / (b.y_m - a.y_m) + a.x_m) in = !in;
  }
  return in;
}

// Fraction of cell centres of a `cell` grid over the area's bounding box inside the area and inside any swath.
double raster_coverage(const Ring& area, const std::vector<Ring>& swaths, double cell) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto& p : area) {
    x0 = std::min(x0, p.x_m), y0 = std::min(y0, p.y_m), x1 = std::max(x1, p.x_m), y1 = std::max(y1, p.y_m);
  }
  long in_area = 0, covered = 0;
  for (double y = y0 + cell / 2; y < y1; y += cell) {
    for (double x = x0 + cell / 2; x < x1; x += cell) {
      if (!inside(area, x, y)) continue;
      ++in_area;
      for (const auto& s : swaths) {
        if (inside(s, x, y)) {
          ++covered;
          break;
        }
      }
    }
  }
  return static_cast<double>(covered) / static_cast<double>(in_area);
}

}  // namespace

TEST_CASE("six legs at sonar-range spacing cover a 600 x 350 m rectangle exactly") {
  const Ring area = rectangle(0, 0, 600, 350);
  std::vector<Ring> swaths;
  for (int i = 0; i < 6; ++i) {
    for (auto& s : straight_swath({50.0 + 100.0 * i, 0.0}, {50.0 + 100.0 * i, 350.0}, SwathParams{50.0, 0.0, 5.0})) {
      swaths.push_back(s);
    }
  }
  const CoverageResult r = compute_coverage(area, swaths);
  CHECK(r.area_m2 == doctest::Approx(210000.0));
  CHECK(r.covered_m2 == doctest::Approx(210000.0));
  CHECK(r.fraction() == doctest::Approx(1.0));
}

TEST_CASE("over a real region (issue 16) only what is to be imaged counts: a hole and a second area") {
  // The 110 m legs of the next case over 600 x 350 m, with a hole over the first gap (x 100-110, y 100-200) and a
  // second, unvisited 100 x 100 m area to the east.
  std::vector<Ring> swaths;
  for (int i = 0; i < 5; ++i) {
    for (auto& s : straight_swath({50.0 + 110.0 * i, -40.0}, {50.0 + 110.0 * i, 390.0}, SwathParams{})) {
      swaths.push_back(s);
    }
  }
  const std::vector<Region> region = {{rectangle(0, 0, 600, 350), {rectangle(100, 100, 110, 200)}},
                                      {rectangle(700, 0, 800, 100), {}}};
  CoverageMap map;
  const CoverageResult r = compute_coverage(region, swaths, &map);
  CHECK(r.area_m2 == doctest::Approx(210000.0 - 1000.0 + 10000.0));
  CHECK(r.covered_m2 == doctest::Approx(175000.0));  // the hole lay in a gap: nothing covered is lost
  CHECK(region_area(map.uncovered) == doctest::Approx(35000.0 - 1000.0 + 10000.0));
  // One piece without holes gives exactly the polygon's numbers.
  const CoverageResult one = compute_coverage(std::vector<Region>{{rectangle(0, 0, 600, 350), {}}}, swaths);
  const CoverageResult polygon = compute_coverage(rectangle(0, 0, 600, 350), swaths);
  CHECK(one.area_m2 == polygon.area_m2);
  CHECK(one.covered_m2 == polygon.covered_m2);
  CHECK_THROWS_AS(compute_coverage(std::vector<Region>{{rectangle(0, 0, 0, 10), {}}}, swaths),
                  auvplan::model::InputError);
}

TEST_CASE("legs 110 m apart leave 10 m gaps: covered area 5 x 100 x 350 m^2, and swaths are clipped to the area") {
  const Ring area = rectangle(0, 0, 600, 350);
  std::vector<Ring> swaths;
  for (int i = 0; i < 5; ++i) {
    // Each leg runs 40 m past both ends of the area: the overhang is not counted.
    for (auto& s : straight_swath({50.0 + 110.0 * i, -40.0}, {50.0 + 110.0 * i, 390.0}, SwathParams{})) {
      swaths.push_back(s);
    }
  }
  CoverageMap map;
  const CoverageResult r = compute_coverage(area, swaths, &map);
  CHECK(r.covered_m2 == doctest::Approx(175000.0));
  CHECK(r.fraction() == doctest::Approx(175000.0 / 210000.0));
  CHECK(map.covered.size() == 5);
  CHECK(map.uncovered.size() == 5);  // four 10 m gaps and the 60 m strip at the east edge
  CHECK(region_area(map.covered) == doctest::Approx(175000.0));
  CHECK(region_area(map.uncovered) == doctest::Approx(35000.0));
}

TEST_CASE("a nadir gap removes a strip under the track; a swath inside the area leaves a hole in the uncovered part") {
  const Ring area = rectangle(0, 0, 400, 300);
  const auto swaths = straight_swath({100.0, 50.0}, {300.0, 50.0}, SwathParams{40.0, 5.0, 5.0});
  REQUIRE(swaths.size() == 2);
  CoverageMap map;
  const CoverageResult r = compute_coverage(area, swaths, &map);
  CHECK(r.covered_m2 == doctest::Approx(2 * 35.0 * 200.0));
  CHECK(region_area(map.uncovered) == doctest::Approx(120000.0 - 14000.0));
  REQUIRE(map.uncovered.size() == 1);
  CHECK(map.uncovered[0].holes.size() == 2);
}

TEST_CASE("oblique, overlapping swaths over an L-shaped area agree with a 0.5 m raster") {
  const Ring area = {{0, 0}, {300, 0}, {300, 120}, {140, 120}, {140, 250}, {0, 250}};  // clockwise is fine too
  std::vector<Ring> swaths;
  const double angle = 0.3;
  for (int i = 0; i < 5; ++i) {
    const double x = -40.0 + 70.0 * i;
    for (auto& s : straight_swath({x, -30.0}, {x + 300.0 * std::sin(angle), -30.0 + 300.0 * std::cos(angle)},
                                  SwathParams{40.0, 3.0, 5.0})) {
      swaths.push_back(s);
    }
  }
  const double exact = compute_coverage(area, swaths).fraction();
  const double raster = raster_coverage(area, swaths, 0.5);
  MESSAGE("CGAL " << exact * 100.0 << " %, raster " << raster * 100.0 << " %");
  CHECK(exact > 0.5);
  CHECK(exact < 0.99);
  CHECK(std::abs(exact - raster) < 0.002);
}

TEST_CASE("a survey area that is not a simple polygon is bad input") {
  const Ring bow_tie = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  CHECK_THROWS_AS(compute_coverage(bow_tie, {}), auvplan::model::InputError);
  CHECK_THROWS_AS(compute_coverage({{0, 0}, {1, 1}}, {}), auvplan::model::InputError);
  CHECK(compute_coverage(rectangle(0, 0, 10, 10), {}).fraction() == 0.0);
}
