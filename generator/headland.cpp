#include "generator/headland.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "generator/geometry.hpp"
#include "generator/uncovered_region.hpp"

namespace auvplan::generator {
namespace {

constexpr double kStepM = 1.0;            // the clear line is sampled every metre
constexpr double kGridM = 0.5;            // the unimaged pieces are sampled at most this far apart
constexpr double kVertexWeightM2 = 1e-3;  // a piece's vertex: it counts, but less than any grid point

// A line along a zone edge: points origin + s * along, s over [s_lo, s_hi] clear.
struct Line {
  Point2 origin, along;
  double offset_m = 0.0;
  double s_lo = 0.0, s_hi = 0.0;
  Point2 at(double s) const { return {origin.x_m + s * along.x_m, origin.y_m + s * along.y_m}; }
};

bool clear_point(Point2 p, double offset_m, const Region& zones, const std::vector<Polygon2>& outlines) {
  bool in_area = false;
  for (const Polygon2& o : outlines) in_area = in_area || contains(o, p);
  if (!in_area) return false;
  for (const SurveyArea& z : zones) {
    // Sampled every metre: a point between two samples is at most half a metre nearer.
    if (distance_to_polygon_m(z.outline, p) < offset_m - 1e-6) return false;
  }
  return true;
}

// The clear stretch of the line through the edge's middle at `offset_m` outward (the outline is counter-clockwise:
// outward is to the right), or nullopt when the middle is not clear.
std::optional<Line> clear_line(Point2 p, Point2 q, double offset_m, double reach_m, const Region& zones,
                               const std::vector<Polygon2>& outlines) {
  const double length = std::hypot(q.x_m - p.x_m, q.y_m - p.y_m);
  if (length < 1e-6) return std::nullopt;
  Line line;
  line.along = {(q.x_m - p.x_m) / length, (q.y_m - p.y_m) / length};
  line.origin = {p.x_m + offset_m * line.along.y_m, p.y_m - offset_m * line.along.x_m};
  line.offset_m = offset_m;
  const double mid = length / 2.0;
  if (!clear_point(line.at(mid), offset_m, zones, outlines)) return std::nullopt;
  line.s_lo = line.s_hi = mid;
  while (line.s_hi - mid < reach_m && clear_point(line.at(line.s_hi + kStepM), offset_m, zones, outlines)) {
    line.s_hi += kStepM;
  }
  while (mid - line.s_lo < reach_m && clear_point(line.at(line.s_lo - kStepM), offset_m, zones, outlines)) {
    line.s_lo -= kStepM;
  }
  return line;
}

// What is unimaged, as points: every vertex of every piece (a piece whose vertices a swath holds lies in it: the
// swath is convex) and a grid inside the pieces, each grid point standing for its cell's area.
struct Sample {
  Point2 p;
  double weight_m2 = 0.0;
};

std::vector<Sample> samples_of(const Region& unimaged) {
  std::vector<Sample> out;
  for (const SurveyArea& piece : unimaged) {
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (const Point2& v : piece.outline) {
      out.push_back({v, kVertexWeightM2});
      x_lo = std::min(x_lo, v.x_m);
      x_hi = std::max(x_hi, v.x_m);
      y_lo = std::min(y_lo, v.y_m);
      y_hi = std::max(y_hi, v.y_m);
    }
    for (const Polygon2& h : piece.holes) {
      for (const Point2& v : h) out.push_back({v, kVertexWeightM2});
    }
    const double step = std::clamp(std::sqrt(piece_area_m2(piece) / 50.0), 0.05, kGridM);
    for (double x = x_lo + step / 2.0; x < x_hi; x += step) {
      for (double y = y_lo + step / 2.0; y < y_hi; y += step) {
        const Point2 q{x, y};
        if (!contains(piece.outline, q)) continue;
        bool in_hole = false;
        for (const Polygon2& h : piece.holes) in_hole = in_hole || contains(h, q);
        if (!in_hole) out.push_back({q, step * step});
      }
    }
  }
  return out;
}

struct Candidate {
  HeadlandLeg leg;
  double gain_m2 = 0.0;
  double offset_m = 0.0;
};

// The part of the line whose swath holds unimaged samples, and their weight.
std::optional<Candidate> candidate(const Line& line, const std::vector<Sample>& left, const HeadlandParameters& p) {
  const Point2 normal{-line.along.y_m, line.along.x_m};
  double gain = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Sample& x : left) {
    const Point2 w{x.p.x_m - line.origin.x_m, x.p.y_m - line.origin.y_m};
    const double s = w.x_m * line.along.x_m + w.y_m * line.along.y_m;
    const double t = w.x_m * normal.x_m + w.y_m * normal.y_m;
    if (std::abs(t) > p.half_band_m || s < line.s_lo || s > line.s_hi) continue;
    gain += x.weight_m2;
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  if (gain < p.min_gain_m2) return std::nullopt;
  // A grid point stands for its cell: half a cell more at both ends.
  lo = std::max(line.s_lo, lo - kGridM);
  hi = std::min(line.s_hi, hi + kGridM);
  if (hi - lo < p.min_length_m) {  // lengthened about its middle, within the clear stretch
    const double mid = std::clamp((lo + hi) / 2.0, line.s_lo + p.min_length_m / 2.0, line.s_hi - p.min_length_m / 2.0);
    if (line.s_hi - line.s_lo < p.min_length_m) return std::nullopt;
    lo = mid - p.min_length_m / 2.0;
    hi = mid + p.min_length_m / 2.0;
  }
  Candidate c;
  c.leg.leg = {line.at(lo), line.at(hi)};
  c.leg.run_a_m = lo - line.s_lo;
  c.leg.run_b_m = line.s_hi - hi;
  c.offset_m = line.offset_m;
  c.gain_m2 = gain;
  return c;
}

bool in_swath(const CellLeg& leg, double half_width_m, Point2 q) {
  const double l = leg.length_m();
  const Point2 u{(leg.b.x_m - leg.a.x_m) / l, (leg.b.y_m - leg.a.y_m) / l};
  const Point2 w{q.x_m - leg.a.x_m, q.y_m - leg.a.y_m};
  const double s = w.x_m * u.x_m + w.y_m * u.y_m, t = -w.x_m * u.y_m + w.y_m * u.x_m;
  return s >= 0.0 && s <= l && std::abs(t) <= half_width_m;
}

}  // namespace

std::vector<HeadlandLeg> headland_legs(const Region& unimaged, const Region& zones,
                                       const std::vector<Polygon2>& outlines, const HeadlandParameters& p) {
  if (unimaged.empty() || zones.empty() || p.half_band_m <= 0.0) return {};
  // No line need reach further than the outlines' extent.
  double reach = 0.0;
  for (const Polygon2& o : outlines) {
    for (const Point2& a : o) {
      for (const Point2& b : o) reach = std::max(reach, std::hypot(b.x_m - a.x_m, b.y_m - a.y_m));
    }
  }
  std::vector<double> offsets = p.offsets_m;
  std::sort(offsets.begin(), offsets.end(), std::greater<>());
  std::vector<Line> lines;
  std::vector<HeadlandLeg> legs;
  // The largest offset alone first (the turns at the passes' ends keep further from the zones); the smaller ones too
  // only when it leaves something unimaged.
  for (double offset : offsets) {
    if (offset >= p.half_band_m) continue;  // its swath would not reach the zone
    for (const SurveyArea& z : zones) {
      for (std::size_t i = 0; i < z.outline.size(); ++i) {
        const Point2 a = z.outline[i], b = z.outline[(i + 1) % z.outline.size()];
        if (const auto line = clear_line(a, b, offset, reach, zones, outlines)) lines.push_back(*line);
      }
    }
    legs.clear();
    std::vector<Sample> left = samples_of(unimaged);
    while (static_cast<int>(legs.size()) < p.max_legs && !left.empty()) {
      std::vector<Candidate> all;
      for (const Line& line : lines) {
        if (auto c = candidate(line, left, p)) all.push_back(*c);
      }
      double most = 0.0;
      for (const Candidate& c : all) most = std::max(most, c.gain_m2);
      std::optional<Candidate> best;
      for (const Candidate& c : all) {
        if (c.gain_m2 < 0.99 * most) continue;
        if (!best || c.offset_m > best->offset_m + 1e-9 ||
            (std::abs(c.offset_m - best->offset_m) <= 1e-9 && c.leg.leg.length_m() < best->leg.leg.length_m())) {
          best = c;
        }
      }
      if (!best) break;
      legs.push_back(best->leg);
      std::erase_if(left, [&](const Sample& x) { return in_swath(best->leg.leg, p.half_band_m, x.p); });
    }
    if (left.empty()) break;
  }
  return legs;
}

}  // namespace auvplan::generator
