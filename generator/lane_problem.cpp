#include "generator/lane_problem.hpp"

#include "generator/revisit_planner.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "generator/comm_planner.hpp"
#include "generator/dubins.hpp"
#include "generator/gps_path.hpp"
#include "generator/revisit_planner.hpp"
#include "generator/rounding.hpp"
#include "generator/survey_planner.hpp"
#include "generator/uncertainty.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

void refuse_unsupported(const Mission& m) {
  const auto no = [&](const std::string& pointer, const std::string& what) {
    throw model::InputError(m.source + ": " + pointer + ": the lane model (generator.lanes) does not cover " + what +
                            " yet");
  };
  if (m.parameters.decomposition == GeneratorParameters::Decomposition::Cells) no("/generator/decomposition", "cells");
  if (!m.no_go.empty()) no("/no_go", "no-go zones");
}

// The overlap of lane k (legs k and k + 1) and of the two edges at one end of the rectangle [m].
struct EndOverlaps {
  std::vector<double> lanes;
  double edge = 0.0;
};

// Leg i is flown towards along = length when i is even, so lane k is joined by a turn at along = length when k is
// even. `joined_share` is the part of a lane's two-end overlap 2 o given to its joined end.
EndOverlaps end_overlaps(int legs, double spare, double joined_share, bool at_length) {
  EndOverlaps e;
  const double mean = spare / (legs + 1);
  double lanes = 0.0;
  for (int k = 0; k + 1 < legs; ++k) {
    const bool joined = (k % 2 == 0) == at_length;
    e.lanes.push_back(2.0 * mean * (joined ? joined_share : 1.0 - joined_share));
    lanes += e.lanes.back();
  }
  e.edge = (spare - lanes) / 2.0;
  return e;
}

std::string waypoint(int i) {
  return "wp" + std::to_string(i);
}

// The slope k of the root-sum-square bound across a reset to `reset` (rounded as the problem states it) when every
// absolute 3-sigma is at most `cap` (model/survey_lanes.hpp): the chord of sqrt(a^2 + reset^2) over [0, cap].
double rss_slope(double reset, double cap) {
  if (!(cap > 0.0) || !std::isfinite(cap)) return 1.0;
  return std::clamp((std::sqrt(cap * cap + reset * reset) - reset) / cap, 0.0, 1.0);
}

}  // namespace

GeneratedProblem generate_lane_problem(const Mission& m, const LaneLayoutOptions& o) {
  refuse_unsupported(m);
  if (o.extra_legs < 0) throw model::InputError(m.source + ": /generator/lanes/extra_legs: expected >= 0");
  Mission flat = m;  // only the rectangle and its axes are wanted from the survey planner
  flat.navigation.growth_straight_per_m = flat.navigation.growth_turning_per_m = 0.0;
  GeneratedProblem g;
  g.layout = plan_survey(flat);
  SurveyLayout& layout = g.layout;
  const double swath = 2.0 * m.sonar_range_per_side_m;
  const double width = layout.area_width_m, length = layout.leg_length_m;
  const int legs = static_cast<int>(std::floor(width / swath + 1e-9)) + 1 + o.extra_legs;
  const double spare = legs * swath - width;
  const double rho = m.vehicle.min_turn_radius_m;
  const double g_straight = m.navigation.growth_straight_per_m, g_turning = m.navigation.growth_turning_per_m;

  // What a lane absorbs at each end with a fix in every leg's middle (survey_lanes.hpp): the turn's growth where a
  // turn joins it; the two halves' independent errors at the far end.
  const double spacing = swath - spare / (legs + 1);
  const double turn = g_turning * std::numbers::pi * std::max(spacing / 2.0, rho);
  const double fix = m.gps.fix_uncertainty_m;
  const double far = 2.0 * fix + g_straight * length + turn;
  const double joined_share =
      o.split == LaneLayoutOptions::Split::Parallel || turn + far <= 0.0 ? 0.5 : turn / (turn + far);
  const EndOverlaps at_0 = end_overlaps(legs, spare, joined_share, false);
  const EndOverlaps at_length = end_overlaps(legs, spare, joined_share, true);
  const auto across = [&](const EndOverlaps& e, int leg) {
    double y = m.sonar_range_per_side_m - e.edge;
    for (int k = 0; k < leg; ++k) y += swath - e.lanes[static_cast<std::size_t>(k)];
    return y;
  };

  const int d = m.parameters.decimals;
  const auto up = [d](double v) { return to_number(round_up(v, d), d); };
  const auto down = [d](double v) { return to_number(round_down(std::max(v, 0.0), d), d); };
  // The horizon bounds the restart distance of a mid-leg fix; without one, a swath (a lane closes no wider error).
  const double cap = m.navigation.max_uncertainty_m > 0.0 ? m.navigation.max_uncertainty_m : swath;
  const double rounded_cap = round_down(cap, d);

  // The layout: leg i from its start to its end as flown (a at along 0 when i is even), the moves into it, and
  // what the lane model adds to the problem's leg.
  layout.waypoints.resize(1);  // "start"
  layout.legs.clear();
  layout.transits.clear();
  layout.gps_transits.clear();
  layout.revisit_areas = revisit_areas(m);
  layout.revisits.clear();
  layout.comm_centres = comm_centres(m);
  layout.comms.clear();
  std::vector<model::SurveyProblemData::LaneLeg> lanes;
  double longest = 0.0;
  for (int i = 0; i < legs; ++i) {
    const bool forward = i % 2 == 0;
    const Point2 at_start = layout.leg_point(0.0, across(at_0, i)),
                 at_end = layout.leg_point(length, across(at_length, i));
    const Point2 a = forward ? at_start : at_end, b = forward ? at_end : at_start;
    const std::string from = waypoint(2 * i + (forward ? 0 : 1)), to = waypoint(2 * i + (forward ? 1 : 0));
    layout.waypoints.push_back({waypoint(2 * i), at_start});
    layout.waypoints.push_back({waypoint(2 * i + 1), at_end});
    const double leg_length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
    layout.legs.push_back(
        {from, to, 0.5 * (across(at_0, i) + across(at_length, i)), leg_length, g_straight * leg_length});
    longest = std::max(longest, leg_length);

    // Leg i - 1 ended at its b when it was flown forward.
    const std::string previous_end = i == 0 ? "start" : waypoint(2 * (i - 1) + (forward ? 0 : 1));
    const Pose2 departure = layout.departure_pose(previous_end, m.start), arrival = layout.arrival_pose(from, m.start);
    const DubinsPath path = dubins_shortest(departure, arrival, rho);
    const double transit_s = path.length_m() / m.vehicle.transit_speed_mps;
    layout.transits.push_back(
        {previous_end, from, "", transit_s, growth_m(m.navigation, path), path.length_m(), false, {}});
    if (m.gps.allowed) {
      const GpsTransit gps = plan_gps_transit(departure, arrival, m);
      layout.gps_transits.push_back(
          {previous_end, from, "", gps.time_s, gps.reset_uncertainty_m, gps.length_m, gps.helix(), {}});
    }
    // A revisit of each contact cluster in the turn: a fix like the GPS one, at the cost of the detour.
    for (const RevisitArea& area : layout.revisit_areas)
      layout.revisits.push_back(revisit_move(layout, area, previous_end, from, m));
    // A pass through each communication area in the turn, to hand the data over.
    for (const CommCentre& centre : layout.comm_centres)
      layout.comms.push_back(comm_move(layout, centre, previous_end, from, m));

    const EndOverlaps& start_end = forward ? at_0 : at_length;
    const EndOverlaps& finish_end = forward ? at_length : at_0;
    const auto overlap = [&](const EndOverlaps& e) {
      return i == 0 ? e.edge : e.lanes[static_cast<std::size_t>(i - 1)];
    };
    model::SurveyProblemData::LaneLeg& lane = lanes.emplace_back();
    lane.overlap_start = down(overlap(start_end));
    lane.overlap_end = down(overlap(finish_end));
    lane.overlap_mid = down(0.5 * (overlap(start_end) + overlap(finish_end)));
    if (m.gps.allowed && o.mid_leg_fixes) {
      // The loop from the middle back onto the line, restarting up to the horizon's cap plus the fix behind it
      // (survey_lanes.hpp: the domain charges the stretch imaged twice; the loop is the rest).
      const Pose2 middle{0.5 * (a.x_m + b.x_m), 0.5 * (a.y_m + b.y_m), std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
      double loop_time = 0.0, reset = 0.0;
      for (int k = 0; k <= 10; ++k) {
        const double back = (cap + fix) * k / 10.0;
        const GpsTransit loop = plan_gps_transit(middle, advance(middle, 0, 1.0, -back), m);
        loop_time = std::max(loop_time, loop.time_s);
        reset = std::max(reset, loop.reset_uncertainty_m);
      }
      lane.fix_mid = true;
      lane.fix_mid_time_s = up(loop_time);
      lane.fix_mid_uncertainty_m = up(reset);
      lane.fix_mid_slope = up(rss_slope(round_up(reset, d), rounded_cap));
    }
  }
  // With data to hand over, the way home after the last leg: a GPS fix or a pass through a communication area
  // back to the start position, where the last leg's data is handed over (no other move follows the last leg).
  if (m.data_per_leg_bytes > 0.0) {
    const std::string last_end = layout.legs.back().b;
    if (m.gps.allowed) {
      const GpsTransit gps = plan_gps_transit(layout.departure_pose(last_end, m.start), m.start, m);
      layout.gps_transits.push_back(
          {last_end, "start", "", gps.time_s, gps.reset_uncertainty_m, gps.length_m, gps.helix(), {}});
    }
    for (const CommCentre& centre : layout.comm_centres)
      layout.comms.push_back(comm_move(layout, centre, last_end, "start", m));
  }
  layout.leg_length_m = longest;
  layout.spacing_m = spacing;
  layout.uncertainty_survey_m = g_straight * longest;

  // The mission's numbers as the thesis's generator writes them (legs, moves, rounded), with the lane model's.
  model::SurveyProblemData& p = g.data;
  p = problem_data(layout, m);
  p.max_uncertainty = down(cap);
  for (std::size_t i = 0; i < lanes.size(); ++i) p.legs[i].lane = lanes[i];
  for (auto& t : p.gps_transits) t.lane_slope = up(rss_slope(t.uncertainty_m.value(), rounded_cap));
  for (auto& t : p.revisits) t.lane_slope = up(rss_slope(t.uncertainty_m.value(), rounded_cap));
  const bool last_forward = (legs - 1) % 2 == 0;
  p.lane_far_edge.start = down((last_forward ? at_0 : at_length).edge);
  p.lane_far_edge.end = down((last_forward ? at_length : at_0).edge);
  p.lane_far_edge.mid = down(0.5 * (at_0.edge + at_length.edge));

  g.options = model::domain_options(m.parameters.domain, m.parameters.comm_guard).with_lanes();
  g.problem = model::survey_problem(p, g.options);
  return g;
}

}  // namespace auvplan::generator
