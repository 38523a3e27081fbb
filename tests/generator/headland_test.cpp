// Headland passes (issue 16): the strip corners that legs stopped before an oblique no-go zone leave, and the passes
// along the zone's edges that image them without coming nearer the zone than their offset.
#include "generator/headland.hpp"

#include <cmath>

#include <doctest/doctest.h>

#include "generator/geometry.hpp"
#include "generator/uncovered_region.hpp"

namespace auvplan::generator {
namespace {

const Polygon2 kSquare{{0.0, 0.0}, {400.0, 0.0}, {400.0, 300.0}, {0.0, 300.0}};
// A diamond: every edge at 45 degrees to the north-south legs.
const Polygon2 kDiamond{{200.0, 100.0}, {250.0, 150.0}, {200.0, 200.0}, {150.0, 150.0}};
constexpr double kStandOffM = 15.0;

// North-south legs 50 m apart (strips of 25 m to each side), each stopped 15 m before the diamond along its line.
std::vector<Polygon2> stopped_strips() {
  std::vector<Polygon2> strips;
  for (double x = 25.0; x < 400.0; x += 50.0) {
    const double d = std::abs(x - 200.0);
    if (d >= 50.0) {
      strips.push_back(swath_rectangle({x, 0.0}, {x, 300.0}, 25.0));
      continue;
    }
    const double bottom = 150.0 - (50.0 - d), top = 150.0 + (50.0 - d);  // the diamond on the leg's line
    strips.push_back(swath_rectangle({x, 0.0}, {x, bottom - kStandOffM}, 25.0));
    strips.push_back(swath_rectangle({x, top + kStandOffM}, {x, 300.0}, 25.0));
  }
  return strips;
}

Region square_minus_diamond() {
  return difference_regions({SurveyArea{kSquare, {}}}, {SurveyArea{kDiamond, {}}});
}

double area_of(const Region& r) {
  return r.empty() ? 0.0 : region_area_m2(r);
}

}  // namespace

TEST_CASE("unimaged_region: the four strip corners beside an oblique zone; nothing when the strips span the region") {
  const Region region = square_minus_diamond();
  // Each of the strips x in [150, 200] and [200, 250] leaves, below and above the diamond, the triangle between its
  // leg's end (15 m before the zone at x = 175 / 225) and the zone's edge: legs of 40 m, 800 m^2 each (two pieces:
  // the west and the east pair meet at the diamond's west and east corners).
  const Region left = unimaged_region(region, stopped_strips());
  CHECK(left.size() == 2);
  CHECK(area_of(left) == doctest::Approx(3200.0));
  std::vector<Polygon2> full;
  for (double x = 25.0; x < 400.0; x += 50.0) full.push_back(swath_rectangle({x, 0.0}, {x, 300.0}, 25.0));
  CHECK(unimaged_region(region, full).empty());
}

TEST_CASE("headland_legs: one pass along each edge of the diamond images every corner, clear of the zone") {
  const Region region = square_minus_diamond();
  const Region zones{SurveyArea{kDiamond, {}}};
  const Region left = unimaged_region(region, stopped_strips());
  HeadlandParameters p;
  p.offsets_m = {31.0, 15.0};
  p.half_band_m = 40.0;
  p.min_length_m = 30.0;
  const std::vector<HeadlandLeg> legs = headland_legs(left, zones, {kSquare}, p);
  REQUIRE(legs.size() == 4);
  std::vector<Polygon2> all = stopped_strips();
  for (const HeadlandLeg& h : legs) {
    const CellLeg& l = h.leg;
    CAPTURE(l.a.x_m);
    CAPTURE(l.a.y_m);
    CAPTURE(l.b.x_m);
    CAPTURE(l.b.y_m);
    // Along an edge (45 degrees), at the larger offset (the corners lie within 28.3 m of their edge), clipped to what
    // it images: under half of its clear line through the square.
    CHECK(std::abs(std::abs(l.b.x_m - l.a.x_m) - std::abs(l.b.y_m - l.a.y_m)) < 1e-6);
    CHECK(l.length_m() >= 30.0);
    CHECK(l.length_m() < 0.5 * (l.length_m() + h.run_a_m + h.run_b_m));
    CHECK(h.run_a_m >= 0.0);
    CHECK(h.run_b_m >= 0.0);
    // Every point of the leg and of its runs: at its offset from the zone or further (the line is sampled every
    // metre: at most half a metre less between samples), inside the area.
    const Point2 u{(l.b.x_m - l.a.x_m) / l.length_m(), (l.b.y_m - l.a.y_m) / l.length_m()};
    for (double s = -h.run_a_m; s <= l.length_m() + h.run_b_m; s += 0.1) {
      const Point2 q{l.a.x_m + s * u.x_m, l.a.y_m + s * u.y_m};
      CHECK(distance_to_polygon_m(kDiamond, q) >= 30.5);
      CHECK(contains(kSquare, q));
    }
    all.push_back(swath_rectangle(l.a, l.b, p.half_band_m));
  }
  CHECK(unimaged_region(region, all).empty());
}

TEST_CASE("headland_legs: no pass where nothing is unimaged, none without zones, none whose swath misses the zone") {
  const Region zones{SurveyArea{kDiamond, {}}};
  HeadlandParameters p;
  p.offsets_m = {31.0, 15.0};
  p.half_band_m = 40.0;
  CHECK(headland_legs({}, zones, {kSquare}, p).empty());
  const Region left = unimaged_region(square_minus_diamond(), stopped_strips());
  CHECK(headland_legs(left, {}, {kSquare}, p).empty());
  // A swath narrower than every offset would not reach the zone's edge: no line is tried.
  p.half_band_m = 14.0;
  CHECK(headland_legs(left, zones, {kSquare}, p).empty());
  // One pass at most: one corner imaged (and what its swath reaches of the next), the rest left.
  p.half_band_m = 40.0;
  p.max_legs = 1;
  const std::vector<HeadlandLeg> one = headland_legs(left, zones, {kSquare}, p);
  REQUIRE(one.size() == 1);
  std::vector<Polygon2> all = stopped_strips();
  all.push_back(swath_rectangle(one.front().leg.a, one.front().leg.b, p.half_band_m));
  const double still = area_of(unimaged_region(square_minus_diamond(), all));
  CHECK(still >= 1600.0);
  CHECK(still < 3200.0);
}

}  // namespace auvplan::generator
