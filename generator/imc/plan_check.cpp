#include "generator/imc/plan_check.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <type_traits>

#include "generator/imc/message.hpp"

namespace auvplan::imc {
namespace {

constexpr double kEarthRadiusM = 6371008.8;  // mean radius: a haversine distance, for a sanity bound

double distance_m(double lat1, double lon1, double lat2, double lon2) {
  const double a = std::pow(std::sin((lat2 - lat1) / 2), 2) +
                   std::cos(lat1) * std::cos(lat2) * std::pow(std::sin((lon2 - lon1) / 2), 2);
  return 2.0 * kEarthRadiusM * std::asin(std::min(1.0, std::sqrt(a)));
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

struct Checker {
  const PlanLimits& limits;
  std::vector<PlanIssue> issues;

  void add(const std::string& where, const std::string& what) { issues.push_back({where, what}); }

  // False when lat/lon are not radians at all (then a path's points are not placed from them).
  bool position(const std::string& where, double lat, double lon) {
    if (!std::isfinite(lat) || !std::isfinite(lon) || std::abs(lat) > std::numbers::pi / 2 ||
        std::abs(lon) > std::numbers::pi) {
      add(where, "lat/lon " + number(lat) + ", " + number(lon) +
                     " are not radians within [-pi/2, pi/2] x [-pi, pi] (degrees given as radians?)");
      return false;
    }
    if (limits.home) {
      const double d = distance_m(limits.home->lat_rad, limits.home->lon_rad, lat, lon);
      if (d > limits.home->max_distance_m) {
        add(where, "is " + number(d) + " m from home, beyond the " + number(limits.home->max_distance_m) +
                       " m allowed (degrees given as radians, or the wrong place?)");
      }
    }
    return true;
  }

  void vertical(const std::string& where, float z, ZUnits units) {
    if (units != ZUnits::Depth && units != ZUnits::Altitude) {
      add(where, "z_units must be DEPTH or ALTITUDE (with NONE DUNE times out waiting for a vertical control mode)");
    }
    if (!std::isfinite(z)) add(where, "z is not a number");
    if (units == ZUnits::Depth) depth(where, z);
  }

  void depth(const std::string& where, double z) {
    if (z < 0.0) add(where, "depth " + number(z) + " m is above the surface");
    if (z > limits.max_depth_m) {
      add(where, "depth " + number(z) + " m is beyond the vehicle's limit of " + number(limits.max_depth_m) + " m");
    }
  }

  void speed(const std::string& where, float speed, SpeedUnits units) {
    if (!std::isfinite(speed) || speed <= 0.0f) add(where, "speed " + number(speed) + " is not positive");
    if (units != SpeedUnits::MetersPerSecond) add(where, "speed_units must be METERS_PS (auvplan plans in m/s)");
  }

  void maneuver(const std::string& where, const FollowPath& f) {
    const bool placed = position(where, f.lat, f.lon);
    vertical(where, f.z, f.z_units);
    speed(where, f.speed, f.speed_units);
    if (f.points.empty()) add(where, "has no path points");
    const double cos_lat = std::cos(f.lat);
    for (std::size_t i = 0; i < f.points.size(); ++i) {
      const PathPoint& p = f.points[i];
      const std::string at = where + " point " + std::to_string(i);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        add(at, "is not a number");
        continue;
      }
      // DUNE checks no point: each point's own depth and place.
      if (f.z_units == ZUnits::Depth) depth(at, static_cast<double>(f.z) + p.z);
      if (placed && limits.home) {
        position(at, f.lat + p.x / kEarthRadiusM, f.lon + p.y / (kEarthRadiusM * cos_lat));
      }
    }
  }
  void maneuver(const std::string& where, const PopUp& p) {
    if (!has_flag(p.flags, PopUpFlags::CurrentPosition)) (void)position(where, p.lat, p.lon);
    vertical(where, p.z, p.z_units);
    speed(where, p.speed, p.speed_units);
  }
  // Goto, Loiter, StationKeeping: a place, a vertical reference and a speed, and nothing else to check.
  template <class M>
  requires std::is_same_v<M, Goto> || std::is_same_v<M, Loiter> || std::is_same_v<M, StationKeeping>
  void maneuver(const std::string& where, const M& m) {
    (void)position(where, m.lat, m.lon);
    vertical(where, m.z, m.z_units);
    speed(where, m.speed, m.speed_units);
  }
  template <class M>
  void maneuver(const std::string& where, const M&) {
    add(where, "is not a maneuver auvplan sends (FollowPath, PopUp, Goto, Loiter, StationKeeping)");
  }
};

}  // namespace

std::vector<PlanIssue> check_plan(const PlanSpecification& plan, const PlanLimits& limits) {
  Checker c{limits, {}};
  if (plan.maneuvers.empty()) c.add("plan", "has no maneuvers");
  std::map<std::string, int> ids;
  for (const PlanManeuver& m : plan.maneuvers) ++ids[m.maneuver_id];
  for (const auto& [id, n] : ids) {
    if (n > 1) c.add("maneuver " + id, "the id is used by " + std::to_string(n) + " maneuvers");
    if (id.empty()) c.add("plan", "a maneuver has an empty id");
  }
  if (!plan.maneuvers.empty() && !ids.contains(plan.start_man_id)) {
    c.add("plan", "start_man_id \"" + plan.start_man_id + "\" names no maneuver");
  }
  std::set<std::string> reached;
  for (std::size_t i = 0; i < plan.transitions.size(); ++i) {
    const PlanTransition& t = plan.transitions[i];
    const std::string where = "transition " + std::to_string(i);
    if (!ids.contains(t.source_man)) c.add(where, "source_man \"" + t.source_man + "\" names no maneuver");
    if (!ids.contains(t.dest_man)) c.add(where, "dest_man \"" + t.dest_man + "\" names no maneuver");
    reached.insert(t.dest_man);
  }
  for (const PlanManeuver& m : plan.maneuvers) {
    if (m.maneuver_id != plan.start_man_id && !reached.contains(m.maneuver_id)) {
      c.add("maneuver " + m.maneuver_id, "has no incoming transition and is not the start maneuver");
    }
    if (!m.data.has_value()) {
      c.add("maneuver " + m.maneuver_id, "has no maneuver data");
      continue;
    }
    const std::string where = "maneuver " + m.maneuver_id + " (" + std::string(m.data->name()) + ")";
    std::visit([&](const auto& data) { c.maneuver(where, data); }, m.data->value);
  }
  return c.issues;
}

}  // namespace auvplan::imc
