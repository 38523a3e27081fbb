#include "planner/system/dispatcher.hpp"

#include <cmath>
#include <numbers>

namespace auvplan::system {

using generator::Activity;
using generator::PathSegment;
using nlohmann::json;

namespace {

json position(double x, double y, double depth) { return json{{"x_m", x}, {"y_m", y}, {"depth_m", depth}}; }

json point_of(const PathSegment& s, bool end) {
  const auto& p = end ? s.end : s.start;
  return position(p.x_m, p.y_m, end ? s.end_depth_m : s.start_depth_m);
}

}  // namespace

json dispatcher_actions(const generator::Mission& m, const generator::Path& path, double spacing) {
  json actions = json::array();
  const auto add = [&](std::string type, double t0, double t1, const std::string& step, json extra) {
    json a{{"type", std::move(type)}, {"t_start_s", t0}, {"t_end_s", t1}, {"step", step}};
    for (auto& [k, v] : extra.items()) a[k] = v;
    actions.push_back(std::move(a));
  };
  add("goto", 0.0, 0.0, "", json{{"to", position(m.start.x_m, m.start.y_m, m.depth_m)},
                                 {"heading_deg", std::fmod(450.0 - m.start.heading_rad * 180.0 / std::numbers::pi, 360.0)}});
  const auto samples = path.sample(spacing);
  std::vector<double> seg_start(path.segments.size() + 1, 0.0);
  for (std::size_t i = 0; i < path.segments.size(); ++i) seg_start[i + 1] = seg_start[i] + path.segments[i].duration_s;

  // A GPS fix's time at the surface, from reaching it to leaving it, is one surface_gps_fix: the maximal run of
  // GPS segments at depth 0 (moving at the surface for d_gps, and the hold for the surface time).
  const auto at_surface = [&](std::size_t k) {
    const PathSegment& q = path.segments[k];
    return q.activity == Activity::GpsFix &&
           (q.kind == PathSegment::Kind::SurfaceHold || (q.start_depth_m == 0.0 && q.end_depth_m == 0.0));
  };
  const auto run_starts = [&](std::size_t k) { return at_surface(k) && (k == 0 || !at_surface(k - 1)); };
  const auto run_end = [&](std::size_t k) {
    while (k + 1 < path.segments.size() && at_surface(k + 1)) ++k;
    return k;
  };
  bool sonar = false;
  std::size_t i = 0;
  while (i < path.segments.size()) {
    const PathSegment& s = path.segments[i];
    const double t0 = seg_start[i];
    if (s.kind == PathSegment::Kind::SurfaceHold) {
      if (s.activity == Activity::Communicate) {
        add("hold_position", t0, t0 + s.duration_s, s.action, json{{"at", point_of(s, false)}});
        add("communicate", t0, t0 + s.duration_s, s.action, json{{"at", point_of(s, false)}});
      } else if (run_starts(i)) {
        const std::size_t e = run_end(i);
        add("surface_gps_fix", t0, seg_start[e + 1], s.action,
            json{{"from", point_of(s, false)}, {"to", point_of(path.segments[e], true)}});
      }
      ++i;
      continue;
    }
    if (s.sonar_on() != sonar) {
      sonar = s.sonar_on();
      add(sonar ? "sensor_on" : "sensor_off", t0, t0, s.action, json{{"sensor", "side_scan_sonar"}});
    }
    // A run of moving segments of one step with the same sonar state.
    std::size_t j = i;
    while (j < path.segments.size() && path.segments[j].kind != PathSegment::Kind::SurfaceHold &&
           path.segments[j].action == s.action && path.segments[j].sonar_on() == s.sonar_on()) {
      ++j;
    }
    json points = json::array();
    for (const auto& p : samples) {
      if (p.segment >= i && p.segment < j) points.push_back({p.x_m, p.y_m, p.depth_m, p.time_s});
    }
    add("follow_path", t0, seg_start[j], s.action,
        json{{"from", point_of(s, false)}, {"to", point_of(path.segments[j - 1], true)}, {"speed_mps", s.speed_mps},
             {"points", points}, {"points_format", "[x_m, y_m, depth_m, t_s]"}});
    // The surface part of a GPS transit without a hold: the segments at depth 0.
    for (std::size_t k = i; k < j; ++k) {
      if (!run_starts(k)) continue;
      const std::size_t e = run_end(k);
      add("surface_gps_fix", seg_start[k], seg_start[e + 1], path.segments[k].action,
          json{{"from", point_of(path.segments[k], false)}, {"to", point_of(path.segments[e], true)}});
    }
    i = j;
  }
  if (sonar) add("sensor_off", seg_start.back(), seg_start.back(), "", json{{"sensor", "side_scan_sonar"}});
  return json{{"format", "auvplan-actions-1"},
              {"frame", "local east-north metres, depth down; times from the start of the mission"},
              {"duration_s", seg_start.back()},
              {"actions", actions}};
}

}  // namespace auvplan::system
