#include "generator/imc_plan.hpp"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

#include "generator/geodesy.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

using nlohmann::json;
constexpr double kRad = std::numbers::pi / 180.0;

struct Group {
  std::string action;
  std::vector<PathSegment> segments;
};

json follow_path(const Mission& m, const std::vector<PathSegment>& segs, double spacing) {
  Path part;
  part.segments = segs;
  const auto samples = part.sample(spacing);
  const PathSample& ref = samples.front();
  const LonLat g = to_geographic(*m.origin, {ref.x_m, ref.y_m});
  json points = json::array();
  double speed = 0.0, length = 0.0, duration = 0.0;
  for (const PathSegment& s : segs) {
    length += s.length_m;
    duration += s.duration_s;
  }
  speed = duration > 0.0 ? length / duration : m.vehicle.transit_speed_mps;
  for (const PathSample& s : samples) {
    // IMC offsets: x north, y east, z down, from the reference.
    points.push_back({{"abbrev", "PathPoint"},
                      {"x", std::round((s.y_m - ref.y_m) * 100.0) / 100.0},
                      {"y", std::round((s.x_m - ref.x_m) * 100.0) / 100.0},
                      {"z", std::round((s.depth_m - ref.depth_m) * 100.0) / 100.0}});
  }
  return {{"abbrev", "FollowPath"},
          {"timeout", static_cast<int>(std::ceil(duration * 2.0 + 60.0))},
          {"lat", g.lat_deg * kRad},
          {"lon", g.lon_deg * kRad},
          {"z", ref.depth_m},
          {"z_units", "DEPTH"},
          {"speed", std::round(speed * 1000.0) / 1000.0},
          {"speed_units", "METERS_PS"},
          {"points", points},
          {"custom", ""}};
}

}  // namespace

std::string to_imc_plan(const Mission& m, const Path& path, const std::string& plan_id, double spacing) {
  if (!m.origin) {
    throw model::InputError("IMC plan: the mission has no geographic origin (give it in wgs84 or add /origin)");
  }
  std::vector<Group> groups;
  for (const PathSegment& s : path.segments) {
    if (groups.empty() || groups.back().action != s.action) groups.push_back({s.action, {}});
    groups.back().segments.push_back(s);
  }
  json maneuvers = json::array(), transitions = json::array();
  const auto add = [&](json data) {
    const std::string id = std::to_string(maneuvers.size() + 1);
    if (!maneuvers.empty()) {
      transitions.push_back({{"abbrev", "PlanTransition"},
                             {"source_man", maneuvers.back()["maneuver_id"]},
                             {"dest_man", id},
                             {"conditions", "ManeuverIsDone"},
                             {"actions", json::array()}});
    }
    maneuvers.push_back({{"abbrev", "PlanManeuver"},
                         {"maneuver_id", id},
                         {"data", std::move(data)},
                         {"start_actions", json::array()},
                         {"end_actions", json::array()}});
  };
  for (const Group& g : groups) {
    const bool gps = g.segments.front().activity == Activity::GpsFix;
    if (!gps) {
      add(follow_path(m, g.segments, spacing));
      continue;
    }
    // Up to the surface and the fix (PopUp), then the descent (FollowPath).
    std::size_t first_down = g.segments.size();
    double surface_s = 0.0;
    for (std::size_t i = 0; i < g.segments.size(); ++i) {
      const PathSegment& s = g.segments[i];
      if (s.start_depth_m == 0.0 && s.end_depth_m == 0.0) surface_s += s.duration_s;
      if (s.end_depth_m > s.start_depth_m) {
        first_down = i;
        break;
      }
    }
    const PathSegment& up_end = g.segments[first_down == 0 ? 0 : first_down - 1];
    const LonLat at = to_geographic(*m.origin, {up_end.end.x_m, up_end.end.y_m});
    add({{"abbrev", "PopUp"},
         {"timeout", static_cast<int>(std::ceil(surface_s * 2.0 + 300.0))},
         {"lat", at.lat_deg * kRad},
         {"lon", at.lon_deg * kRad},
         {"z", m.depth_m},
         {"z_units", "DEPTH"},
         {"speed", m.vehicle.transit_speed_mps},
         {"speed_units", "METERS_PS"},
         {"duration", static_cast<int>(std::ceil(surface_s))},
         {"radius", m.vehicle.min_turn_radius_m},
         {"flags", "FLG_WAIT_AT_SURFACE"},
         {"custom", ""}});
    if (first_down < g.segments.size()) {
      add(follow_path(m, std::vector<PathSegment>(g.segments.begin() + static_cast<std::ptrdiff_t>(first_down),
                                                  g.segments.end()),
                      spacing));
    }
  }
  json plan{{"abbrev", "PlanSpecification"},
            {"plan_id", plan_id},
            {"description", "auvplan: " + m.name},
            {"vnamespace", ""},
            {"variables", json::array()},
            {"start_man_id", maneuvers.empty() ? "" : "1"},
            {"maneuvers", maneuvers},
            {"transitions", transitions},
            {"start_actions", json::array()},
            {"end_actions", json::array()}};
  return plan.dump(1) + "\n";
}

}  // namespace auvplan::generator
