#include "generator/cell_survey_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "generator/area_decomposition.hpp"
#include "generator/detour.hpp"
#include "generator/dubins.hpp"
#include "generator/geometry.hpp"
#include "generator/gps_path.hpp"
#include "generator/headland.hpp"
#include "generator/no_go_check.hpp"
#include "generator/rounding.hpp"
#include "generator/uncertainty.hpp"
#include "generator/uncovered_region.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr int kMaxLegsPerCell = 400;
constexpr int kMoreLegsForClearance = 3;  // legs beyond the least that covers a cell, tried for clear legs
constexpr int kMoreLinesBesideZones = 2;  // lines beyond the least, allowed to pass beside the zones
// A leg stops this much more than a turning radius before a zone, so the turn after it keeps off the zone's boundary
// by more than the planning checks' margin (NoGoCheck::enters counts a sample within half a metre as inside).
constexpr double kTurnClearanceM = 1.0;
constexpr double kUnlimitedRunM = 1e7;  // an extension limit no along-track 3-sigma reaches
constexpr double kSplitStepM = 0.5;     // a leg's line is sampled this often for the zones it crosses

double distance(Point2 a, Point2 b) {
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

// The cell's legs in flying order from `from`: the nearest side first, each leg entered at the end that the
// alternating lawnmower reaches; with each, how far it may run on at either end before a no-go zone (`runs`, in the
// same order and direction).
std::vector<CellLeg> ordered_legs(const Cell& cell, const std::vector<double>& lines, Point2 from,
                                  const Region& obstacles, double stand_off_m, std::vector<CellLeg>* runs = nullptr) {
  std::vector<CellLeg> legs = cell_legs_on(cell, lines, 0.0, obstacles, stand_off_m);
  std::vector<CellLeg> far = runs != nullptr ? cell_legs_on(cell, lines, kUnlimitedRunM, obstacles, stand_off_m) : legs;
  if (std::min(distance(from, legs.back().a), distance(from, legs.back().b)) <
      std::min(distance(from, legs.front().a), distance(from, legs.front().b))) {
    std::reverse(legs.begin(), legs.end());
    std::reverse(far.begin(), far.end());
  }
  const bool first_from_a = distance(from, legs.front().a) <= distance(from, legs.front().b);
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if ((i % 2 == 0) != first_from_a) {
      std::swap(legs[i].a, legs[i].b);
      std::swap(far[i].a, far[i].b);
    }
  }
  if (runs != nullptr) *runs = std::move(far);
  return legs;
}

// A leg whose own stretch crosses a grown no-go zone (a spanning cell's line over a zone between its parts, when no
// leg count near the cost's avoids one) is flown as the clear stretches of its line, each stopped a turning radius
// before the zone (so the turn after it is clear) and kept if a metre long at least; their order is the leg's
// direction. `runs` (the legs run on as far as they may go, the same lines) is split with them: a cut end does not
// run on.
// `line_of`, if given, gets for each output leg the index of the input leg (its line) it was split from.
void split_at_zones(std::vector<CellLeg>& legs, std::vector<CellLeg>* runs, const NoGoCheck& zones, double rho,
                    std::vector<int>* line_of = nullptr) {
  if (line_of != nullptr) {
    line_of->clear();
    for (std::size_t i = 0; i < legs.size(); ++i) line_of->push_back(static_cast<int>(i));
  }
  if (zones.empty()) return;
  std::vector<CellLeg> out, out_runs;
  std::vector<int> out_lines;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const CellLeg& leg = legs[i];
    const double length = leg.length_m();
    const Point2 u{(leg.b.x_m - leg.a.x_m) / length, (leg.b.y_m - leg.a.y_m) / length};
    const auto at = [&](double s) { return Point2{leg.a.x_m + s * u.x_m, leg.a.y_m + s * u.y_m}; };
    const int n = static_cast<int>(std::ceil(length / kSplitStepM));
    std::vector<std::pair<double, double>> clear;  // stretches between samples inside a zone
    double from = 0.0;
    bool open = true, crossed = false;
    for (int k = 0; k <= n; ++k) {
      const double s = length * k / std::max(n, 1);
      const bool in = zones.inside(at(s));
      crossed = crossed || in;
      if (in && open) clear.emplace_back(from, s - kSplitStepM);
      if (!in && !open) from = s;
      open = !in;
    }
    if (open) clear.emplace_back(from, length);
    if (!crossed) {
      out.push_back(leg);
      out_lines.push_back(static_cast<int>(i));
      if (runs != nullptr) out_runs.push_back((*runs)[i]);
      continue;
    }
    for (std::size_t c = 0; c < clear.size(); ++c) {
      const double lo = clear[c].first + (c == 0 && clear[c].first == 0.0 ? 0.0 : rho);
      const double hi = clear[c].second - (c + 1 == clear.size() && clear[c].second == length ? 0.0 : rho);
      if (hi - lo < 1.0) continue;
      out.push_back({at(lo), at(hi)});
      out_lines.push_back(static_cast<int>(i));
      if (runs != nullptr) {
        out_runs.push_back({lo == 0.0 ? (*runs)[i].a : at(lo), hi == length ? (*runs)[i].b : at(hi)});
      }
    }
  }
  legs = std::move(out);
  if (runs != nullptr) *runs = std::move(out_runs);
  if (line_of != nullptr) *line_of = std::move(out_lines);
}

struct Flight {
  Pose2 pose;
  double u = 0.0;
  int fixes = 0;
};

// The growth over a leg (its (uncertainty_survey a b) before rounding).
double leg_growth_m(const Mission& m, double length_m) {
  return m.navigation.growth_straight_per_m * length_m;
}

// Flies the legs from `f` in the problem's rounded numbers: the width credited, or -1 when the guard or the cap fails.
// With `line_of` (split_at_zones), the stretches of one split line credit its width once, by their narrowest band:
// each images only its part of the line's strip.
double fly(const std::vector<CellLeg>& legs, Flight& f, const Mission& m, bool allow_fixes,
           const std::vector<int>* line_of = nullptr, std::vector<double>* bands = nullptr) {
  if (bands != nullptr) bands->clear();
  const int d = m.parameters.decimals;
  const double swath = round_down(2.0 * m.sonar_range_per_side_m, d);
  const double cap = uncertainty_cap(m.navigation, d);
  double width = 0.0, line_band = 0.0;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const CellLeg& leg = legs[i];
    const double leg_growth = round_up(leg_growth_m(m, leg.length_m()), d);
    const double heading = std::atan2(leg.b.y_m - leg.a.y_m, leg.b.x_m - leg.a.x_m);
    const Pose2 arrive{leg.a.x_m, leg.a.y_m, heading};
    double next =
        f.u + round_up(growth_m(m.navigation, dubins_shortest(f.pose, arrive, m.vehicle.min_turn_radius_m)), d);
    if (allow_fixes && (swath - (next + leg_growth) < 0.5 * swath || next + leg_growth > cap)) {
      next = round_up(plan_gps_transit(f.pose, arrive, m).reset_uncertainty_m, d);
      ++f.fixes;
    }
    if (!(swath > next + leg_growth) || next + leg_growth > cap) return -1.0;
    const double band = swath - (next + leg_growth);
    if (bands != nullptr) bands->push_back(band);
    const bool same_line = line_of != nullptr && i > 0 && (*line_of)[i] == (*line_of)[i - 1];
    if (same_line) {
      width -= line_band;
      line_band = std::min(line_band, band);
    } else {
      line_band = band;
    }
    width += line_band;
    f.u = next + leg_growth;
    f.pose = Pose2{leg.b.x_m, leg.b.y_m, heading};
  }
  return width;
}

// The cells nearest first: from the start, then from where the previous cell's legs end (approximated by its
// centroid's distance).
std::vector<Cell> visiting_order(std::vector<Cell> cells, Point2 start) {
  std::vector<Cell> order;
  Point2 at = start;
  while (!cells.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < cells.size(); ++i) {
      if (distance(at, centroid(cells[i].outline)) < distance(at, centroid(cells[best].outline))) best = i;
    }
    at = centroid(cells[best].outline);
    order.push_back(std::move(cells[best]));
    cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return order;
}

// The strip each cell leg images in the cell's own split: its share across (from midway to the line below to midway
// to the line above, the cell's edges beyond the first and the last: width / n for equidistant lines), over the
// leg's length.
std::vector<Polygon2> cell_strips(const SurveyLayout& layout) {
  std::vector<Polygon2> strips;
  for (const LayoutCell& c : layout.cells) {
    const Point2 v{-std::sin(c.heading_rad), std::cos(c.heading_rad)};
    const auto [t_min, t_max] = extent_along(c.outline, v);
    // Its lines: the legs split at a zone (split_at_zones) share one.
    std::vector<double> lines;
    for (std::size_t k = c.first_leg; k < c.first_leg + c.legs; ++k) {
      const double t = layout.legs[k].across_m;
      if (std::none_of(lines.begin(), lines.end(), [t](double x) { return std::abs(x - t) < 1e-6; }))
        lines.push_back(t);
    }
    std::sort(lines.begin(), lines.end());
    for (std::size_t k = c.first_leg; k < c.first_leg + c.legs; ++k) {
      const Leg& leg = layout.legs[k];
      const double t = leg.across_m;
      const auto i = static_cast<std::size_t>(
          std::min_element(lines.begin(), lines.end(),
                           [t](double x, double y) { return std::abs(x - t) < std::abs(y - t); }) -
          lines.begin());
      const double lower = i == 0 ? t_min : (lines[i - 1] + lines[i]) / 2.0;
      const double upper = i + 1 == lines.size() ? t_max : (lines[i] + lines[i + 1]) / 2.0;
      const double shift = (lower + upper) / 2.0 - t;
      const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
      strips.push_back(swath_rectangle({a.x_m + shift * v.x_m, a.y_m + shift * v.y_m},
                                       {b.x_m + shift * v.x_m, b.y_m + shift * v.y_m}, (upper - lower) / 2.0));
    }
  }
  return strips;
}

// Appends leg `l` (entered at `entry`) as the layout's next leg, named as the cells' legs are (entered at its "a" end
// when its index is even).
void append_leg(SurveyLayout& layout, const Mission& m, Point2 entry, Point2 exit, double run_entry, double run_exit) {
  const std::size_t k = layout.legs.size();
  const bool entered_at_a = k % 2 == 0;
  const std::string a = "wp" + std::to_string(2 * k), b = "wp" + std::to_string(2 * k + 1);
  const Point2 pa = entered_at_a ? entry : exit, pb = entered_at_a ? exit : entry;
  const double length = distance(pa, pb);
  const Point2 left{-(pb.y_m - pa.y_m) / length, (pb.x_m - pa.x_m) / length};
  layout.waypoints.push_back({a, pa});
  layout.waypoints.push_back({b, pb});
  layout.legs.push_back({a, b, pa.x_m * left.x_m + pa.y_m * left.y_m, length, leg_growth_m(m, length)});
  layout.extension_limit_m[a] = entered_at_a ? run_entry : run_exit;
  layout.extension_limit_m[b] = entered_at_a ? run_exit : run_entry;
  layout.leg_length_m = std::max(layout.leg_length_m, length);
}

// Headland passes (headland.hpp) where the cells' strips leave part of the region unimaged: flown after the cells in
// the no-fix lawnmower (nearest end first), each counted with 0.9 of the half band it gets there (estimated from the
// uncertainty before it, then again from the narrowest band it got, at most three times). The layout and the flight
// are left unchanged when the strips image everything, no pass images what they leave, or the passes would fail the
// guard.
void add_headlands(SurveyLayout& layout, Flight& f, const Mission& m, const Region& region, const Region& obstacles,
                   bool fixes) {
  const Region unimaged = unimaged_region(region, cell_strips(layout));
  if (unimaged.empty()) return;
  std::vector<Polygon2> outlines;
  for (const SurveyArea& a : m.areas) outlines.push_back(a.outline);
  const double swath = round_down(2.0 * m.sonar_range_per_side_m, m.parameters.decimals);
  const double rho = m.vehicle.min_turn_radius_m;
  double u = f.u;
  for (int attempt = 0; attempt < 3; ++attempt) {
    HeadlandParameters p;
    p.offsets_m = {2.0 * rho + 1.0, rho + kTurnClearanceM};
    p.half_band_m = 0.45 * (swath - u);
    p.min_length_m = 2.0 * rho;
    std::vector<HeadlandLeg> legs = headland_legs(unimaged, obstacles, outlines, p);
    if (legs.empty()) return;
    // Nearest first, each entered at its nearer end.
    Flight trial = f;
    std::vector<std::pair<HeadlandLeg, bool>> order;  // (leg, entered at a)
    while (!legs.empty()) {
      const Point2 at{trial.pose.x_m, trial.pose.y_m};
      std::size_t best = 0;
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < legs.size(); ++i) {
        const double d = std::min(distance(at, legs[i].leg.a), distance(at, legs[i].leg.b));
        if (d < nearest) {
          nearest = d;
          best = i;
        }
      }
      HeadlandLeg l = legs[best];
      legs.erase(legs.begin() + static_cast<std::ptrdiff_t>(best));
      const bool from_a = distance(at, l.leg.a) <= distance(at, l.leg.b);
      const Point2 exit = from_a ? l.leg.b : l.leg.a;
      trial.pose = Pose2{exit.x_m, exit.y_m, 0.0};
      order.emplace_back(l, from_a);
    }
    trial = f;
    double narrowest = swath;
    for (const auto& [l, from_a] : order) {
      const CellLeg flown = from_a ? l.leg : CellLeg{l.leg.b, l.leg.a};
      const double band = fly({flown}, trial, m, fixes);
      if (band < 0.0) return;  // the guard or the cap fails: no headland
      narrowest = std::min(narrowest, band);
    }
    if (0.5 * narrowest < p.half_band_m && attempt < 2) {
      u = swath - narrowest;
      continue;
    }
    for (const auto& [l, from_a] : order) {
      append_leg(layout, m, from_a ? l.leg.a : l.leg.b, from_a ? l.leg.b : l.leg.a, from_a ? l.run_a_m : l.run_b_m,
                 from_a ? l.run_b_m : l.run_a_m);
    }
    layout.headland_legs = order.size();
    f = trial;
    return;
  }
}

// Lines beside the zones (zone_free_lines) for a cell whose equidistant lines cross one: the gap is the narrowest
// band of the least covering equidistant legs, narrowed step by step until the lines, flown from `f`, credit every
// gap (each band covers half of the gaps on either side of its line, the first and last band the cell's edges) and
// span their strips without crossing a zone; at most kMoreLinesBesideZones lines more than the equidistant. Empty
// when no gap gives such lines.
std::vector<double> lines_beside_zones(const Cell& cell, int equidistant, const Flight& f, Point2 at, const Mission& m,
                                       bool fixes, const Region& obstacles, const NoGoCheck& zones) {
  if (zones.empty()) return {};
  const double rho = m.vehicle.min_turn_radius_m + kTurnClearanceM;  // the legs' stand-off before a zone
  const double unit = 2.0 * std::pow(10.0, -m.parameters.decimals);  // the full model packs a unit narrower
  std::vector<double> bands;
  Flight trial = f;
  std::vector<CellLeg> legs = ordered_legs(cell, equidistant_lines(cell, equidistant), at, obstacles, rho);
  split_at_zones(legs, nullptr, zones, rho);
  if (fly(legs, trial, m, fixes, nullptr, &bands) < 0.0 || bands.empty()) return {};
  const double widest = *std::min_element(bands.begin(), bands.end()) - unit;
  const Point2 v = cell.across();
  for (int step = 0; step < 10; ++step) {
    const double gap = widest * (1.0 - 0.03 * step);
    if (gap <= 0.0) break;
    const std::optional<std::vector<double>> lines =
        zone_free_lines(cell, gap, {obstacles, rho}, equidistant + kMoreLinesBesideZones);
    if (!lines) continue;
    bool spans = true;
    cell_legs_on(cell, *lines, 0.0, obstacles, rho, &spans);
    if (!spans) continue;
    trial = f;
    const std::vector<CellLeg> flown = ordered_legs(cell, *lines, at, obstacles, rho);
    if (fly(flown, trial, m, fixes, nullptr, &bands) < 0.0) continue;
    // The bands by line, in increasing across order.
    std::vector<std::pair<double, double>> by_line;
    for (std::size_t i = 0; i < flown.size(); ++i) {
      by_line.emplace_back(flown[i].a.x_m * v.x_m + flown[i].a.y_m * v.y_m, bands[i] - unit);
    }
    std::sort(by_line.begin(), by_line.end());
    bool credits = by_line.front().second / 2.0 >= lines->front() - cell.t_min() &&
                   by_line.back().second / 2.0 >= cell.t_max() - lines->back();
    for (std::size_t i = 0; i + 1 < by_line.size(); ++i) {
      credits = credits && (by_line[i].second + by_line[i + 1].second) / 2.0 >= (*lines)[i + 1] - (*lines)[i];
    }
    if (credits) return *lines;
  }
  return {};
}

// Lines beside the zones, at least `wanted` of them (the re-plan's extra legs), where that many equidistant lines
// would cross a zone or not span their strips: the widest gap of `lines` narrowed until zone_free_lines gives that
// many, at most one more, spanning their strips and flown within the guard. Empty when the equidistant lines do or
// no gap gives such lines.
std::vector<double> more_lines_beside_zones(const Cell& cell, const std::vector<double>& lines, int wanted,
                                            const Flight& f, Point2 at, const Mission& m, bool fixes,
                                            const Region& obstacles) {
  const double rho = m.vehicle.min_turn_radius_m + kTurnClearanceM;  // the legs' stand-off before a zone
  if (obstacles.empty() || legs_span_strips(cell, wanted, {obstacles, rho})) return {};
  double gap = 2.0 * std::max(lines.front() - cell.t_min(), cell.t_max() - lines.back());
  for (std::size_t i = 0; i + 1 < lines.size(); ++i) gap = std::max(gap, lines[i + 1] - lines[i]);
  for (int step = 0; step < 40 && gap > 1.0; ++step, gap *= 0.97) {
    const std::optional<std::vector<double>> more = zone_free_lines(cell, gap, {obstacles, rho}, wanted + 1);
    if (!more || static_cast<int>(more->size()) < wanted) continue;
    bool spans = true;
    cell_legs_on(cell, *more, 0.0, obstacles, rho, &spans);
    Flight trial = f;
    if (spans && fly(ordered_legs(cell, *more, at, obstacles, rho), trial, m, fixes) >= 0.0) return *more;
  }
  return {};
}

// The layout of the cells (in visiting order) with the fewest legs each that the no-fix lawnmower, continued from
// the cells before, credits (GPS fixes on the turns where the mission allows them and the lawnmower needs them);
// nullopt when some cell cannot be covered either way.
std::optional<SurveyLayout> lay_out(const Mission& m, const std::vector<Cell>& cells, const Region& region,
                                    const Region& obstacles, const NoGoCheck& zones, LegCount* count,
                                    const std::vector<int>& extra_legs) {
  const double stand_off = m.vehicle.min_turn_radius_m + kTurnClearanceM;
  const int d = m.parameters.decimals;

  for (bool fixes : {false, true}) {
    if (fixes && !m.gps.allowed) break;
    SurveyLayout layout;
    layout.waypoints.push_back({"start", {m.start.x_m, m.start.y_m}});
    Flight f{m.start, round_up(m.navigation.initial_uncertainty_m, d), 0};
    bool covered = true;
    int legs_total = 0;
    for (std::size_t ci = 0; ci < cells.size(); ++ci) {
      const Cell& cell = cells[ci];
      bool cell_covered = false;
      const Point2 at{f.pose.x_m, f.pose.y_m};
      // The least number of legs that covers the cell; of it and a few more, the first whose legs span their strips
      // and cross no no-go zone (a spanning cell's lines may cross one between its parts), if any does; else the
      // least (the coverage and no-go checks then report its gaps).
      int first_covering = 0;
      std::vector<double> chosen;
      for (int n = 1; n <= kMaxLegsPerCell; ++n) {
        Flight trial = f;
        std::vector<CellLeg> tried = ordered_legs(cell, equidistant_lines(cell, n), at, obstacles, stand_off);
        std::vector<int> lines;
        split_at_zones(tried, nullptr, zones, stand_off, &lines);
        const double width = fly(tried, trial, m, fixes, &lines);
        if (width < 0.0) break;  // more legs only add uncertainty
        if (width < round_up(cell.width_m(), d)) continue;
        if (first_covering == 0) first_covering = n;
        if (legs_span_strips(cell, n, {obstacles, stand_off})) {
          chosen = equidistant_lines(cell, n);
          break;
        }
        if (n >= first_covering + kMoreLegsForClearance) break;
      }
      // Lines that cross a zone are split there and need headland passes beside it: lines beside the zones instead,
      // if at most kMoreLinesBesideZones more cover the cell.
      if (chosen.empty() && first_covering > 0) {
        chosen = lines_beside_zones(cell, first_covering, f, at, m, fixes, obstacles, zones);
      }
      if (chosen.empty() && first_covering > 0) chosen = equidistant_lines(cell, first_covering);
      // More legs where asked, if the lawnmower still flies them.
      // Lines beside the zones stay beside them, narrower (the equidistant lines of the larger count would cross).
      if (!chosen.empty() && ci < extra_legs.size() && extra_legs[ci] > 0) {
        const int wanted = static_cast<int>(chosen.size()) + extra_legs[ci];
        std::vector<double> lines = more_lines_beside_zones(cell, chosen, wanted, f, at, m, fixes, obstacles);
        if (lines.empty()) lines = equidistant_lines(cell, wanted);
        Flight trial = f;
        std::vector<CellLeg> more = ordered_legs(cell, lines, at, obstacles, stand_off);
        split_at_zones(more, nullptr, zones, stand_off);
        if (fly(more, trial, m, fixes) >= 0.0) chosen = lines;
      }
      if (!chosen.empty()) {
        const std::size_t n = chosen.size();
        Flight trial = f;
        std::vector<CellLeg> runs;
        std::vector<CellLeg> legs = ordered_legs(cell, chosen, at, obstacles, stand_off, &runs);
        split_at_zones(legs, &runs, zones, stand_off);
        fly(legs, trial, m, fixes);
        cell_covered = true;
        layout.cells.push_back({cell.outline, cell.heading_rad, cell.width_m(), layout.legs.size(), legs.size()});
        for (std::size_t i = 0; i < legs.size(); ++i) {
          // As the rectangle's legs (transit_planner.hpp, the lawnmower's own moves): leg k is entered at its "a"
          // end when k is even, at its "b" end when k is odd, so the lawnmower moves b -> b and a -> a.
          const std::size_t k = layout.legs.size();
          const bool entered_at_a = k % 2 == 0;
          const std::string a = "wp" + std::to_string(2 * k), b = "wp" + std::to_string(2 * k + 1);
          const Point2 pa = entered_at_a ? legs[i].a : legs[i].b, pb = entered_at_a ? legs[i].b : legs[i].a;
          const Point2 ra = entered_at_a ? runs[i].a : runs[i].b, rb = entered_at_a ? runs[i].b : runs[i].a;
          layout.waypoints.push_back({a, pa});
          layout.waypoints.push_back({b, pb});
          const Point2 v = cell.across();
          const double length = legs[i].length_m();
          layout.legs.push_back({a, b, pa.x_m * v.x_m + pa.y_m * v.y_m, length, leg_growth_m(m, length)});
          layout.extension_limit_m[a] = distance(ra, pa);
          layout.extension_limit_m[b] = distance(rb, pb);
          layout.leg_length_m = std::max(layout.leg_length_m, length);
        }
        layout.area_width_m += cell.width_m();
        layout.spacing_m = layout.spacing_m == 0.0
                               ? cell.width_m() / static_cast<double>(n)
                               : std::min(layout.spacing_m, cell.width_m() / static_cast<double>(n));
        legs_total += static_cast<int>(legs.size());
        f = trial;
      }
      if (!cell_covered) {
        covered = false;
        break;
      }
    }
    if (!covered) continue;
    if (!obstacles.empty()) {
      add_headlands(layout, f, m, region, obstacles, fixes);
      legs_total += static_cast<int>(layout.headland_legs);
    }
    layout.uncertainty_survey_m = leg_growth_m(m, layout.leg_length_m);
    // For drawings and the navigation model's estimates: the rectangle around the region, the first cell's axes.
    Polygon2 all;
    for (const SurveyArea& piece : region) all.insert(all.end(), piece.outline.begin(), piece.outline.end());
    layout.rectangle = min_area_rectangle(all);
    const Cell& first = cells.front();
    layout.along = first.along();
    layout.across = first.across();
    layout.origin = first.point(0.0, first.t_min());
    if (count != nullptr) *count = LegCount{legs_total, f.fixes};
    return layout;
  }
  return std::nullopt;
}

// The track of the layout's legs flown in order, each entered at the end the move to costs less: the shortest
// Dubins path, around the zones where it enters one (a detour, DetourPlanner; where there is none, a turn and the
// way back added), and the leg.
double lawnmower_track_m(const SurveyLayout& layout, const Mission& m, const NoGoCheck& zones) {
  const double rho = m.vehicle.min_turn_radius_m;
  const DetourPlanner detours(zones, rho);
  const auto move_m = [&](const Pose2& from, const Pose2& to) {
    const DubinsPath direct = dubins_shortest(from, to, rho);
    if (!zones.enters(direct)) return direct.length_m();
    if (const std::optional<std::vector<Point2>> via = detours.find(from, to)) {
      double length = 0.0;
      for (const DubinsPath& p : detour_paths(from, to, *via, rho)) length += p.length_m();
      return length;
    }
    return direct.length_m() + 2.0 * std::numbers::pi * rho + 2.0 * distance({from.x_m, from.y_m}, {to.x_m, to.y_m});
  };
  Pose2 at = m.start;
  double track = 0.0;
  for (const Leg& leg : layout.legs) {
    const Point2 a = layout.find_waypoint(leg.a)->position, b = layout.find_waypoint(leg.b)->position;
    const double ab = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m), ba = std::atan2(a.y_m - b.y_m, a.x_m - b.x_m);
    const double via_a = move_m(at, {a.x_m, a.y_m, ab}), via_b = move_m(at, {b.x_m, b.y_m, ba});
    track += std::min(via_a, via_b) + distance(a, b);
    at = via_a <= via_b ? Pose2{b.x_m, b.y_m, ab} : Pose2{a.x_m, a.y_m, ba};
  }
  return track;
}

}  // namespace

SurveyLayout plan_cell_survey(const Mission& m, LegCount* count, const std::vector<int>& extra_legs,
                              std::optional<bool> cells_apart) {
  const Region region = surveyed_region(m);
  if (region.empty() || region_area_m2(region) <= 1e-6) {
    throw model::InputError(m.source + ": /no_go: the no-go zones and their clearance cover every survey area");
  }
  const Region obstacles = grown_no_go(m);
  const NoGoCheck zones(m);
  const double swath = 2.0 * m.sonar_range_per_side_m, rho = m.vehicle.min_turn_radius_m;
  const double stand_off = rho + kTurnClearanceM;
  // The directions are costed at the spacing the legs will roughly get: the swath less the mean uncertainty at the
  // legs' ends over a no-fix lawnmower of the region (about area / swath of track), at least a quarter swath.
  const double track = region_area_m2(region) / swath;
  const double spacing = std::max(
      0.25 * swath, swath - m.navigation.initial_uncertainty_m - m.navigation.growth_straight_per_m * track / 2.0);
  const Point2 start{m.start.x_m, m.start.y_m};
  const Decomposition by_cost = decompose_by_cost(region, spacing, rho, {obstacles, stand_off});
  std::vector<Cell> cells = visiting_order(by_cost.cells, start);
  // A sweep split at the zones was costed with estimated headland passes: laid out, it is compared with the best
  // decomposition without it by the lawnmower's track (without extra legs, so a re-plan keeps the choice).
  const bool more = std::any_of(extra_legs.begin(), extra_legs.end(), [](int n) { return n > 0; });
  // The best decomposition without a split sweep, in visiting order (decomposed once, where needed).
  std::optional<std::vector<Cell>> apart;
  const auto cells_without_split = [&]() -> const std::vector<Cell>& {
    if (!apart)
      apart = visiting_order(decompose_by_cost(region, spacing, rho, {obstacles, stand_off, false}).cells, start);
    return *apart;
  };
  bool apart_chosen = false;
  if (by_cost.split && cells_apart) {
    apart_chosen = *cells_apart;
  } else if (by_cost.split) {
    LegCount swept_count, apart_count;
    std::optional<SurveyLayout> swept = lay_out(m, cells, region, obstacles, zones, &swept_count, {});
    std::optional<SurveyLayout> in_cells =
        lay_out(m, cells_without_split(), region, obstacles, zones, &apart_count, {});
    apart_chosen = in_cells && (!swept || lawnmower_track_m(*in_cells, m, zones) < lawnmower_track_m(*swept, m, zones));
    // Without extra legs the layout is the one just compared.
    std::optional<SurveyLayout>& chosen = apart_chosen ? in_cells : swept;
    if (!more && chosen) {
      if (count != nullptr) *count = apart_chosen ? apart_count : swept_count;
      chosen->cells_apart = apart_chosen;
      return std::move(*chosen);
    }
  }
  if (apart_chosen) cells = cells_without_split();
  std::optional<SurveyLayout> layout = lay_out(m, cells, region, obstacles, zones, count, extra_legs);
  if (layout) {
    layout->cells_apart = apart_chosen;
    return std::move(*layout);
  }

  throw model::InputError(
      m.source +
      ": /navigation: the area's cells cannot be covered: without uncertainty-reducing actions the "
      "uncertainty reaches the sonar swath before the legs cover a cell's width" +
      std::string(m.gps.allowed ? ", and GPS fixes on every turn do not help either" : "; allow GPS fixes (/gps)"));
}

}  // namespace auvplan::generator
