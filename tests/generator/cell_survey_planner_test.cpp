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

// Whether the leg, run on at each end as far as its extension limit allows (at most `most_m`), enters a zone.
bool run_on_enters(const Region& zones, const SurveyLayout& layout, const Leg& leg, double most_m) {
  const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
  const double l = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  const Point2 u{(b.x_m - a.x_m) / l, (b.y_m - a.y_m) / l};
  const double ea = std::min(most_m, layout.extension_limit_m.at(leg.a)),
               eb = std::min(most_m, layout.extension_limit_m.at(leg.b));
  return enters(zones, {a.x_m - ea * u.x_m, a.y_m - ea * u.y_m}, {b.x_m + eb * u.x_m, b.y_m + eb * u.y_m});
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
    limited +=
        (layout.extension_limit_m.at(leg.a) < 60.0 ? 1 : 0) + (layout.extension_limit_m.at(leg.b) < 60.0 ? 1 : 0);
    CHECK_FALSE(run_on_enters(zones, layout, leg, 60.0));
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

// The strips of a layout's cell legs (each its share of the cell across, from midway to the line below to midway to
// the line above or the cell's edge: its cell's width / lines for equidistant lines; its length along; split legs
// share their line) and what of the region they leave unimaged.
double unimaged_by_cells_m2(const Mission& m, const SurveyLayout& layout) {
  std::vector<Polygon2> strips;
  for (const LayoutCell& c : layout.cells) {
    const Point2 v{-std::sin(c.heading_rad), std::cos(c.heading_rad)};
    double t_min = 1e18, t_max = -1e18;
    for (const Point2& p : c.outline) {
      t_min = std::min(t_min, p.x_m * v.x_m + p.y_m * v.y_m);
      t_max = std::max(t_max, p.x_m * v.x_m + p.y_m * v.y_m);
    }
    std::vector<double> lines;
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      const double t = layout.legs[i].across_m;
      if (std::none_of(lines.begin(), lines.end(), [t](double x) { return std::abs(x - t) < 1e-6; }))
        lines.push_back(t);
    }
    std::sort(lines.begin(), lines.end());
    for (std::size_t i = c.first_leg; i < c.first_leg + c.legs; ++i) {
      const double t = layout.legs[i].across_m;
      std::size_t k = 0;
      while (k + 1 < lines.size() && std::abs(lines[k] - t) > 1e-6) ++k;
      const double lower = k == 0 ? t_min : (lines[k - 1] + lines[k]) / 2.0;
      const double upper = k + 1 == lines.size() ? t_max : (lines[k] + lines[k + 1]) / 2.0;
      const double shift = (lower + upper) / 2.0 - t;
      const Point2 a = layout.find_waypoint(layout.legs[i].a)->position;
      const Point2 b = layout.find_waypoint(layout.legs[i].b)->position;
      strips.push_back(swath_rectangle({a.x_m + shift * v.x_m, a.y_m + shift * v.y_m},
                                       {b.x_m + shift * v.x_m, b.y_m + shift * v.y_m}, (upper - lower) / 2.0));
    }
  }
  const Region left = unimaged_region(surveyed_region(m), strips);
  return left.empty() ? 0.0 : region_area_m2(left);
}

TEST_CASE("beside oblique no-go zones one sweep's lines pass the zones: no split line, no headland pass") {
  // tests/bench/random_areas.py, seed 16, mission 3 (the cli test plans it: covered, clear of the zones). In cells
  // around the zones the strips' corners beside their oblique edges were imaged by no leg and a headland pass was
  // added (19 legs); now one sweep whose 4 lines pass beside both zones (zone_free_lines) images everything.
  const Mission m = load_mission(AUVPLAN_SOURCE_DIR "/tests/cli/data/random-area-oblique-zones.json");
  LegCount count;
  const SurveyLayout layout = plan_cell_survey(m, &count);
  REQUIRE(layout.cells.size() == 1);
  CHECK(layout.headland_legs == 0);
  CHECK(layout.legs.size() == 4);
  CHECK(count.legs == 4);
  CHECK(layout.cells[0].legs == 4);
  CHECK(unimaged_by_cells_m2(m, layout) == doctest::Approx(0.0).scale(1));
  // No leg, run on as far as its limits allow, enters the grown zones; the lines are not equidistant.
  const Region zones = grown_no_go(m);
  for (const Leg& leg : layout.legs) CHECK_FALSE(run_on_enters(zones, layout, leg, 100.0));
  std::vector<double> across;
  for (const Leg& leg : layout.legs) across.push_back(leg.across_m);
  std::sort(across.begin(), across.end());
  CHECK(std::abs((across[1] - across[0]) - (across[3] - across[2])) > 1.0);
  // Without the zones no pass is added.
  nlohmann::json j =
      nlohmann::json::parse(std::ifstream(AUVPLAN_SOURCE_DIR "/tests/cli/data/random-area-oblique-zones.json"));
  j.erase("no_go");
  const SurveyLayout free = plan_cell_survey(parse_mission(j.dump(), "free.json"));
  CHECK(free.headland_legs == 0);
  CHECK(unimaged_by_cells_m2(parse_mission(j.dump(), "free.json"), free) == 0.0);
}

TEST_CASE("a spanning cell's line over a no-go zone is split into legs that stop a turning radius before it") {
  // tests/bench/random_areas.py, seed 16, mission 19: two of its legs crossed a zone before. Now one sweep of 5
  // lines, one of them split into three stretches at the two zones it meets (3 pairs of legs on one line).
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
  CHECK(split_lines == 3);
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    CHECK_FALSE(enters(zones, a, b));
  }
}

TEST_CASE("a rectangle with one small no-go zone is swept as one cell, its lines beside the zone") {
  // 600 x 500 m, swath 140 m, a 40 m zone with 10 m clearance in the middle (grown: about 60 m across). Before, the
  // zone split the area into 4 cells with 2-4 legs each (turns and moves between them); now one sweep whose lines
  // pass beside the zone: no line is split and no headland pass is needed, at most one line more than without it.
  nlohmann::json j = testing::box_mission();
  j["area"]["polygon"] = {{0, 0}, {600, 0}, {600, 500}, {0, 500}};
  j["sonar"]["range_per_side_m"] = 70;
  j["navigation"] = {{"growth_straight_per_m", 0.004}, {"growth_turning_per_m", 0.006}};
  j["generator"]["decomposition"] = "cells";
  const SurveyLayout free = plan_cell_survey(parse_mission(j.dump(), "free.json"));
  j["no_go"] = {
      {{"name", "wreck"}, {"polygon", {{280, 230}, {320, 230}, {320, 270}, {280, 270}}}, {"clearance_m", 10}}};
  const Mission m = parse_mission(j.dump(), "zone.json");
  LegCount count;
  const SurveyLayout layout = plan_cell_survey(m, &count);
  REQUIRE(free.cells.size() == 1);
  CHECK(free.legs.size() == 4);
  REQUIRE(layout.cells.size() == 1);
  CHECK(layout.headland_legs == 0);
  CHECK(layout.legs.size() <= free.legs.size() + 1);
  CHECK(count.legs == static_cast<int>(layout.legs.size()));
  // One leg per line (none split), and no leg, run on as far as its limits allow, enters the grown zone.
  const Region zones = grown_no_go(m);
  double track = 0.0, free_track = 0.0;
  for (std::size_t i = 0; i < layout.legs.size(); ++i) {
    const Leg& leg = layout.legs[i];
    for (std::size_t k = i + 1; k < layout.legs.size(); ++k) {
      CHECK(std::abs(layout.legs[k].across_m - leg.across_m) > 1.0);
    }
    CHECK_FALSE(run_on_enters(zones, layout, leg, 100.0));
    track += leg_length(layout, leg);
  }
  for (const Leg& leg : free.legs) free_track += leg_length(free, leg);
  // The legs run the area's full length: at most one line (500 m) more than without the zone.
  CHECK(track <= free_track + 500.0 + 1e-6);
  // The strips (each leg's share between its neighbours) image the whole region: nothing is left for a pass.
  CHECK(unimaged_by_cells_m2(m, layout) == doctest::Approx(0.0).scale(1));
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
