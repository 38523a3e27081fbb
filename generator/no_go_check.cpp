#include "generator/no_go_check.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator/geometry.hpp"

namespace auvplan::generator {
namespace {

// Even-odd ray casting; points within 1e-6 m of an edge count as outside (on the boundary).
bool strictly_in_ring(const Polygon2& ring, Point2 p) {
  bool in = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Point2 a = ring[i], b = ring[j];
    const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, length2 = dx * dx + dy * dy;
    const double t =
        length2 > 0.0 ? std::clamp(((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / length2, 0.0, 1.0) : 0.0;
    if (std::hypot(a.x_m + t * dx - p.x_m, a.y_m + t * dy - p.y_m) < 1e-6) return false;
    if ((a.y_m > p.y_m) != (b.y_m > p.y_m) && p.x_m < a.x_m + (p.y_m - a.y_m) * dx / dy) in = !in;
  }
  return in;
}

}  // namespace

NoGoCheck::NoGoCheck(const Mission& m) {
  if (!m.no_go.empty()) zones_ = grown_no_go(m);
}

bool NoGoCheck::inside(Point2 p) const {
  for (const SurveyArea& z : zones_) {
    if (!strictly_in_ring(z.outline, p)) continue;
    bool in_hole = false;
    for (const Polygon2& h : z.holes) in_hole = in_hole || strictly_in_ring(h, p);
    if (!in_hole) return true;
  }
  return false;
}

bool NoGoCheck::near(Point2 p, double margin_m) const {
  if (inside(p)) return true;
  for (const SurveyArea& z : zones_) {
    if (distance_to_polygon_m(z.outline, p) < margin_m) return true;
    for (const Polygon2& h : z.holes) {
      if (distance_to_polygon_m(h, p) < margin_m) return true;
    }
  }
  return false;
}

bool NoGoCheck::enters(const DubinsPath& path, double step_m) const {
  if (zones_.empty()) return false;
  const double length = path.length_m();
  const int n = static_cast<int>(std::ceil(length / step_m));
  const double margin = length / std::max(n, 1) / 2.0 + 1e-6;
  for (int i = 0; i <= n; ++i) {
    const Pose2 p = path.at(length * i / std::max(n, 1));
    if (near({p.x_m, p.y_m}, margin)) return true;
  }
  return false;
}

bool NoGoCheck::enters(const GpsTransit& transit, double turn_radius_m, double step_m) const {
  if (zones_.empty()) return false;
  const double loop = 2.0 * std::numbers::pi * turn_radius_m;
  const int n = static_cast<int>(std::ceil(loop / step_m));
  for (int i = 0; transit.loops > 0 && i <= n; ++i) {
    const Pose2 p = advance(transit.dubins.start, transit.loop_turn, turn_radius_m, loop * i / n);
    if (near({p.x_m, p.y_m}, loop / n / 2.0 + 1e-6)) return true;
  }
  return enters(transit.dubins, step_m);
}

}  // namespace auvplan::generator
