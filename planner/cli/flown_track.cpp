#include "planner/cli/flown_track.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace auvplan::cli {

std::string track_csv(const std::vector<TrackSample>& track) {
  std::string out = "t_s,lat_deg,lon_deg,depth_m,maneuver,cross_track_m,straight_leg,approach\n";
  char line[256];
  for (const TrackSample& s : track) {
    char cross[32] = "";
    if (s.cross_track_m) std::snprintf(cross, sizeof cross, "%.3f", *s.cross_track_m);
    std::snprintf(line, sizeof line, "%.3f,%.8f,%.8f,%.3f,%s,%s,%d,%d\n", s.t_s, s.lat_deg, s.lon_deg, s.depth_m,
                  s.man_id.c_str(), cross, s.straight_leg ? 1 : 0, s.approach ? 1 : 0);
    out += line;
  }
  return out;
}

std::string track_geojson(const std::vector<TrackSample>& track, const PlannedRoute* route) {
  nlohmann::json flown = nlohmann::json::array();
  for (const TrackSample& s : track) flown.push_back({s.lon_deg, s.lat_deg});
  nlohmann::json features = nlohmann::json::array();
  features.push_back({{"type", "Feature"},
                      {"properties", {{"name", "flown track"}, {"samples", track.size()}}},
                      {"geometry", {{"type", "LineString"}, {"coordinates", flown}}}});
  if (route) {
    nlohmann::json planned = nlohmann::json::array();
    for (const RouteManeuver& m : route->maneuvers()) {
      for (const generator::Point2& p : m.points) {
        const generator::LonLat g = generator::to_geographic(route->origin(), p);
        planned.push_back({g.lon_deg, g.lat_deg});
      }
    }
    features.push_back({{"type", "Feature"},
                        {"properties", {{"name", "planned route"}}},
                        {"geometry", {{"type", "LineString"}, {"coordinates", planned}}}});
  }
  return nlohmann::json{{"type", "FeatureCollection"}, {"features", features}}.dump(1) + "\n";
}

CrossTrackStats cross_track_stats(const std::vector<TrackSample>& track, bool straight_legs_only) {
  std::vector<double> errors;
  for (const TrackSample& s : track) {
    if (!s.cross_track_m || s.approach || (straight_legs_only && !s.straight_leg)) continue;
    errors.push_back(*s.cross_track_m);
  }
  CrossTrackStats stats;
  stats.samples = errors.size();
  if (errors.empty()) return stats;
  std::sort(errors.begin(), errors.end());
  // The nearest-rank 95th percentile.
  const auto rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(errors.size())));
  stats.p95_m = errors[std::max<std::size_t>(rank, 1) - 1];
  stats.max_m = errors.back();
  return stats;
}

std::vector<ManeuverFlown> maneuvers_flown(const std::vector<TrackSample>& track, const PlannedRoute& route,
                                           double end_s) {
  std::vector<ManeuverFlown> out;
  for (const TrackSample& s : track) {
    if (s.man_id.empty()) continue;
    if (out.empty() || out.back().id != s.man_id) {
      if (!out.empty()) out.back().flown_s = s.t_s - out.back().started_s;
      ManeuverFlown m;
      m.id = s.man_id;
      m.started_s = s.t_s;
      if (const auto i = route.index_of(s.man_id)) {
        m.kind = route.maneuvers()[*i].kind;
        m.planned_s = route.maneuvers()[*i].planned_s;
      }
      out.push_back(std::move(m));
    }
    if (s.cross_track_m && !s.approach) {
      out.back().cross_track_max_m = std::max(out.back().cross_track_max_m.value_or(0.0), *s.cross_track_m);
    }
  }
  if (!out.empty()) out.back().flown_s = std::max(0.0, end_s - out.back().started_s);
  return out;
}

}  // namespace auvplan::cli
