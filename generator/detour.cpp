#include "generator/detour.hpp"

#include <cmath>
#include <limits>
#include <queue>

namespace auvplan::generator {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMarginM = 5.0;  // beyond the turning radius, between a detour point and its zone

double distance(Point2 a, Point2 b) {
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

double cross(Point2 o, Point2 a, Point2 b) {
  return (a.x_m - o.x_m) * (b.y_m - o.y_m) - (a.y_m - o.y_m) * (b.x_m - o.x_m);
}

bool properly_cross(Point2 a, Point2 b, Point2 c, Point2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

double heading(Point2 a, Point2 b) {
  return std::atan2(b.y_m - a.y_m, b.x_m - a.x_m);
}

}  // namespace

std::vector<DubinsPath> detour_paths(const Pose2& from, const Pose2& to, const std::vector<Point2>& via,
                                     double radius_m) {
  std::vector<DubinsPath> paths;
  Pose2 at = from;
  for (std::size_t i = 0; i < via.size(); ++i) {
    const Point2 before = i == 0 ? Point2{from.x_m, from.y_m} : via[i - 1];
    const Point2 after = i + 1 < via.size() ? via[i + 1] : Point2{to.x_m, to.y_m};
    const double in = heading(before, via[i]), out = heading(via[i], after);
    const double half_turn = std::remainder(out - in, 2.0 * std::acos(-1.0)) / 2.0;
    const Pose2 next{via[i].x_m, via[i].y_m, in + half_turn};
    paths.push_back(dubins_shortest(at, next, radius_m));
    at = next;
  }
  paths.push_back(dubins_shortest(at, to, radius_m));
  return paths;
}

DetourPlanner::DetourPlanner(const NoGoCheck& check, double radius_m) : check_(check), radius_m_(radius_m) {
  const double offset = radius_m + kMarginM;
  const auto add_ring = [&](const Polygon2& ring) {
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point2 p = ring[(i + n - 1) % n], v = ring[i], q = ring[(i + 1) % n];
      // Out along the bisector of the two edges' outward normals (the ring is counter-clockwise: outward is right).
      const double lp = distance(p, v), lq = distance(v, q);
      if (lp < 1e-9 || lq < 1e-9) continue;
      const Point2 np{(v.y_m - p.y_m) / lp, -(v.x_m - p.x_m) / lp}, nq{(q.y_m - v.y_m) / lq, -(q.x_m - v.x_m) / lq};
      Point2 b{np.x_m + nq.x_m, np.y_m + nq.y_m};
      const double lb = std::hypot(b.x_m, b.y_m);
      if (lb < 1e-9) continue;
      b = {b.x_m / lb, b.y_m / lb};
      const Point2 node{v.x_m + offset * b.x_m, v.y_m + offset * b.y_m};
      if (!check_.inside(node)) nodes_.push_back(node);
    }
  };
  for (const SurveyArea& z : check_.zones()) add_ring(z.outline);  // zone holes are not places to go round
  between_.assign(nodes_.size(), std::vector<double>(nodes_.size(), kInfinity));
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    for (std::size_t j = i + 1; j < nodes_.size(); ++j) {
      if (visible(nodes_[i], nodes_[j])) between_[i][j] = between_[j][i] = distance(nodes_[i], nodes_[j]);
    }
  }
}

bool DetourPlanner::visible(Point2 a, Point2 b) const {
  for (const SurveyArea& z : check_.zones()) {
    const auto ring_crossed = [&](const Polygon2& ring) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        if (properly_cross(a, b, ring[i], ring[(i + 1) % ring.size()])) return true;
      }
      return false;
    };
    if (ring_crossed(z.outline)) return false;
  }
  return !check_.inside({(a.x_m + b.x_m) / 2.0, (a.y_m + b.y_m) / 2.0});
}

std::optional<std::vector<Point2>> DetourPlanner::find(const Pose2& from, const Pose2& to) const {
  // Dijkstra over the nodes, with `from` as node n and `to` as node n + 1.
  const std::size_t n = nodes_.size(), source = n, target = n + 1;
  const Point2 a{from.x_m, from.y_m}, b{to.x_m, to.y_m};
  const auto point = [&](std::size_t i) { return i < n ? nodes_[i] : i == source ? a : b; };
  const auto edge = [&](std::size_t i, std::size_t j) {
    if (i < n && j < n) return between_[i][j];
    return visible(point(i), point(j)) ? distance(point(i), point(j)) : kInfinity;
  };
  std::vector<double> best(n + 2, kInfinity);
  std::vector<std::size_t> previous(n + 2, n + 2);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  best[source] = 0.0;
  open.push({0.0, source});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > best[i]) continue;
    if (i == target) break;
    for (std::size_t j = 0; j < n + 2; ++j) {
      if (j == i || j == source) continue;
      const double e = edge(i, j);
      if (e == kInfinity || d + e >= best[j]) continue;
      best[j] = d + e;
      previous[j] = i;
      open.push({best[j], j});
    }
  }
  if (best[target] == kInfinity) return std::nullopt;
  std::vector<Point2> via;
  for (std::size_t i = previous[target]; i != source; i = previous[i]) via.insert(via.begin(), nodes_[i]);
  if (via.empty()) return std::nullopt;  // the straight line is clear: the direct Dubins path's turns are not
  for (const DubinsPath& p : detour_paths(from, to, via, radius_m_)) {
    if (check_.enters(p)) return std::nullopt;
  }
  return via;
}

}  // namespace auvplan::generator
