#include "generator/area_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "generator/dubins.hpp"
#include "generator/geometry.hpp"

namespace auvplan::generator {
namespace {

constexpr double kEps = 1e-7;  // metres: thinner bands and shorter overlaps are degenerate

double dot(Point2 a, Point2 b) {
  return a.x_m * b.x_m + a.y_m * b.y_m;
}

// An edge in the frame (s along, t across), with t_a <= t_b.
struct FrameEdge {
  double s_a, t_a, s_b, t_b;
  double s_at(double t) const { return s_a + (s_b - s_a) * (t - t_a) / (t_b - t_a); }
};

double signed_area(const Polygon2& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 p = ring[i], q = ring[(i + 1) % ring.size()];
    a += p.x_m * q.y_m - q.x_m * p.y_m;
  }
  return a / 2.0;
}

// The cell's outline: up its left side, down its right side, without repeated or collinear points.
Polygon2 outline_of(const Cell& c) {
  std::vector<std::pair<double, double>> st;  // (s, t)
  for (const CellSlice& x : c.slices) {
    st.emplace_back(x.left_lo, x.t_lo);
    st.emplace_back(x.left_hi, x.t_hi);
  }
  for (auto x = c.slices.rbegin(); x != c.slices.rend(); ++x) {
    st.emplace_back(x->right_hi, x->t_hi);
    st.emplace_back(x->right_lo, x->t_lo);
  }
  Polygon2 ring;
  for (const auto& [s, t] : st) {
    const Point2 p = c.point(s, t);
    if (!ring.empty() && std::hypot(p.x_m - ring.back().x_m, p.y_m - ring.back().y_m) < kEps) continue;
    ring.push_back(p);
  }
  while (ring.size() > 1 && std::hypot(ring.front().x_m - ring.back().x_m, ring.front().y_m - ring.back().y_m) < kEps) {
    ring.pop_back();
  }
  // Drop vertices on a straight line between their neighbours.
  for (bool removed = true; removed && ring.size() > 3;) {
    removed = false;
    for (std::size_t i = 0; i < ring.size() && ring.size() > 3; ++i) {
      const Point2 a = ring[(i + ring.size() - 1) % ring.size()], b = ring[i], c2 = ring[(i + 1) % ring.size()];
      const double cross = (b.x_m - a.x_m) * (c2.y_m - a.y_m) - (b.y_m - a.y_m) * (c2.x_m - a.x_m);
      if (std::abs(cross) < kEps * std::hypot(c2.x_m - a.x_m, c2.y_m - a.y_m)) {
        ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        removed = true;
      }
    }
  }
  if (signed_area(ring) < 0.0) std::reverse(ring.begin(), ring.end());
  return ring;
}

// The directions of the region's edges, modulo a half turn, without near-repeats.
std::vector<double> edge_headings(const Region& region) {
  std::vector<double> headings;
  const auto add_ring = [&](const Polygon2& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 a = ring[i], b = ring[(i + 1) % ring.size()];
      if (std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) < 1.0) continue;  // a sliver edge says nothing of the shape
      double h = std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
      if (h < 0.0) h += std::numbers::pi;
      if (h >= std::numbers::pi) h -= std::numbers::pi;
      bool known = false;
      for (double k : headings) {
        const double d = std::abs(k - h);
        known = known || d < 1e-6 || std::numbers::pi - d < 1e-6;
      }
      if (!known) headings.push_back(h);
    }
  };
  for (const SurveyArea& piece : region) {
    add_ring(piece.outline);
    for (const Polygon2& hole : piece.holes) add_ring(hole);
  }
  return headings;
}

// Whether cost a is lower than b: legs that span their strips first, then the track.
bool cheaper(const CellCost& a, const CellCost& b) {
  if (a.spans_strips != b.spans_strips) return a.spans_strips;
  return a.track_m < b.track_m - 1e-6;
}

// The cells of one outline in one heading seen as one cell: on each band across, from the leftmost of their left
// sides to the rightmost of their right sides (linear between the band's ends, so it contains them); the outline
// stays the true one. Legs over it span every part's strip; where its lines cross an obstacle, cell_cost sees it
// (spans_strips false). Nullopt when the parts leave a gap across.
std::optional<Cell> spanning_cell(const std::vector<Cell>& parts, const Polygon2& outline) {
  std::vector<double> levels;
  for (const Cell& c : parts) {
    for (const CellSlice& x : c.slices) {
      levels.push_back(x.t_lo);
      levels.push_back(x.t_hi);
    }
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end(), [](double a, double b) { return b - a <= kEps; }),
               levels.end());
  Cell out;
  out.heading_rad = parts.front().heading_rad;
  out.outline = outline;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    const double lo = levels[k], hi = levels[k + 1];
    const double inf = std::numeric_limits<double>::infinity();
    CellSlice z{lo, hi, inf, inf, -inf, -inf};
    for (const Cell& c : parts) {
      for (const CellSlice& x : c.slices) {
        if (x.t_lo > lo + kEps || x.t_hi < hi - kEps) continue;
        const auto at = [&x](double lo_v, double hi_v, double t) {
          return lo_v + (hi_v - lo_v) * (t - x.t_lo) / (x.t_hi - x.t_lo);
        };
        z.left_lo = std::min(z.left_lo, at(x.left_lo, x.left_hi, lo));
        z.left_hi = std::min(z.left_hi, at(x.left_lo, x.left_hi, hi));
        z.right_lo = std::max(z.right_lo, at(x.right_lo, x.right_hi, lo));
        z.right_hi = std::max(z.right_hi, at(x.right_lo, x.right_hi, hi));
      }
    }
    if (z.left_lo == inf) return std::nullopt;
    out.slices.push_back(z);
  }
  if (out.slices.empty()) return std::nullopt;
  return out;
}

// Whether the legs of a piece's sweep cross no zone at the cost's leg count, one fewer and up to 3 more (the cell
// planner's count lies there as a rule: its spacing is the cost's less the growth).
bool legs_clear_near(const Cell& cell, double spacing_m, const Obstacles& obstacles) {
  if (obstacles.zones.empty()) return true;
  const int n = std::max(1, static_cast<int>(std::ceil(cell.width_m() / spacing_m - 1e-9)));
  for (int k = std::max(1, n - 1); k <= n + 3; ++k) {
    if (!legs_span_strips(cell, k, obstacles)) return false;
  }
  return true;
}

// What a sweep whose lines cross grown no-go zones pays for them beyond its legs' length (cell_cost counts a crossing
// line whole, about the detour between its split stretches): the cell planner splits such a line before each zone
// (split_at_zones) and images what the split leaves beside the zone with headland passes, estimated here as two
// passes as long as the zone is wide across the legs, each with a turn at both ends. 0 when no line crosses a zone.
double zone_crossings_m(const Cell& cell, double spacing_m, double turn_radius_m, const Obstacles& obstacles) {
  const int n = std::max(1, static_cast<int>(std::ceil(cell.width_m() / spacing_m - 1e-9)));
  const double step = cell.width_m() / n;
  const Point2 u = cell.along(), v = cell.across();
  double total = 0.0;
  for (const SurveyArea& zone : obstacles.zones) {
    const auto [t_lo, t_hi] = extent_along(zone.outline, v);
    const auto [s_lo, s_hi] = extent_along(zone.outline, u);
    bool crossed = false;
    for (int i = 0; i < n && !crossed; ++i) {
      const double t = cell.t_min() + (i + 0.5) * step;
      if (t <= t_lo || t >= t_hi) continue;
      const auto [on_lo, on_hi] = cell.leg_span(t, 0.0);
      crossed = on_lo < s_hi && on_hi > s_lo;
    }
    if (crossed) total += 2.0 * (t_hi - t_lo + 2.0 * std::numbers::pi * turn_radius_m);
  }
  return total;
}

// A rough length of the moves between cells: visited nearest first by their centroids, from the first.
double between_cells_m(const std::vector<Cell>& cells) {
  std::vector<Point2> left;
  for (const Cell& c : cells) left.push_back(centroid(c.outline));
  double total = 0.0;
  if (left.empty()) return total;
  Point2 at = left.front();
  left.erase(left.begin());
  while (!left.empty()) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < left.size(); ++i) {
      if (std::hypot(left[i].x_m - at.x_m, left[i].y_m - at.y_m) <
          std::hypot(left[best].x_m - at.x_m, left[best].y_m - at.y_m))
        best = i;
    }
    total += std::hypot(left[best].x_m - at.x_m, left[best].y_m - at.y_m);
    at = left[best];
    left.erase(left.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return total;
}

// A cell's cheapest heading among `headings`: one in which it stays one cell (its own heading always does) or,
// beside obstacles, one over which it is spanned (spanning_cell): a leg direction along an obstacle's edge.
std::pair<Cell, CellCost> best_heading(const Cell& cell, const std::vector<double>& headings, double spacing_m,
                                       double turn_radius_m, const Obstacles& obstacles) {
  std::pair<Cell, CellCost> best{cell, cell_cost(cell, spacing_m, turn_radius_m, obstacles)};
  for (double h : headings) {
    const std::vector<Cell> again = decompose(SurveyArea{cell.outline, {}}, h);
    if (again.empty()) continue;
    if (again.size() == 1) {
      const CellCost c = cell_cost(again.front(), spacing_m, turn_radius_m, obstacles);
      if (cheaper(c, best.second)) best = {again.front(), c};
      continue;
    }
    // Only where it lets legs span their strips that the cell's own direction cannot.
    if (obstacles.zones.empty() || best.second.spans_strips) continue;
    const std::optional<Cell> spanned = spanning_cell(again, cell.outline);
    if (!spanned) continue;
    const CellCost c = cell_cost(*spanned, spacing_m, turn_radius_m, obstacles);
    if (c.spans_strips && cheaper(c, best.second)) best = {*spanned, c};
  }
  return best;
}

// Whether two cells share a stretch of boundary (an edge of one overlapping an edge of the other).
bool neighbours(const Polygon2& a, const Polygon2& b) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Point2 p = a[i], q = a[(i + 1) % a.size()];
    const double length = std::hypot(q.x_m - p.x_m, q.y_m - p.y_m);
    if (length < kEps) continue;
    const Point2 u{(q.x_m - p.x_m) / length, (q.y_m - p.y_m) / length};
    for (std::size_t j = 0; j < b.size(); ++j) {
      const Point2 r = b[j], s = b[(j + 1) % b.size()];
      const auto off = [&](Point2 x) { return std::abs((x.x_m - p.x_m) * u.y_m - (x.y_m - p.y_m) * u.x_m); };
      if (off(r) > 1e-4 || off(s) > 1e-4) continue;
      const double r_along = dot({r.x_m - p.x_m, r.y_m - p.y_m}, u), s_along = dot({s.x_m - p.x_m, s.y_m - p.y_m}, u);
      const double overlap = std::min(length, std::max(r_along, s_along)) - std::max(0.0, std::min(r_along, s_along));
      if (overlap > 1e-3) return true;
    }
  }
  return false;
}

}  // namespace

Point2 Cell::along() const {
  return {std::cos(heading_rad), std::sin(heading_rad)};
}
Point2 Cell::across() const {
  return {-std::sin(heading_rad), std::cos(heading_rad)};
}

Point2 Cell::point(double s, double t) const {
  const Point2 u = along(), v = across();
  return {s * u.x_m + t * v.x_m, s * u.y_m + t * v.y_m};
}

std::pair<double, double> Cell::leg_span(double t, double half_width_m) const {
  const double a = std::max(t - half_width_m, t_min()), b = std::min(t + half_width_m, t_max());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const CellSlice& x : slices) {
    // A strip only touching a slice at its edge does not image it (an L's inner corner exactly at a strip's edge).
    if (b - a > kEps ? x.t_hi <= a + kEps || x.t_lo >= b - kEps : x.t_hi < a || x.t_lo > b) continue;
    const double height = x.t_hi - x.t_lo;
    for (double at : {std::max(a, x.t_lo), std::min(b, x.t_hi)}) {
      const double f = (at - x.t_lo) / height;
      lo = std::min(lo, x.left_lo + f * (x.left_hi - x.left_lo));
      hi = std::max(hi, x.right_lo + f * (x.right_hi - x.right_lo));
    }
  }
  return {lo, hi};
}

std::vector<Cell> decompose(const SurveyArea& piece, double heading_rad) {
  Cell frame;
  frame.heading_rad = heading_rad;
  const Point2 u = frame.along(), v = frame.across();
  std::vector<FrameEdge> edges;
  std::vector<double> cuts;
  const auto add_ring = [&](const Polygon2& ring) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      const Point2 p = ring[i], q = ring[(i + 1) % ring.size()];
      FrameEdge e{dot(p, u), dot(p, v), dot(q, u), dot(q, v)};
      cuts.push_back(e.t_a);
      if (e.t_a > e.t_b) e = {e.s_b, e.t_b, e.s_a, e.t_a};
      if (e.t_b - e.t_a > kEps) edges.push_back(e);  // edges along the legs bound no band
    }
  };
  add_ring(piece.outline);
  for (const Polygon2& hole : piece.holes) add_ring(hole);
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> levels;
  for (double t : cuts) {
    if (levels.empty() || t - levels.back() > kEps) levels.push_back(t);
  }

  // Trapezoids band by band (even-odd between the edges crossing the band), each with its cell's index.
  struct Trapezoid {
    CellSlice slice;
    int cell = -1;
  };
  std::vector<std::vector<Trapezoid>> bands;
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    const double lo = levels[k], hi = levels[k + 1], mid = (lo + hi) / 2.0;
    std::vector<const FrameEdge*> crossing;
    for (const FrameEdge& e : edges) {
      if (e.t_a <= mid && e.t_b >= mid) crossing.push_back(&e);
    }
    std::sort(crossing.begin(), crossing.end(),
              [mid](const FrameEdge* a, const FrameEdge* b) { return a->s_at(mid) < b->s_at(mid); });
    std::vector<Trapezoid> band;
    for (std::size_t i = 0; i + 1 < crossing.size(); i += 2) {
      const FrameEdge &l = *crossing[i], &r = *crossing[i + 1];
      band.push_back({CellSlice{lo, hi, l.s_at(lo), l.s_at(hi), r.s_at(lo), r.s_at(hi)}, -1});
    }
    bands.push_back(std::move(band));
  }

  // Boustrophedon: a trapezoid continues the cell below it when each is the other's only neighbour.
  std::vector<Cell> cells;
  const auto touch = [](const CellSlice& below, const CellSlice& above) {
    return std::min(below.right_hi, above.right_lo) - std::max(below.left_hi, above.left_lo) > kEps;
  };
  for (std::size_t k = 0; k < bands.size(); ++k) {
    for (Trapezoid& z : bands[k]) {
      int below_count = 0;
      Trapezoid* below = nullptr;
      if (k > 0) {
        for (Trapezoid& y : bands[k - 1]) {
          if (touch(y.slice, z.slice)) {
            ++below_count;
            below = &y;
          }
        }
      }
      int above_of_below = 0;
      if (below_count == 1) {
        for (const Trapezoid& w : bands[k]) above_of_below += touch(below->slice, w.slice) ? 1 : 0;
      }
      if (below_count == 1 && above_of_below == 1) {
        z.cell = below->cell;
      } else {
        z.cell = static_cast<int>(cells.size());
        cells.push_back(frame);
      }
      cells[static_cast<std::size_t>(z.cell)].slices.push_back(z.slice);
    }
  }
  for (Cell& c : cells) c.outline = outline_of(c);
  return cells;
}

double CellLeg::length_m() const {
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

namespace {

// How far from `from` towards unit `dir` the vehicle can go, up to `wanted`, before it meets an obstacle's edge.
double free_run_m(Point2 from, Point2 dir, double wanted, const Region& obstacles) {
  double run = wanted;
  const auto ring = [&](const Polygon2& r) {
    for (std::size_t i = 0; i < r.size(); ++i) {
      const Point2 p = r[i], q = r[(i + 1) % r.size()];
      const Point2 e{q.x_m - p.x_m, q.y_m - p.y_m};
      const double denom = dir.x_m * e.y_m - dir.y_m * e.x_m;
      if (std::abs(denom) < 1e-12) continue;
      const Point2 w{p.x_m - from.x_m, p.y_m - from.y_m};
      const double along = (w.x_m * e.y_m - w.y_m * e.x_m) / denom;   // distance along dir to the edge's line
      const double at = (w.x_m * dir.y_m - w.y_m * dir.x_m) / denom;  // where on the edge, 0..1
      // A start on the obstacle's boundary (to rounding: the cells' sides are the obstacles' edges) hits it at 0.
      if (along >= -1e-6 && at >= -1e-9 && at <= 1.0 + 1e-9) run = std::min(run, std::max(0.0, along));
    }
  };
  for (const SurveyArea& o : obstacles) {
    ring(o.outline);
    for (const Polygon2& h : o.holes) ring(h);
  }
  return run;
}

}  // namespace

// And whether every leg spans its strip of the cell (false when a leg stops short of it before an obstacle: the
// strip beside and before the obstacle is then not imaged by it).
std::vector<CellLeg> cell_legs_on(const Cell& cell, const std::vector<double>& lines, double extension_m,
                                  const Region& obstacles, double stand_off_m, bool* spans_strips) {
  std::vector<CellLeg> legs;
  const Point2 u = cell.along();
  if (spans_strips != nullptr) *spans_strips = true;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const double t = lines[i];
    // Its strip: from midway to the line below to midway to the line above (the cell's edges beyond the first and
    // the last), taken symmetric by its wider half.
    const double lower = i == 0 ? cell.t_min() : (lines[i - 1] + t) / 2.0;
    const double upper = i + 1 == lines.size() ? cell.t_max() : (t + lines[i + 1]) / 2.0;
    const double half = std::max(t - lower, upper - t);
    // From the cell's own interval on the leg's line out to where the strip needs it, then the extension: both
    // stop before an obstacle (the strip's far corner may lie beside a no-go zone the line itself runs into).
    const auto [on_lo, on_hi] = cell.leg_span(t, 0.0);
    const auto [s_lo, s_hi] = cell.leg_span(t, half);
    const Point2 a = cell.point(on_lo, t), b = cell.point(on_hi, t);
    // A leg ends stand_off_m before an obstacle (pulled back into the cell if need be), so the turn after it is
    // clear.
    const double wanted_back = on_lo - s_lo + extension_m, wanted_ahead = s_hi - on_hi + extension_m;
    double back =
        std::min(wanted_back, free_run_m(a, {-u.x_m, -u.y_m}, wanted_back + stand_off_m, obstacles) - stand_off_m);
    double ahead = std::min(wanted_ahead, free_run_m(b, u, wanted_ahead + stand_off_m, obstacles) - stand_off_m);
    if (spans_strips != nullptr && (back < on_lo - s_lo - 1e-6 || ahead < s_hi - on_hi - 1e-6)) {
      *spans_strips = false;
    }
    // The leg's own interval crosses no obstacle (it may not, when the cell is a spanning_cell).
    const double inside = on_hi - on_lo - 2e-3;
    if (spans_strips != nullptr && inside > 0.0 &&
        free_run_m(cell.point(on_lo + 1e-3, t), u, inside, obstacles) < inside - 1e-6) {
      *spans_strips = false;
    }
    const double room = on_hi - on_lo - 1.0;  // keep at least a metre of leg
    if (back + ahead < -room) {
      const double excess = -room - (back + ahead);
      back += excess / 2.0;
      ahead += excess / 2.0;
    }
    legs.push_back({cell.point(on_lo - back, t), cell.point(on_hi + ahead, t)});
  }
  return legs;
}

std::vector<double> equidistant_lines(const Cell& cell, int n) {
  std::vector<double> lines;
  for (int i = 0; i < n; ++i) lines.push_back(cell.t_min() + (i + 0.5) * cell.width_m() / n);
  return lines;
}

std::optional<std::vector<double>> zone_free_lines(const Cell& cell, double max_gap_m, const Obstacles& obstacles,
                                                   int max_lines) {
  // The across positions a line may not take: each zone's across range and a metre, where the zone lies along
  // the cell (between the least and the most along of the cell's outline).
  const Point2 u = cell.along(), v = cell.across();
  const auto [cell_lo, cell_hi] = extent_along(cell.outline, u);
  std::vector<std::pair<double, double>> forbidden;
  for (const SurveyArea& zone : obstacles.zones) {
    const auto [t_lo, t_hi] = extent_along(zone.outline, v);
    const auto [s_lo, s_hi] = extent_along(zone.outline, u);
    if (s_hi < cell_lo || s_lo > cell_hi) continue;
    forbidden.emplace_back(t_lo - 1.0, t_hi + 1.0);
  }
  // Greedy from the lowest edge: each line as far as the gap allows, moved down below a zone it would cross.
  std::vector<double> lines;
  double t = cell.t_min() + max_gap_m / 2.0;
  for (int k = 0; k < max_lines; ++k) {
    const double floor = lines.empty() ? cell.t_min() : lines.back();
    t = std::min(t, cell.t_max() - kEps);
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& [lo, hi] : forbidden) {
        if (t > lo && t < hi) {
          t = lo;
          moved = true;
        }
      }
    }
    if (t <= floor + 1e-3) return std::nullopt;  // a zone too wide for the gap: no line between it and the last
    lines.push_back(t);
    if (t + max_gap_m / 2.0 >= cell.t_max() - 1e-9) return lines;
    t += max_gap_m;
    if (t + max_gap_m / 2.0 > cell.t_max()) t = cell.t_max() - max_gap_m / 2.0;  // above the last: not past the edge
  }
  return std::nullopt;
}

std::vector<CellLeg> cell_legs(const Cell& cell, int n, double extension_m, const Region& obstacles,
                               double stand_off_m) {
  return cell_legs_on(cell, equidistant_lines(cell, n), extension_m, obstacles, stand_off_m);
}

bool legs_span_strips(const Cell& cell, int n, const Obstacles& obstacles) {
  bool spans = true;
  cell_legs_on(cell, equidistant_lines(cell, n), 0.0, obstacles.zones, obstacles.stand_off_m, &spans);
  return spans;
}

CellCost cell_cost(const Cell& cell, double spacing_m, double turn_radius_m, const Obstacles& obstacles) {
  CellCost c;
  c.legs = std::max(1, static_cast<int>(std::ceil(cell.width_m() / spacing_m - 1e-9)));
  bool spans = true;
  const std::vector<CellLeg> legs =
      cell_legs_on(cell, equidistant_lines(cell, c.legs), 0.0, obstacles.zones, obstacles.stand_off_m, &spans);
  c.spans_strips = spans;
  for (std::size_t i = 0; i < legs.size(); ++i) {
    // Flown alternately: leg i from a to b when i is even.
    const bool forward = i % 2 == 0;
    const Point2 from = forward ? legs[i].a : legs[i].b, to = forward ? legs[i].b : legs[i].a;
    c.track_m += legs[i].length_m();
    if (i + 1 < legs.size()) {
      const Point2 next = forward ? legs[i + 1].b : legs[i + 1].a, after = forward ? legs[i + 1].a : legs[i + 1].b;
      const Pose2 leave{to.x_m, to.y_m, std::atan2(to.y_m - from.y_m, to.x_m - from.x_m)};
      const Pose2 arrive{next.x_m, next.y_m, std::atan2(after.y_m - next.y_m, after.x_m - next.x_m)};
      c.track_m += dubins_shortest(leave, arrive, turn_radius_m).length_m();
    }
  }
  return c;
}

Decomposition decompose_by_cost(const Region& region, double spacing_m, double turn_radius_m,
                                const Obstacles& obstacles) {
  const std::vector<double> headings = edge_headings(region);
  const auto better = [](const Decomposition& a, const Decomposition& b) {
    return a.short_cells != b.short_cells ? a.short_cells < b.short_cells : a.track_m < b.track_m;
  };
  Decomposition best;
  best.track_m = std::numeric_limits<double>::infinity();
  best.short_cells = std::numeric_limits<int>::max();
  for (double h : headings) {
    Decomposition d;
    // And one sweep per piece in this heading: its cells spanned as one (spanning_cell), the legs running over its
    // holes, as the bounding rectangle's do but clipped to the piece (lines that cross a no-go zone are short).
    Decomposition sweep, split;
    for (const SurveyArea& piece : region) {
      const std::vector<Cell> parts = decompose(piece, h);
      for (const Cell& c : parts) {
        auto [cell, cost] = best_heading(c, headings, spacing_m, turn_radius_m, obstacles);
        d.cells.push_back(std::move(cell));
        d.track_m += cost.track_m;
        d.short_cells += cost.spans_strips ? 0 : 1;
      }
      std::optional<Cell> one =
          parts.size() == 1 ? std::optional<Cell>(parts.front()) : spanning_cell(parts, piece.outline);
      if (!one || split.short_cells < 0 || obstacles.zones.empty()) {
        split.short_cells = -1;
      } else {
        const double crossings = zone_crossings_m(*one, spacing_m, turn_radius_m, obstacles);
        split.cells.push_back(*one);
        split.track_m += cell_cost(*one, spacing_m, turn_radius_m).track_m + crossings;
      }
      if (!one || sweep.short_cells < 0 || (parts.size() > 1 && !legs_clear_near(*one, spacing_m, obstacles))) {
        sweep.short_cells = -1;  // no sweep of this piece: not a candidate
        continue;
      }
      const CellCost cost = cell_cost(*one, spacing_m, turn_radius_m, obstacles);
      sweep.cells.push_back(std::move(*one));
      sweep.track_m += cost.track_m;
      sweep.short_cells += cost.spans_strips ? 0 : 1;
    }
    d.track_m += between_cells_m(d.cells);
    if (better(d, best)) best = std::move(d);
    // A sweep whose lines run across the zones (split there, the corners beside them imaged by headland passes)
    // when that costs less than the best so far, whatever its short cells: cells that go round a small zone cost
    // a turn and a move per cell, more than the passes that image beside it.
    if (obstacles.split_sweeps && split.short_cells >= 0 && split.track_m > 0.0) {
      split.track_m += between_cells_m(split.cells);
      split.split = true;
      if (split.track_m < best.track_m - 1e-6) best = std::move(split);
    }
    if (sweep.short_cells >= 0) {
      sweep.track_m += between_cells_m(sweep.cells);
      if (better(sweep, best)) best = std::move(sweep);
    }
  }
  // Merge neighbours while it pays: the merged cell must be one cell in some heading, its legs must span their
  // strips wherever the two cells' legs did, and it must cost less than the two.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < best.cells.size() && !merged; ++i) {
      for (std::size_t j = i + 1; j < best.cells.size() && !merged; ++j) {
        if (!neighbours(best.cells[i].outline, best.cells[j].outline)) continue;
        const Region joined =
            join_regions({SurveyArea{best.cells[i].outline, {}}}, {SurveyArea{best.cells[j].outline, {}}});
        if (joined.size() != 1 || !joined.front().holes.empty()) continue;
        const CellCost ci = cell_cost(best.cells[i], spacing_m, turn_radius_m, obstacles),
                       cj = cell_cost(best.cells[j], spacing_m, turn_radius_m, obstacles);
        const double apart = ci.track_m + cj.track_m;
        const bool both_span = ci.spans_strips && cj.spans_strips;
        for (double h : headings) {
          const std::vector<Cell> one = decompose(joined.front(), h);
          if (one.size() != 1) continue;
          const CellCost together = cell_cost(one.front(), spacing_m, turn_radius_m, obstacles);
          if (both_span && !together.spans_strips) continue;
          if (together.track_m < apart - 1e-6) {
            best.track_m += together.track_m - apart;
            best.short_cells += (together.spans_strips ? 0 : 1) - (ci.spans_strips ? 0 : 1) - (cj.spans_strips ? 0 : 1);
            best.cells[i] = one.front();
            best.cells.erase(best.cells.begin() + static_cast<std::ptrdiff_t>(j));
            merged = true;
            break;
          }
        }
      }
    }
  }
  return best;
}

}  // namespace auvplan::generator
