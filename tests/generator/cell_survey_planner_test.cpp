// The survey planner over cells (issue 16): legs of an L-shaped area, of an area with a no-go zone, and of two
// areas, their counts, lengths and widths, and that no leg (with the extension the path planner flies) enters a
// grown no-go zone.
#include "generator/cell_survey_planner.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <doctest/doctest.h>

#include "generator/area_decomposition.hpp"
#include "generator/geometry.hpp"
#include "generator/headland.hpp"
#include "generator/path_planner.hpp"
#include "generator/problem_generator.hpp"
#include "generator/rounding.hpp"
#include "generator/uncovered_region.hpp"
#include "test_missions.hpp"

namespace auvplan::generator {
namespace {

nlohmann::json l_mission() {
  nlohmann::json j = testing::box_mission();
  j["area"]["polygon"] = {{0, 0}, {806, 0}, {806, 445}, {403, 445}, {403, 890}, {0, 890}};
  j["start"]["position"] = {-40, -40};
  j["sonar"]["range_per_side_m"] = 75;
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["generator"]["decomposition"] = "cells";
  return j;
}

double leg_length(const SurveyLayout& l, const Leg& leg) {
  const Point2 a = l.find_waypoint(leg.a)->position, b = l.find_waypoint(leg.b)->position;
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

// Whether the segment a-b passes through the inside of a polygon (sampled every metre).
bool enters(const Region& zones, Point2 a, Point2 b) {
  const double length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  for (double s = 0.0; s <= length; s += 1.0) {
    const Point2 p{a.x_m + (b.x_m - a.x_m) * s / length, a.y_m + (b.y_m - a.y_m) * s / length};
    for (const SurveyArea& z : zones) {
      if (contains(z.outline, p) && distance_to_boundary_m(z.outline, p) > 1e-6) return true;
    }
  }
  return false;
}

TEST_CASE("an L-shaped area is one cell whose legs are clipped to it") {
  const Mission m = parse_mission(l_mission().dump(), "l.json");
  LegCount count;
  const SurveyLayout layout = plan_cell_survey(m, &count);
  REQUIRE(layout.cells.size() == 1);
  CHECK(count.assumed_fixes == 0);
  CHECK(layout.legs.size() == static_cast<std::size_t>(count.legs));
  // Legs north-south (the cost's choice at the spacing the uncertainty leaves: 6 legs across 806 m, 7 across 890 m).
  CHECK(std::abs(std::cos(layout.cells[0].heading_rad)) == doctest::Approx(0.0).scale(1));
  CHECK(layout.legs.size() == 6);
  CHECK(layout.area_width_m == doctest::Approx(806.0));
  CHECK(layout.leg_length_m == doctest::Approx(890.0));  // the western legs span the whole height
  double total = 0.0;
  int short_legs = 0;
  for (const Leg& leg : layout.legs) {
    total += leg_length(layout, leg);
    short_legs += leg_length(layout, leg) < 500.0 ? 1 : 0;
  }
  CHECK(short_legs == 3);  // east of x = 403 (3 strips of 134.33 m) the legs span the southern 445 m only
  CHECK(total == doctest::Approx(3 * 890.0 + 3 * 445.0));
  for (const Leg& leg : layout.legs) {  // each leg carries its own length and growth (0.004 per m)
    CHECK(leg.length_m == doctest::Approx(leg_length(layout, leg)));
    CHECK(leg.uncertainty_m == doctest::Approx(0.004 * leg_length(layout, leg)));
  }
}

TEST_CASE("plan_cell_survey with extra legs: the cell gets that many more, equidistant, same width") {
  const Mission m = parse_mission(l_mission().dump(), "l.json");
  LegCount count;
  const SurveyLayout more = plan_cell_survey(m, &count, {1});
  REQUIRE(more.cells.size() == 1);
  CHECK(more.legs.size() == 7);  // 6 without (the test above)
  CHECK(count.legs == 7);
  CHECK(more.area_width_m == doctest::Approx(806.0));
  CHECK(more.spacing_m == doctest::Approx(806.0 / 7.0));
  CHECK(plan_cell_survey(m, nullptr, {0}).legs.size() == 6);
}

TEST_CASE("the L-shaped area's problem charges each leg its own length and growth, both ways, rounded up") {
  const GeneratedProblem g = generate_problem(parse_mission(l_mission().dump(), "l.json"));
  REQUIRE(g.options.per_leg);
  REQUIRE(g.data.legs.size() == 6);
  int long_legs = 0, short_legs = 0;
  for (const model::SurveyProblemData::Leg& leg : g.data.legs) {
    REQUIRE(leg.length_m.has_value());
    REQUIRE(leg.uncertainty_m.has_value());
    if (leg.length_m->canonical() == "890") {
      ++long_legs;
      CHECK(leg.uncertainty_m->canonical() == "3.56");
    } else if (leg.length_m->canonical() == "445") {
      ++short_legs;
      CHECK(leg.uncertainty_m->canonical() == "1.78");
    }
  }
  CHECK(long_legs == 3);
  CHECK(short_legs == 3);
  CHECK(g.data.leg_length.canonical() == "890");  // the scalar: the longest (generate --json's leg_length_m)
}

// The no-fix lawnmower in the layout's names: leg i entered at its a end when i is even (as the survey planner counts).
std::vector<PlanStep> lawnmower_plan(const SurveyLayout& layout) {
  std::vector<PlanStep> plan;
  std::string at = "start";
  for (std::size_t i = 0; i < layout.legs.size(); ++i) {
    const Leg& leg = layout.legs[i];
    const std::string entry = i % 2 == 0 ? leg.a : leg.b, exit = i % 2 == 0 ? leg.b : leg.a;
    plan.push_back({"transit", {at, entry}});
    plan.push_back({"survey", {entry, exit}});
    at = exit;
  }
  return plan;
}

struct Flown {
  double survey_m = 0.0, total_m = 0.0, time_s = 0.0;
};

Flown flown(const Path& path) {
  Flown f;
  for (const PathSegment& s : path.segments) {
    f.total_m += s.length_m;
    f.time_s += s.duration_s;
    if (s.activity == Activity::Survey) f.survey_m += s.length_m;
  }
  return f;
}

TEST_CASE("the L-shaped area's no-fix lawnmower is a plan of its problem and flies less than the rectangle's") {
  nlohmann::json j = l_mission();
  const Mission cells = parse_mission(j.dump(), "l.json");
  j["generator"]["decomposition"] = "bounding_rectangle";
  const Mission rectangle = parse_mission(j.dump(), "l.json");
  const GeneratedProblem gc = generate_problem(cells), gr = generate_problem(rectangle);
  CHECK(gc.layout.legs.size() == 6);
  CHECK(gr.layout.legs.size() == 6);
  // Every move of the lawnmower is in the problem (plan_path throws otherwise).
  const Flown c = flown(plan_path(lawnmower_plan(gc.layout), gc, cells).path);
  const Flown r = flown(plan_path(lawnmower_plan(gr.layout), gr, rectangle).path);
  CHECK(r.survey_m > gr.layout.legs.size() * 890.0);
  // Measured (issue 16): survey 4135.22 against 5472.62 m (0.756), the whole lawnmower 4729.9 against 5900.09 s
  // (with one leg growth for all, 4145.9 m and 4740.64 s: the short legs' smaller growth shortens the along-track
  // extension after them).
  CHECK(c.survey_m == doctest::Approx(4135.22).epsilon(1e-4));
  CHECK(r.survey_m == doctest::Approx(5472.62).epsilon(1e-4));
  CHECK(c.time_s == doctest::Approx(4729.9).epsilon(1e-4));
  CHECK(r.time_s == doctest::Approx(5900.09).epsilon(1e-4));
  CHECK(c.survey_m < 0.8 * r.survey_m);
  MESSAGE("L-shape lawnmower: cells survey " << c.survey_m << " m, total " << c.total_m << " m, " << c.time_s
                                             << " s; rectangle survey " << r.survey_m << " m, total " << r.total_m
                                             << " m, " << r.time_s << " s");
}

TEST_CASE("an area with a no-go zone gets legs that never enter the zone grown by its clearance") {
  nlohmann::json j = testing::box_mission();
  j["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 400}, {0, 400}};
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["no_go"] = {
      {{"name", "wreck"}, {"polygon", {{250, 150}, {350, 150}, {350, 250}, {250, 250}}}, {"clearance_m", 20}}};
  const Mission m = parse_mission(j.dump(), "m.json");
  CHECK(m.parameters.decomposition == GeneratorParameters::Decomposition::Cells);
  const GeneratedProblem g = generate_problem(m);
  const SurveyLayout& layout = g.layout;
  CHECK(layout.cells.size() >= 3);
  const Region zones = grown_no_go(m);
  for (const Leg& leg : layout.legs) {
    CHECK_FALSE(enters(zones, layout.find_waypoint(leg.a)->position, layout.find_waypoint(leg.b)->position));
  }
  // Extended along-track as far as the path planner may (up to 60 m each end), the legs stay out of the zone too.
  int limited = 0;
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const Point2 u{(b.x_m - a.x_m) / l, (b.y_m - a.y_m) / l};
    const double ea = std::min(60.0, layout.extension_limit_m.at(leg.a)),
                 eb = std::min(60.0, layout.extension_limit_m.at(leg.b));
    limited += (ea < 60.0 ? 1 : 0) + (eb < 60.0 ? 1 : 0);
    CHECK_FALSE(enters(zones, {a.x_m - ea * u.x_m, a.y_m - ea * u.y_m}, {b.x_m + eb * u.x_m, b.y_m + eb * u.y_m}));
  }
  // The cells beside the zone have legs along its sides, not towards it: no leg stops a turning radius before the
  // zone, and the legs' strips (each its cell's width / legs across, its length along) image the whole region.
  CHECK(limited == 0);
  Region strips;
  for (const LayoutCell& c : layout.cells) {
    const double half = c.width_m / static_cast<double>(c.legs) / 2.0;
    const Point2 v{-std::sin(c.heading_rad), std::cos(c.heading_rad)};
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      const Point2 a = layout.find_waypoint(layout.legs[i].a)->position,
                   b = layout.find_waypoint(layout.legs[i].b)->position;
      Polygon2 r{{a.x_m - half * v.x_m, a.y_m - half * v.y_m},
                 {b.x_m - half * v.x_m, b.y_m - half * v.y_m},
                 {b.x_m + half * v.x_m, b.y_m + half * v.y_m},
                 {a.x_m + half * v.x_m, a.y_m + half * v.y_m}};
      if ((b.x_m - a.x_m) * v.y_m - (b.y_m - a.y_m) * v.x_m > 0.0) std::reverse(r.begin(), r.end());
      strips = join_regions(strips, {SurveyArea{r, {}}});
    }
  }
  CHECK(difference_area_m2(surveyed_region(m), strips) < 1e-6);
  double width = 0.0;
  for (const LayoutCell& c : layout.cells) width += c.width_m;
  CHECK(layout.area_width_m == doctest::Approx(width));
  CHECK(g.data.area_width.canonical() == to_number(round_up(width, 2), 2).canonical());
}

// The strips of a layout's cell legs (each its cell's width / lines across, its length along; split legs share their
// line) and what of the region they leave unimaged.
double unimaged_by_cells_m2(const Mission& m, const SurveyLayout& layout) {
  std::vector<Polygon2> strips;
  for (const LayoutCell& c : layout.cells) {
    std::vector<double> lines;
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      const double t = layout.legs[i].across_m;
      if (std::none_of(lines.begin(), lines.end(), [t](double x) { return std::abs(x - t) < 1e-6; }))
        lines.push_back(t);
    }
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      strips.push_back(swath_rectangle(layout.find_waypoint(layout.legs[i].a)->position,
                                       layout.find_waypoint(layout.legs[i].b)->position,
                                       c.width_m / static_cast<double>(lines.size()) / 2.0));
    }
  }
  const Region left = unimaged_region(surveyed_region(m), strips);
  return left.empty() ? 0.0 : region_area_m2(left);
}

TEST_CASE("beside oblique no-go zones the cells' strips leave corners: a headland pass, the last leg, images them") {
  // tests/bench/random_areas.py, seed 16, mission 3 (the cli test plans it: covered, clear of the zones).
  const Mission m = load_mission(AUVPLAN_SOURCE_DIR "/tests/cli/data/random-area-oblique-zones.json");
  LegCount count;
  const SurveyLayout layout = plan_cell_survey(m, &count);
  REQUIRE(layout.headland_legs == 1);
  CHECK(layout.legs.size() == 19);
  CHECK(count.legs == 19);
  std::size_t in_cells = 0;
  for (const LayoutCell& c : layout.cells) in_cells += c.legs;
  CHECK(in_cells == 18);  // the headland pass is in no cell
  CHECK(unimaged_by_cells_m2(m, layout) > 1.0);
  // The pass, run on as far as its limits allow, keeps out of the grown zones; so does every other leg.
  const Region zones = grown_no_go(m);
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    const Point2 u{(b.x_m - a.x_m) / l, (b.y_m - a.y_m) / l};
    const double ea = std::min(100.0, layout.extension_limit_m.at(leg.a)),
                 eb = std::min(100.0, layout.extension_limit_m.at(leg.b));
    CHECK_FALSE(enters(zones, {a.x_m - ea * u.x_m, a.y_m - ea * u.y_m}, {b.x_m + eb * u.x_m, b.y_m + eb * u.y_m}));
  }
  // The pass follows a grown zone's edge at the larger offset (twice the turning radius and a metre): its middle is
  // that far from the zone or, beyond the edge's end on its line, a little further.
  const Leg& pass = layout.legs.back();
  const Point2 mid{(layout.find_waypoint(pass.a)->position.x_m + layout.find_waypoint(pass.b)->position.x_m) / 2.0,
                   (layout.find_waypoint(pass.a)->position.y_m + layout.find_waypoint(pass.b)->position.y_m) / 2.0};
  double nearest = 1e9;
  for (const SurveyArea& z : zones) nearest = std::min(nearest, distance_to_polygon_m(z.outline, mid));
  const double offset = 2.0 * m.vehicle.min_turn_radius_m + 1.0;
  CHECK(nearest >= offset - 1e-6);
  CHECK(nearest <= offset + 1.0);
  // Without the zones no pass is added.
  nlohmann::json j =
      nlohmann::json::parse(std::ifstream(AUVPLAN_SOURCE_DIR "/tests/cli/data/random-area-oblique-zones.json"));
  j.erase("no_go");
  const SurveyLayout free = plan_cell_survey(parse_mission(j.dump(), "free.json"));
  CHECK(free.headland_legs == 0);
  CHECK(unimaged_by_cells_m2(parse_mission(j.dump(), "free.json"), free) == 0.0);
}

TEST_CASE("a spanning cell's line over a no-go zone is split into legs that stop a turning radius before it") {
  // tests/bench/random_areas.py, seed 16, mission 19: two of its legs crossed a zone before.
  const Mission m = load_mission(AUVPLAN_SOURCE_DIR "/tests/bench/data/random_areas/area-019.json");
  const SurveyLayout layout = plan_cell_survey(m);
  const Region zones = grown_no_go(m);
  int split_lines = 0;
  for (const LayoutCell& c : layout.cells) {
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      for (std::size_t j = i + 1; j < c.first_leg + c.legs; ++j) {
        split_lines += std::abs(layout.legs[i].across_m - layout.legs[j].across_m) < 1e-6 ? 1 : 0;
      }
    }
  }
  CHECK(split_lines == 2);
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    CHECK_FALSE(enters(zones, a, b));
  }
}

TEST_CASE("two areas are surveyed as cells of one problem") {
  nlohmann::json j = testing::box_mission();
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["areas"] = {j["area"], {{"polygon", {{500, 0}, {800, 0}, {800, 300}, {500, 300}}}, {"depth_m", 10}}};
  j.erase("area");
  const GeneratedProblem g = generate_problem(parse_mission(j.dump(), "m.json"));
  REQUIRE(g.layout.cells.size() == 2);
  CHECK(g.layout.area_width_m == doctest::Approx(300.0 + 300.0));
  CHECK(g.data.legs.size() == g.layout.legs.size());
  CHECK(g.layout.legs.size() == g.layout.cells[0].legs + g.layout.cells[1].legs);
}

}  // namespace
}  // namespace auvplan::generator
