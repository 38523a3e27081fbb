#include "generator/imc_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator/geodesy.hpp"
#include "generator/imc/codec.hpp"
#include "generator/imc/json.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

struct Group {
  std::string action;
  std::vector<PathSegment> segments;
};

float centimetres(double metres) {
  return static_cast<float>(std::round(metres * 100.0) / 100.0);
}

// Seconds as IMC's uint16_t: rounded up, at most 65535.
std::uint16_t seconds_u16(double s) {
  return static_cast<std::uint16_t>(std::clamp(std::ceil(s), 0.0, 65535.0));
}

// The points a FollowPath needs: a level straight segment by its end alone (the vehicle flies straight between
// points), turns and depth changes every `spacing` metres, no point twice in a row.
std::vector<PathSample> path_points(const std::vector<PathSegment>& segs, double spacing) {
  std::vector<PathSample> out;
  for (const PathSegment& seg : segs) {
    Path one;
    one.segments = {seg};
    const bool level_straight = seg.kind == PathSegment::Kind::Straight && seg.start_depth_m == seg.end_depth_m;
    const std::vector<PathSample> samples = one.sample(level_straight ? seg.length_m + 1.0 : spacing);
    for (const PathSample& p : samples) {
      if (!out.empty() && std::abs(p.x_m - out.back().x_m) < 0.005 && std::abs(p.y_m - out.back().y_m) < 0.005 &&
          std::abs(p.depth_m - out.back().depth_m) < 0.005) {
        continue;
      }
      out.push_back(p);
    }
  }
  return out;
}

imc::FollowPath follow_path(const Mission& m, const std::vector<PathSegment>& segs, double spacing) {
  const std::vector<PathSample> samples = path_points(segs, spacing);
  const PathSample& ref = samples.front();
  const LonLat g = to_geographic(*m.origin, {ref.x_m, ref.y_m});
  double length = 0.0, duration = 0.0;
  for (const PathSegment& s : segs) {
    length += s.length_m;
    duration += s.duration_s;
  }
  imc::FollowPath f;
  f.timeout = seconds_u16(duration * 2.0 + 60.0);
  f.lat = g.lat_deg * kRad;
  f.lon = g.lon_deg * kRad;
  f.z = static_cast<float>(ref.depth_m);
  f.z_units = imc::ZUnits::Depth;
  const double speed = duration > 0.0 ? length / duration : m.vehicle.transit_speed_mps;
  f.speed = static_cast<float>(std::round(speed * 1000.0) / 1000.0);
  f.speed_units = imc::SpeedUnits::MetersPerSecond;
  for (const PathSample& s : samples) {
    // IMC offsets: x north, y east, z down, from the reference.
    f.points.push_back(
        {centimetres(s.y_m - ref.y_m), centimetres(s.x_m - ref.x_m), centimetres(s.depth_m - ref.depth_m)});
  }
  return f;
}

}  // namespace

imc::PlanSpecification imc_plan(const Mission& m, const Path& path, const std::string& plan_id, double spacing) {
  if (!m.origin) {
    throw model::InputError("IMC plan: the mission has no geographic origin (give it in wgs84 or add /origin)");
  }
  std::vector<Group> groups;
  for (const PathSegment& s : path.segments) {
    if (groups.empty() || groups.back().action != s.action) groups.push_back({s.action, {}});
    groups.back().segments.push_back(s);
  }
  imc::PlanSpecification plan;
  plan.plan_id = plan_id;
  plan.description = "auvplan: " + m.name;
  const auto add = [&](imc::Message data) {
    const std::string id = std::to_string(plan.maneuvers.size() + 1);
    if (!plan.maneuvers.empty())
      plan.transitions.push_back({plan.maneuvers.back().maneuver_id, id, "ManeuverIsDone", {}});
    plan.maneuvers.push_back({id, std::move(data), {}, {}});
  };
  for (const Group& g : groups) {
    const bool gps = g.segments.front().activity == Activity::GpsFix;
    if (!gps) {
      add(follow_path(m, g.segments, spacing));
      continue;
    }
    // The climb as planned (FollowPath), the fix at the surface (PopUp at depth 0), then the descent (FollowPath).
    // DUNE's PopUp flies to its lat/lon at its z, rises to the surface in a spiral there, holds `duration` and
    // spirals back down to its z: a PopUp at the survey depth would fly the surface run under water, add a spiral up
    // and one down, and leave the descent to start with a second climb (docs/dispatch.md). At z 0 it is the surface
    // run to the end of the fix and the hold.
    std::size_t first_surface = g.segments.size(), first_down = g.segments.size();
    double surface_s = 0.0, hold_s = 0.0;
    for (std::size_t i = 0; i < g.segments.size(); ++i) {
      const PathSegment& s = g.segments[i];
      if (s.end_depth_m > s.start_depth_m) {
        first_down = i;
        break;
      }
      if (s.start_depth_m == 0.0 && first_surface == g.segments.size()) first_surface = i;
      if (s.start_depth_m == 0.0 && s.end_depth_m == 0.0) {
        surface_s += s.duration_s;
        if (s.kind == PathSegment::Kind::SurfaceHold) hold_s += s.duration_s;
      }
    }
    first_surface = std::min(first_surface, first_down);
    if (first_surface > 0) {
      add(follow_path(
          m, std::vector<PathSegment>(g.segments.begin(), g.segments.begin() + static_cast<std::ptrdiff_t>(first_surface)),
          spacing));
    }
    const PathSegment& up_end = g.segments[first_down == 0 ? 0 : first_down - 1];
    const LonLat at = to_geographic(*m.origin, {up_end.end.x_m, up_end.end.y_m});
    imc::PopUp p;
    p.timeout = seconds_u16(surface_s * 2.0 + 300.0);
    p.lat = at.lat_deg * kRad;
    p.lon = at.lon_deg * kRad;
    p.z = 0.0f;
    p.z_units = imc::ZUnits::Depth;
    p.speed = static_cast<float>(m.vehicle.transit_speed_mps);
    p.speed_units = imc::SpeedUnits::MetersPerSecond;
    p.duration = seconds_u16(hold_s);
    p.radius = static_cast<float>(m.vehicle.min_turn_radius_m);
    p.flags = imc::PopUpFlags::WaitAtSurface;
    add(p);
    if (first_down < g.segments.size()) {
      add(follow_path(
          m, std::vector<PathSegment>(g.segments.begin() + static_cast<std::ptrdiff_t>(first_down), g.segments.end()),
          spacing));
    }
  }
  if (!plan.maneuvers.empty()) plan.start_man_id = "1";
  return plan;
}

imc::PlanLimits vehicle_plan_limits(const Mission& m) {
  imc::PlanLimits limits;
  // Without a stated limit: the survey depth, and a centimetre for the rounding of the points' offsets.
  limits.max_depth_m = m.vehicle.limits.max_depth_m.value_or(m.depth_m + 0.01);
  if (m.vehicle.home) {
    limits.home = imc::PlanLimits::Home{m.vehicle.home->position.lat_deg * kRad, m.vehicle.home->position.lon_deg * kRad,
                                        m.vehicle.home->max_distance_m};
  }
  return limits;
}

std::string to_imc_plan(const Mission& m, const Path& path, const std::string& plan_id, double spacing) {
  return imc::to_json(imc_plan(m, path, plan_id, spacing)).dump(1) + "\n";
}

std::vector<std::uint8_t> to_imc_packet(const Mission& m, const Path& path, const std::string& plan_id,
                                        double spacing) {
  return imc::encode(imc_plan(m, path, plan_id, spacing));
}

}  // namespace auvplan::generator
