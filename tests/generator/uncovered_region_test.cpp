// What the imaged swaths leave of an area: the region `dispatch --replan` plans again.
#include <doctest/doctest.h>

#include "generator/geometry.hpp"
#include "generator/uncovered_region.hpp"

namespace {

using namespace auvplan::generator;

const Polygon2 kArea{{0.0, 0.0}, {400.0, 0.0}, {400.0, 300.0}, {0.0, 300.0}};

// A north-going leg at x across the whole area (run-in and run-out beyond its edges).
Polygon2 leg_at(double x, double half_width_m) {
  return swath_rectangle({x, -30.0}, {x, 330.0}, half_width_m);
}

}  // namespace

TEST_CASE("swath_rectangle: the leg's rectangle, half_width to each side; nothing for a point or no width") {
  const Polygon2 r = swath_rectangle({0.0, 0.0}, {0.0, 100.0}, 40.0);
  REQUIRE(r.size() == 4);
  CHECK(polygon_area_m2(r) == doctest::Approx(8000.0));
  CHECK(contains(r, {-39.0, 50.0}));
  CHECK(contains(r, {39.0, 99.0}));
  CHECK_FALSE(contains(r, {41.0, 50.0}));
  CHECK(swath_rectangle({1.0, 1.0}, {1.0, 1.0}, 40.0).empty());
  CHECK(swath_rectangle({0.0, 0.0}, {0.0, 100.0}, 0.0).empty());
}

TEST_CASE("uncovered_region: the strip the flown legs leave, its area and its hull") {
  SUBCASE("nothing flown: the whole area") {
    const UncoveredRegion r = uncovered_region(kArea, {}, 1.0);
    CHECK(r.area_m2 == doctest::Approx(120000.0));
    CHECK(r.uncovered_m2 == doctest::Approx(120000.0));
    REQUIRE(r.pieces.size() == 1);
    CHECK(polygon_area_m2(r.hull) == doctest::Approx(120000.0));
  }
  SUBCASE("two legs from the west edge, 45 m to each side: the strip east of x = 180") {
    const UncoveredRegion r = uncovered_region(kArea, {leg_at(45.0, 45.0), leg_at(135.0, 45.0)}, 1.0);
    CHECK(r.uncovered_m2 == doctest::Approx(220.0 * 300.0));
    REQUIRE(r.pieces.size() == 1);
    CHECK(polygon_area_m2(r.hull) == doctest::Approx(220.0 * 300.0));
    CHECK(contains(r.hull, {181.0, 150.0}));
    CHECK_FALSE(contains(r.hull, {179.0, 150.0}));
  }
  SUBCASE("a leg missed in the middle: two strips, the hull spans both") {
    const UncoveredRegion r =
        uncovered_region(kArea, {leg_at(45.0, 45.0), leg_at(225.0, 45.0), leg_at(355.0, 45.0)}, 1.0);
    CHECK(r.uncovered_m2 == doctest::Approx((180.0 - 90.0) * 300.0 + (310.0 - 270.0) * 300.0));
    CHECK(r.pieces.size() == 2);
    CHECK(polygon_area_m2(r.hull) == doctest::Approx((310.0 - 90.0) * 300.0));
  }
  SUBCASE("a gap of 0.4 m between two swaths is a sliver, dropped; 2 m is not") {
    const UncoveredRegion sliver = uncovered_region(kArea,
                                                    {swath_rectangle({100.0, -30.0}, {100.0, 330.0}, 100.0),
                                                     swath_rectangle({300.4, -30.0}, {300.4, 330.0}, 100.0)},
                                                    1.0);
    CHECK(sliver.pieces.empty());
    CHECK(sliver.uncovered_m2 == 0.0);
    CHECK(sliver.hull.empty());
    const UncoveredRegion gap = uncovered_region(kArea,
                                                 {swath_rectangle({100.0, -30.0}, {100.0, 330.0}, 100.0),
                                                  swath_rectangle({302.0, -30.0}, {302.0, 330.0}, 100.0)},
                                                 1.0);
    REQUIRE(gap.pieces.size() == 1);
    CHECK(gap.uncovered_m2 == doctest::Approx(2.0 * 300.0));
  }
  SUBCASE("a clockwise area reads the same") {
    const Polygon2 clockwise(kArea.rbegin(), kArea.rend());
    CHECK(uncovered_region(clockwise, {leg_at(45.0, 45.0)}, 1.0).uncovered_m2 == doctest::Approx(310.0 * 300.0));
  }
}
