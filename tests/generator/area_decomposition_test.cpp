// The surveyed region and its cells (issue 16): cells cover the region exactly (checked with CGAL), legs stay in
// their cell's strip and out of obstacles, and the cost picks a leg direction per cell.
#include "generator/area_decomposition.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include <doctest/doctest.h>

#include "generator/mission.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

// The harbour approach: 806 m east by 890 m north, the north-east quarter outside the area.
const Polygon2 kL = {{0, 0}, {806, 0}, {806, 445}, {403, 445}, {403, 890}, {0, 890}};
const Polygon2 kSquare = {{0, 0}, {400, 0}, {400, 400}, {0, 400}};
const Polygon2 kMiddle = {{150, 150}, {250, 150}, {250, 250}, {150, 250}};  // clockwise or not: both are read

Region cells_region(const std::vector<Cell>& cells) {
  Region r;
  for (const Cell& c : cells) r.push_back({c.outline, {}});
  return r;
}

// Cells cover the region and nothing else, without overlapping (their areas add up to the region's).
void check_exact_cover(const Region& region, const std::vector<Cell>& cells) {
  const Region pieces = cells_region(cells);
  CHECK(difference_area_m2(region, pieces) == doctest::Approx(0.0).epsilon(1e-6).scale(1));
  CHECK(difference_area_m2(pieces, region) == doctest::Approx(0.0).epsilon(1e-6).scale(1));
  double sum = 0.0;
  for (const SurveyArea& p : pieces) sum += region_area_m2({p});
  CHECK(sum == doctest::Approx(region_area_m2(region)));
}

TEST_CASE("an L-shaped area is one cell for legs along either of its edge directions") {
  const Region region{{kL, {}}};
  CHECK(region_area_m2(region) == doctest::Approx(806.0 * 890.0 - 403.0 * 445.0));
  for (double heading : {0.0, std::numbers::pi / 2}) {
    const std::vector<Cell> cells = decompose(region.front(), heading);
    REQUIRE(cells.size() == 1);
    CHECK(cells.front().width_m() == doctest::Approx(heading == 0.0 ? 890.0 : 806.0));
    CHECK(cells.front().outline.size() == 6);
    check_exact_cover(region, cells);
  }
  // Legs east-west: a leg in the southern half spans the whole 806 m, one in the northern half 403 m.
  const Cell cell = decompose(region.front(), 0.0).front();
  CHECK(cell.leg_span(100.0, 50.0).second - cell.leg_span(100.0, 50.0).first == doctest::Approx(806.0));
  CHECK(cell.leg_span(700.0, 50.0).second - cell.leg_span(700.0, 50.0).first == doctest::Approx(403.0));
  // A strip across the inner corner is imaged only if the leg spans its wider part.
  CHECK(cell.leg_span(420.0, 50.0).second - cell.leg_span(420.0, 50.0).first == doctest::Approx(806.0));
}

TEST_CASE("a square with a hole in the middle splits into four cells that cover it exactly") {
  const Region region{{kSquare, {kMiddle}}};
  CHECK(region_area_m2(region) == doctest::Approx(400.0 * 400.0 - 100.0 * 100.0));
  const std::vector<Cell> cells = decompose(region.front(), 0.0);
  REQUIRE(cells.size() == 4);  // south of the hole, west, east, north
  CHECK(cells[0].width_m() == doctest::Approx(150.0));
  CHECK(cells[1].width_m() == doctest::Approx(100.0));
  check_exact_cover(region, cells);
  // A slanted sweep over the same region also covers it exactly.
  check_exact_cover(region, decompose(region.front(), 0.3));
}

TEST_CASE("a mission's no-go zone is cut out of the area grown by its clearance") {
  nlohmann::json j = testing::box_mission();
  j["no_go"] = {{{"polygon", {{100, 100}, {200, 100}, {200, 200}, {100, 200}}}, {"clearance_m", 10}}};
  const Mission m = parse_mission(j.dump(), "m.json");
  // 100 x 100 m grown by 10 m with a 16-gon: the square, four 100 x 10 m sides and the 16-gon of apothem 10 m.
  const double grown = 100.0 * 100.0 + 4 * 100.0 * 10.0 + 16 * 10.0 * 10.0 * std::tan(std::numbers::pi / 16);
  CHECK(region_area_m2(grown_no_go(m)) == doctest::Approx(grown));
  const Region region = surveyed_region(m);
  REQUIRE(region.size() == 1);
  CHECK(region.front().holes.size() == 1);
  CHECK(region_area_m2(region) == doctest::Approx(300.0 * 350.0 - grown));
}

TEST_CASE("a no-go zone across the area leaves two pieces; overlapping zones are joined") {
  nlohmann::json j = testing::box_mission();
  j["no_go"] = {{{"polygon", {{-10, 150}, {200, 150}, {200, 200}, {-10, 200}}}},
                {{"polygon", {{150, 140}, {310, 140}, {310, 190}, {150, 190}}}}};
  const Mission m = parse_mission(j.dump(), "m.json");
  const Region region = surveyed_region(m);
  CHECK(region.size() == 2);
  CHECK(region_area_m2(region) == doctest::Approx(300.0 * 350.0 - (200.0 * 50.0 + 150.0 * 50.0 - 50.0 * 40.0)));
}

TEST_CASE("legs span their strip of the cell and their extension stops at an obstacle") {
  const Region region{{kSquare, {kMiddle}}};
  const Cell west = decompose(region.front(), 0.0)[1];  // x 0..150 beside the hole, y 150..250
  const Region obstacle{{kMiddle, {}}};
  const std::vector<CellLeg> legs = cell_legs(west, 2, 20.0, obstacle, 0.0);
  REQUIRE(legs.size() == 2);
  CHECK(legs[0].a.y_m == doctest::Approx(175.0));
  CHECK(legs[0].a.x_m == doctest::Approx(-20.0));  // extended west into open water
  CHECK(legs[0].b.x_m == doctest::Approx(150.0));  // not into the obstacle
  CHECK(legs[1].a.y_m == doctest::Approx(225.0));
  // With a stand-off of a 10 m turning radius the leg stops 10 m before the obstacle.
  const std::vector<CellLeg> clear = cell_legs(west, 2, 20.0, obstacle, 10.0);
  CHECK(clear[0].a.x_m == doctest::Approx(-20.0));
  CHECK(clear[0].b.x_m == doctest::Approx(140.0));
}

TEST_CASE("beside an obstacle the cells get legs along its side, which span their strips") {
  // A 100 m obstacle with chamfered corners in a 400 m square: the cells west and east of it are not monotone
  // north-south (the chamfers), and legs east-west in them run into it.
  const Polygon2 zone = {{160, 150}, {240, 150}, {250, 160}, {250, 240},
                         {240, 250}, {160, 250}, {150, 240}, {150, 160}};
  const Region region{{kSquare, {zone}}};
  const Obstacles obstacles{{{zone, {}}}, 10.0};
  // Legs east-west: the west cell's legs stop 10 m before the obstacle, short of their strips.
  int short_cells = 0;
  for (const Cell& c : decompose(region.front(), 0.0)) {
    const CellCost with = cell_cost(c, 100.0, 10.0, obstacles);
    CHECK(cell_cost(c, 100.0, 10.0).spans_strips);  // without obstacles nothing stops a leg
    short_cells += with.spans_strips ? 0 : 1;
  }
  CHECK(short_cells == 2);
  // With split sweeps offered, one sweep of the square whose lines cross the zone is cheaper by the estimate (the
  // cell planner lays out both and keeps the one that flies less); without them, the cells:
  const Decomposition swept = decompose_by_cost(region, 100.0, 10.0, obstacles);
  CHECK(swept.split);
  REQUIRE(swept.cells.size() == 1);
  CHECK(swept.cells.front().width_m() == doctest::Approx(400.0));
  const Decomposition d = decompose_by_cost(region, 100.0, 10.0, {obstacles.zones, obstacles.stand_off_m, false});
  CHECK_FALSE(d.split);
  CHECK(d.short_cells == 0);
  check_exact_cover(region, d.cells);
  for (const Cell& c : d.cells) {
    CHECK(cell_cost(c, 100.0, 10.0, obstacles).spans_strips);
    // No leg comes into the obstacle's square (sampled every metre).
    for (const CellLeg& leg : cell_legs(c, cell_cost(c, 100.0, 10.0).legs, 0.0, obstacles.zones, 10.0)) {
      for (double f = 0.0; f <= 1.0; f += 1.0 / std::ceil(leg.length_m())) {
        const double x = leg.a.x_m + f * (leg.b.x_m - leg.a.x_m), y = leg.a.y_m + f * (leg.b.y_m - leg.a.y_m);
        CHECK_FALSE((x > 150.0 && x < 250.0 && y > 150.0 && y < 250.0));
      }
    }
  }
}

TEST_CASE("an area with a hole is swept as one cell whose legs run over the hole, when that costs less") {
  // The 400 m square with a 100 m hole: its boustrophedon cells (4, with moves between them) cost more than one sweep
  // of the square, whose legs cross the hole (a hole is only not surveyed; nothing forbids flying over it).
  const Region region{{kSquare, {kMiddle}}};
  REQUIRE(decompose(region.front(), 0.0).size() == 4);
  const Decomposition d = decompose_by_cost(region, 100.0, 10.0);
  REQUIRE(d.cells.size() == 1);
  const Cell& sweep = d.cells.front();
  CHECK(sweep.width_m() == doctest::Approx(400.0));
  CHECK(difference_area_m2(region, cells_region(d.cells)) == doctest::Approx(0.0).scale(1));  // covers the region
  // Its legs span the square at every across position (4 legs at spacing 100: 4 x 400 m and 3 turns).
  const std::vector<CellLeg> legs = cell_legs(sweep, 4, 0.0, {}, 0.0);
  for (const CellLeg& leg : legs) CHECK(leg.length_m() == doctest::Approx(400.0));
  CHECK(d.track_m == doctest::Approx(cell_cost(sweep, 100.0, 10.0).track_m));
  // A no-go zone in the middle instead: the sweep's lines that cross it are split there (the cell planner's
  // split_at_zones, with headland passes beside the zone), costed with two passes: still cheaper than the 4 cells.
  const Decomposition with_zone = decompose_by_cost(region, 100.0, 10.0, {{{kMiddle, {}}}, 10.0});
  REQUIRE(with_zone.cells.size() == 1);
  CHECK(with_zone.cells.front().width_m() == doctest::Approx(400.0));
}

TEST_CASE("zone_free_lines: lines at most the gap apart, none across a zone") {
  // The 400 m square as one cell, legs east-west (across: north), the 100 m zone kMiddle (north 150-250).
  const std::vector<Cell> cells = decompose(SurveyArea{kSquare, {}}, 0.0);
  REQUIRE(cells.size() == 1);
  const Obstacles zone{{{kMiddle, {}}}, 10.0};
  // Equidistant at spacing 100 m, the lines at 50, 150, 250, 350: two on the zone's edges, one meets it at 150.
  CHECK_FALSE(legs_span_strips(cells.front(), 4, zone));
  // A 120 m gap: 60, then 180 (inside 149-251) moved down to 149, then 269, then 389 capped at 340 (the edge).
  const std::optional<std::vector<double>> lines = zone_free_lines(cells.front(), 120.0, zone, 6);
  REQUIRE(lines);
  REQUIRE(lines->size() == 4);
  CHECK((*lines)[0] == doctest::Approx(60.0));
  CHECK((*lines)[1] == doctest::Approx(149.0));
  CHECK((*lines)[2] == doctest::Approx(269.0));
  CHECK((*lines)[3] == doctest::Approx(340.0));
  bool spans = false;
  const std::vector<CellLeg> legs = cell_legs_on(cells.front(), *lines, 0.0, zone.zones, 10.0, &spans);
  CHECK(spans);
  for (const CellLeg& leg : legs) CHECK(leg.length_m() == doctest::Approx(400.0));
  // A zone wider than the gap leaves no room: 100 m gaps cannot pass a 102 m forbidden band.
  CHECK_FALSE(zone_free_lines(cells.front(), 100.0, zone, 10));
}

TEST_CASE("the cost chooses the leg direction with the fewer turns") {
  // 1000 m east by 200 m north: legs east-west need 2 legs of spacing 100 m, north-south 10.
  const Region region{{{{0, 0}, {1000, 0}, {1000, 200}, {0, 200}}, {}}};
  const Decomposition d = decompose_by_cost(region, 100.0, 10.0);
  REQUIRE(d.cells.size() == 1);
  CHECK(std::abs(std::sin(d.cells.front().heading_rad)) == doctest::Approx(0.0).scale(1));
  CHECK(cell_cost(d.cells.front(), 100.0, 10.0).legs == 2);
}

TEST_CASE("the L-shaped area's cells fly less track than its bounding rectangle") {
  const Region region{{kL, {}}};
  const double spacing = 100.0, radius = 10.0;
  const Decomposition d = decompose_by_cost(region, spacing, radius);
  check_exact_cover(region, d.cells);
  // The bounding rectangle (legs north-south along its longer edge): 9 legs of 890 m and 8 turns.
  const Cell rectangle =
      decompose(SurveyArea{{{0, 0}, {806, 0}, {806, 890}, {0, 890}}, {}}, std::numbers::pi / 2).front();
  const CellCost box = cell_cost(rectangle, spacing, radius);
  CHECK(box.legs == 9);
  CHECK(box.track_m == doctest::Approx(8817.77).epsilon(1e-5));
  REQUIRE(d.cells.size() == 1);
  CHECK(d.track_m == doctest::Approx(6856.20).epsilon(1e-5));  // 0.778 of the rectangle's
  CHECK(d.track_m < 0.8 * box.track_m);
}

}  // namespace
}  // namespace auvplan::generator
