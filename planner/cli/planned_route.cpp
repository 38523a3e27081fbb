#include "planner/cli/planned_route.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <variant>

#include "generator/imc/message.hpp"

namespace auvplan::cli {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

double distance(generator::Point2 a, generator::Point2 b) {
  return std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
}

// The time the plan gives a maneuver (RouteManeuver::planned_s); `from`: where the previous maneuver ends.
std::optional<double> planned_time(const imc::PlanManeuver& pm, const RouteManeuver& m,
                                   std::optional<generator::Point2> from) {
  if (!pm.data.has_value()) return std::nullopt;
  const auto way_s = [&](float speed) {
    return from && !m.points.empty() && speed > 0.0f ? distance(*from, m.points.front()) / speed : 0.0;
  };
  if (const auto* f = pm.data->get_if<imc::FollowPath>()) {
    if (f->speed > 0.0f) return m.length_m / f->speed;
  } else if (const auto* p = pm.data->get_if<imc::PopUp>()) {
    return p->duration + way_s(p->speed);
  } else if (const auto* g = pm.data->get_if<imc::Goto>()) {
    return way_s(g->speed);
  } else if (const auto* l = pm.data->get_if<imc::Loiter>()) {
    if (l->duration > 0) return static_cast<double>(l->duration);
  } else if (const auto* k = pm.data->get_if<imc::StationKeeping>()) {
    if (k->duration > 0) return static_cast<double>(k->duration);
  }
  return std::nullopt;
}

}  // namespace

std::optional<generator::Point2> PlannedRoute::previous_end() const {
  for (auto it = maneuvers_.rbegin(); it != maneuvers_.rend(); ++it) {
    if (!it->points.empty()) return it->points.back();
  }
  return std::nullopt;
}

generator::Point2 PlannedRoute::local(double lat_rad, double lon_rad, double north_m, double east_m) const {
  const generator::Point2 base = generator::to_local(origin_, {lon_rad / kDegree, lat_rad / kDegree});
  return {base.x_m + east_m, base.y_m + north_m};
}

PlannedRoute::PlannedRoute(const imc::PlanSpecification& plan, generator::GeoOrigin origin) : origin_(origin) {
  for (const imc::PlanManeuver& pm : plan.maneuvers) {
    RouteManeuver m;
    m.id = pm.maneuver_id;
    if (pm.data.has_value()) {
      m.kind = std::string(pm.data->name());
      std::visit(
          [&](const auto& data) {
            using T = std::decay_t<decltype(data)>;
            if constexpr (std::is_same_v<T, imc::FollowPath>) {
              for (const imc::PathPoint& p : data.points) m.points.push_back(local(data.lat, data.lon, p.x, p.y));
              m.follows_path = !m.points.empty();
              m.straight_level_leg = data.points.size() == 2 && data.points[0].z == data.points[1].z;
            } else if constexpr (std::is_same_v<T, imc::PopUp>) {
              if (!imc::has_flag(data.flags, imc::PopUpFlags::CurrentPosition)) {
                m.points.push_back(local(data.lat, data.lon, 0.0, 0.0));
              }
            } else if constexpr (std::is_same_v<T, imc::Goto> || std::is_same_v<T, imc::Loiter> ||
                                 std::is_same_v<T, imc::StationKeeping>) {
              m.points.push_back(local(data.lat, data.lon, 0.0, 0.0));
            }
          },
          pm.data->value);
    }
    for (std::size_t k = 1; k < m.points.size(); ++k) m.length_m += distance(m.points[k - 1], m.points[k]);
    m.planned_s = planned_time(pm, m, previous_end());
    maneuvers_.push_back(std::move(m));
  }
  // Lengths after each maneuver, from the end back: a maneuver's own length and the link from the last point before it.
  after_m_.assign(maneuvers_.size(), 0.0);
  double after = 0.0;
  std::optional<generator::Point2> next_start;
  for (std::size_t i = maneuvers_.size(); i-- > 0;) {
    after_m_[i] = after;
    const RouteManeuver& m = maneuvers_[i];
    if (m.points.empty()) continue;
    if (next_start) after += distance(m.points.back(), *next_start);
    after += m.length_m;
    next_start = m.points.front();
  }
}

std::optional<std::size_t> PlannedRoute::index_of(const std::string& id) const {
  for (std::size_t i = 0; i < maneuvers_.size(); ++i) {
    if (maneuvers_[i].id == id) return i;
  }
  return std::nullopt;
}

RouteFix PlannedRoute::locate(std::size_t i, generator::Point2 p) const {
  const std::vector<generator::Point2>& pts = maneuvers_.at(i).points;
  if (pts.size() == 1) return {distance(p, pts[0]), distance(p, pts[0])};
  RouteFix best{std::numeric_limits<double>::infinity(), 0.0};
  double before = 0.0;  // the polyline's length before segment k
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const generator::Point2 a = pts[k - 1], b = pts[k];
    const double len = distance(a, b);
    double t = 0.0;
    if (len > 0.0)
      t = std::clamp(((p.x_m - a.x_m) * (b.x_m - a.x_m) + (p.y_m - a.y_m) * (b.y_m - a.y_m)) / (len * len), 0.0, 1.0);
    const generator::Point2 q{a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)};
    const double d = distance(p, q);
    if (d < best.cross_track_m) best = {d, maneuvers_[i].length_m - before - t * len};
    before += len;
  }
  return best;
}

double PlannedRoute::plan_to_go_m(std::size_t i, generator::Point2 p) const {
  const RouteManeuver& m = maneuvers_.at(i);
  double to_go = m.points.empty() ? 0.0 : locate(i, p).to_go_m;
  // The link to the next maneuver with a place.
  for (std::size_t j = i + 1; j < maneuvers_.size(); ++j) {
    if (maneuvers_[j].points.empty()) continue;
    const generator::Point2 from = m.points.empty() ? p : m.points.back();
    to_go += distance(from, maneuvers_[j].points.front());
    break;
  }
  return to_go + after_m_[i];
}

}  // namespace auvplan::cli
