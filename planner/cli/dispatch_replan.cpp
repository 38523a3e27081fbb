#include "planner/cli/dispatch_replan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "generator/geodesy.hpp"
#include "generator/imc_plan.hpp"
#include "model/error.hpp"
#include "planner/system/planning_system.hpp"

namespace auvplan::cli {
namespace {

// Stretches of one leg imaged as one rectangle: short enough that the track's curvature within one is negligible.
constexpr double kStretchM = 50.0;
// A leg's run includes the estimate before its maneuver was named when the two are this close.
constexpr double kJoinM = 15.0;
constexpr double kJointOverlapM = 1.0;

struct LocalSample {
  generator::Point2 p;
  double t_s = 0.0;
  double uncertainty_m = 0.0;
  bool on_leg = false;                 // a straight level leg's sample, continuing the previous one's leg
  const PositionJump* jump = nullptr;  // the estimate's correction at this sample (the first, if several)
};

// A GPS fix's correction (a position jump) spread back over the track since the previous fix: the dead-reckoned
// error grew from zero there to the whole jump here, in proportion to the time (a constant drift, as an unseen
// current gives). The previous fix: the previous jump, the end of the previous surface phase without one, or the
// track's start.
void correct_drift(std::vector<LocalSample>& samples, const std::vector<TrackSample>& track) {
  std::size_t reference = 0;
  bool at_surface = false, jumped_at_surface = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (track[i].surface_fix) {
      jumped_at_surface = at_surface && jumped_at_surface;
      at_surface = true;
    } else if (at_surface) {
      if (!jumped_at_surface) reference = i - 1;  // a fix without a correction worth a jump
      at_surface = jumped_at_surface = false;
    }
    if (const PositionJump* j = samples[i].jump) {
      const double span = samples[i].t_s - samples[reference].t_s;
      for (std::size_t k = reference + 1; k < i && span > 0.0; ++k) {
        const double f = (samples[k].t_s - samples[reference].t_s) / span;
        samples[k].p.x_m += f * j->east_m;
        samples[k].p.y_m += f * j->north_m;
      }
      reference = i;
      jumped_at_surface = at_surface;
    }
  }
}

}  // namespace

ImagedGround imaged_ground(const generator::Mission& mission, const std::vector<TrackSample>& track,
                           const std::vector<PositionJump>& jumps) {
  if (!mission.origin) throw model::InputError(mission.source + ": re-planning needs a mission with a WGS84 origin");
  std::vector<LocalSample> samples;
  samples.reserve(track.size());
  double u = mission.navigation.initial_uncertainty_m;
  std::size_t next_jump = 0;
  for (std::size_t i = 0; i < track.size(); ++i) {
    const TrackSample& t = track[i];
    LocalSample s;
    s.p = generator::to_local(*mission.origin, generator::LonLat{t.lon_deg, t.lat_deg});
    s.t_s = t.t_s;
    for (; next_jump < jumps.size() && jumps[next_jump].t_s <= t.t_s; ++next_jump) {
      if (!s.jump) s.jump = &jumps[next_jump];
    }
    const bool jumped = s.jump != nullptr;
    if (jumped || t.surface_fix) {
      u = mission.gps.fix_uncertainty_m;  // the estimate was put right here
    } else if (!samples.empty()) {
      const double growth =
          t.straight_leg ? mission.navigation.growth_straight_per_m : mission.navigation.growth_turning_per_m;
      u += growth * std::hypot(s.p.x_m - samples.back().p.x_m, s.p.y_m - samples.back().p.y_m);
    }
    s.uncertainty_m = u;
    s.on_leg = i > 0 && !jumped && t.straight_leg && track[i - 1].straight_leg && t.man_id == track[i - 1].man_id &&
               t.plan_number == track[i - 1].plan_number;
    samples.push_back(s);
  }
  correct_drift(samples, track);
  ImagedGround ground;
  ground.uncertainty_now_m = u;
  const double half = mission.sonar_range_per_side_m;
  // Each run of leg samples: stretches of about kStretchM, the first begun and the last ended the run's start
  // uncertainty u later and earlier (along-track 3-sigma, eq. 4-2), r - u wide (eq. 4-1, r both sides' range).
  for (std::size_t begin = 1; begin < samples.size();) {
    if (!samples[begin].on_leg) {
      ++begin;
      continue;
    }
    std::size_t end = begin;  // samples[begin - 1 .. end] are one run
    while (end + 1 < samples.size() && samples[end + 1].on_leg) ++end;
    // The run's first sample: the leg's first under its maneuver, or the one before when it is on the way there
    // (PlanControlState names the new maneuver only after the vehicle's first estimate in it).
    std::size_t first = begin - 1;
    if (first > 0 && std::hypot(samples[first].p.x_m - samples[first - 1].p.x_m,
                                samples[first].p.y_m - samples[first - 1].p.y_m) < kJoinM) {
      --first;
    }
    const auto shifted = [](generator::Point2 from, generator::Point2 towards, double by) {
      const double d = std::hypot(towards.x_m - from.x_m, towards.y_m - from.y_m);
      if (d <= 0.0) return from;
      const double f = std::min(by, d) / d;  // by < 0: away from `towards`
      return generator::Point2{from.x_m + f * (towards.x_m - from.x_m), from.y_m + f * (towards.y_m - from.y_m)};
    };
    const double u_start = samples[first].uncertainty_m;  // the plan credits the leg with its start's (eq. 4-1)
    std::size_t a = first;
    while (a < end) {
      std::size_t b = a + 1;
      double length = 0.0;
      for (;; ++b) {
        length += std::hypot(samples[b].p.x_m - samples[b - 1].p.x_m, samples[b].p.y_m - samples[b - 1].p.y_m);
        if (b == end || length >= kStretchM) break;
      }
      generator::Point2 from = samples[a].p, to = samples[b].p;
      // Ends inside the run overlap the neighbouring stretch: its rectangle's end is square to its own direction,
      // and the thin wedge between two slightly turned neighbours is imaged ground, not a gap.
      const generator::Point2 a_end = from, b_end = to;
      from = a == first ? shifted(a_end, b_end, u_start) : shifted(a_end, b_end, -kJointOverlapM);
      to = b == end ? shifted(b_end, a_end, u_start) : shifted(b_end, a_end, -kJointOverlapM);
      const generator::Polygon2 swath = generator::swath_rectangle(from, to, half - u_start / 2.0);
      if (!swath.empty()) ground.swaths.push_back(swath);
      a = b;
    }
    begin = end + 1;
  }
  return ground;
}

double default_replan_cross_track_m(const PlannedRoute& route, double range_per_side_m) {
  struct Line {
    generator::Point2 a, b;
  };
  std::vector<Line> legs;
  for (const RouteManeuver& m : route.maneuvers()) {
    if (m.straight_level_leg && m.points.size() == 2) legs.push_back({m.points[0], m.points[1]});
  }
  double spacing = 0.0;
  for (const Line& l : legs) {
    const double dx = l.b.x_m - l.a.x_m, dy = l.b.y_m - l.a.y_m, len = std::hypot(dx, dy);
    if (len <= 0.0) continue;
    for (const Line& o : legs) {
      const double ox = o.b.x_m - o.a.x_m, oy = o.b.y_m - o.a.y_m, olen = std::hypot(ox, oy);
      if (olen <= 0.0 || std::abs(dx * oy - dy * ox) / (len * olen) > std::sin(5.0 * std::numbers::pi / 180.0))
        continue;
      const double d = std::abs(dx * (o.a.y_m - l.a.y_m) - dy * (o.a.x_m - l.a.x_m)) / len;  // o's line from l's
      if (d > 1.0 && (spacing == 0.0 || d < spacing)) spacing = d;
    }
  }
  const double slack = range_per_side_m - spacing / 2.0;
  return spacing > 0.0 && slack > 0.0 ? slack : range_per_side_m / 2.0;
}

Replan replan_remaining(const generator::Mission& mission, const std::vector<TrackSample>& track,
                        const std::vector<PositionJump>& jumps, const imc::PlanLimits& limits,
                        const std::string& plan_id, double time_limit_s) {
  Replan r;
  const ImagedGround ground = imaged_ground(mission, track, jumps);
  r.left = generator::uncovered_region(mission.area, ground.swaths, kSliverWidthM);
  if (r.left.pieces.empty()) {
    r.outcome = "the flown legs cover the area: nothing to re-plan";
    return r;
  }
  generator::Mission rest = mission;
  rest.name = plan_id;
  rest.area = r.left.hull;
  rest.coverage_requirement.reset();  // the re-plan is the planner's plan, not a simulated selection
  rest.navigation.initial_uncertainty_m = ground.uncertainty_now_m;
  // Where the vehicle is, heading as it last moved.
  const generator::Point2 here = generator::to_local(*mission.origin, {track.back().lon_deg, track.back().lat_deg});
  rest.start.x_m = here.x_m;
  rest.start.y_m = here.y_m;
  for (std::size_t i = track.size(); i-- > 1;) {
    const generator::Point2 before = generator::to_local(*mission.origin, {track[i - 1].lon_deg, track[i - 1].lat_deg});
    if (std::hypot(here.x_m - before.x_m, here.y_m - before.y_m) > 1.0) {
      rest.start.heading_rad = std::atan2(here.y_m - before.y_m, here.x_m - before.x_m);
      break;
    }
  }
  r.mission = rest;
  system::SystemOptions options;
  options.time_limit_s = time_limit_s;
  const auto t0 = std::chrono::steady_clock::now();
  system::SystemResult planned;
  try {
    planned = system::plan_mission(rest, options);
  } catch (const model::InputError& e) {
    r.outcome = std::string("what is left cannot be planned: ") + e.what();
    return r;
  }
  r.planning_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (planned.status != system::SystemResult::Status::Planned || !planned.final) {
    r.outcome = "what is left cannot be planned: " + planned.explanation;
    return r;
  }
  r.legs = system::count(planned.plan).legs;
  imc::PlanSpecification spec = generator::imc_plan(rest, planned.final->path, plan_id);
  const std::vector<imc::PlanIssue> issues = imc::check_plan(spec, limits);
  if (!issues.empty()) {
    r.outcome = "the re-plan fails the checks before sending: " + issues.front().where + " " + issues.front().what;
    return r;
  }
  char text[200];
  std::snprintf(text, sizeof text, "%.0f m^2 left (%.1f %% of the area): %d legs planned in %.2f s",
                r.left.uncovered_m2, 100.0 * r.left.uncovered_m2 / r.left.area_m2, r.legs, r.planning_time_s);
  r.outcome = text;
  r.plan = std::move(spec);
  return r;
}

}  // namespace auvplan::cli
