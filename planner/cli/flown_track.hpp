#pragma once
// The track a vehicle flew under `dispatch`, as files (CSV for scripts, GeoJSON beside the plan's path.geojson) and as
// the statistics its summary reports.
#include <optional>
#include <string>
#include <vector>

#include "planner/cli/dispatch_session.hpp"

namespace auvplan::cli {

// t_s,lat_deg,lon_deg,depth_m,maneuver,cross_track_m,straight_leg,approach (cross_track_m empty where the maneuver has
// no path to measure against).
std::string track_csv(const std::vector<TrackSample>& track);
// A FeatureCollection: the flown track and the planned route, both LineStrings in lon/lat.
std::string track_geojson(const std::vector<TrackSample>& track, const PlannedRoute* route);

struct CrossTrackStats {
  std::size_t samples = 0;
  std::optional<double> p95_m, max_m;
};
// Over the samples with a cross-track error, not approaching the first point; `straight_legs_only` keeps those on
// straight level legs (the survey legs).
CrossTrackStats cross_track_stats(const std::vector<TrackSample>& track, bool straight_legs_only);

// Each maneuver as flown: from its first sample to the next maneuver's first (the last to `end_s`), with the time
// the plan gives it and its largest cross-track error (none where it has no path or only approach samples).
struct ManeuverFlown {
  std::string id, kind;
  double started_s = 0.0, flown_s = 0.0;
  std::optional<double> planned_s, cross_track_max_m;
};
std::vector<ManeuverFlown> maneuvers_flown(const std::vector<TrackSample>& track, const PlannedRoute& route,
                                           double end_s);

}  // namespace auvplan::cli
