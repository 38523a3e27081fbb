#include "generator/path_planner.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "generator/comm_planner.hpp"
#include "generator/detour.hpp"
#include "generator/dubins.hpp"
#include "generator/gps_path.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

PathSegment straight(const Pose2& from, double length, double depth, double speed, Activity activity,
                     const std::string& action) {
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.activity = activity;
  s.start = from;
  s.end = advance(from, 0, 1.0, length);
  s.start_depth_m = s.end_depth_m = depth;
  s.length_m = length;
  s.speed_mps = speed;
  s.duration_s = length / speed;
  s.action = action;
  return s;
}

// The lane model's data for the leg a survey step flies (nullptr: none).
const model::SurveyProblemData::LaneLeg* lane_leg(const model::SurveyProblemData& data, const PlanStep& s) {
  for (const auto& leg : data.legs) {
    if (leg.a == s.arguments[0] && leg.b == s.arguments[1]) return &leg.lane;
  }
  return nullptr;
}

// A leg of the lane model (model/survey_lanes.hpp) from `begin` (its start less the run-in u): run-out u + g at its
// end; with a mid-leg fix the first half to the middle, the GPS loop back onto the line behind the middle by the
// along-track 3-sigma on both sides of the fix (u + g/2 before, u_f after), the second half with run-out u_f + g/2.
std::vector<PathSegment> lane_leg_segments(const PlanStep& s, const Pose2& begin, double u, const GeneratedProblem& g,
                                           const Mission& m, const std::string& action) {
  const SurveyLayout& layout = g.layout;
  const Point2 a = layout.find_waypoint(s.arguments[0])->position, b = layout.find_waypoint(s.arguments[1])->position;
  const double length = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m), growth = layout.leg_of(s.arguments[0])->uncertainty_m;
  const double vs = m.vehicle.survey_speed_mps;
  if (s.schema == "survey") return {straight(begin, u + length + u + growth, m.depth_m, vs, Activity::Survey, action)};
  const double uf = lane_leg(g.data, s)->fix_mid_uncertainty_m.value();
  std::vector<PathSegment> out{straight(begin, u + length / 2.0, m.depth_m, vs, Activity::Survey, action)};
  const Pose2 middle = out.back().end;
  const double back = u + growth / 2.0 + uf;
  const Pose2 restart = advance(middle, 0, 1.0, -back);
  for (PathSegment& p : gps_segments(plan_gps_transit(middle, restart, m), m, action)) out.push_back(p);
  out.push_back(straight(restart, back + length / 2.0 + uf + growth / 2.0, m.depth_m, vs, Activity::Survey, action));
  return out;
}

[[noreturn]] void fail(std::size_t step, const std::string& message) {
  throw model::InputError("plan step " + std::to_string(step + 1) + ": " + message);
}

const Move* find_move(const std::vector<Move>& moves, const PlanStep& s) {
  for (const Move& m : moves) {
    if (m.from == s.arguments[0] && m.to == s.arguments[1] && (s.arguments.size() < 3 || m.via == s.arguments[2])) {
      return &m;
    }
  }
  return nullptr;
}

void append(Path& path, std::vector<PathSegment> segments) {
  for (PathSegment& s : segments) path.segments.push_back(std::move(s));
}

}  // namespace

PlanStep parse_plan_step(const std::string& text) {
  const auto open = text.find('('), close = text.find(')');
  if (open == std::string::npos || close == std::string::npos || close < open) {
    throw model::InputError("plan: expected a ground action like (survey wp0 wp1), got \"" + text + "\"");
  }
  std::string inner = text.substr(open + 1, close - open - 1);
  for (char& c : inner) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::istringstream in(inner);
  PlanStep step;
  in >> step.schema;
  for (std::string a; in >> a;) step.arguments.push_back(a);
  static const std::map<std::string, std::size_t> arity{{"survey", 2},          {"survey_fix_mid", 2},
                                                        {"transit", 2},         {"transit_gps", 2},
                                                        {"transit_revisit", 3}, {"transit_comm", 3}};
  const auto it = arity.find(step.schema);
  if (it == arity.end() || it->second != step.arguments.size()) {
    throw model::InputError("plan: unknown action or wrong number of arguments in \"" + text + "\"");
  }
  return step;
}

std::vector<PlanStep> parse_plan_text(const std::string& text) {
  std::vector<PlanStep> steps;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == ';') continue;
    steps.push_back(parse_plan_step(line));
  }
  return steps;
}

PlannedPath plan_path(const std::vector<PlanStep>& plan, const GeneratedProblem& g, const Mission& m,
                      const PathPlannerOptions& options) {
  PlannedPath out;
  out.layout = g.layout;
  SurveyLayout& layout = out.layout;
  const double swath = 2.0 * m.sonar_range_per_side_m;

  // Pass 1: check the plan and predict the uncertainty and data before each step.
  double u = m.navigation.initial_uncertainty_m, data = 0.0;
  std::string at = "start";
  std::vector<double> data_before;
  std::vector<std::pair<const Leg*, double>> surveyed;  // leg, uncertainty at its start
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& s = plan[i];
    out.uncertainty_before.push_back(u);
    data_before.push_back(data);
    for (std::size_t a = 0; a < 2; ++a) {
      if (layout.find_waypoint(s.arguments[a]) == nullptr) fail(i, "unknown waypoint " + s.arguments[a]);
    }
    if (s.arguments[0] != at) fail(i, "starts at " + s.arguments[0] + " but the vehicle is at " + at);
    if (s.schema == "survey_fix_mid") {
      const model::SurveyProblemData::LaneLeg* lane = lane_leg(g.data, s);
      if (!g.options.lanes || lane == nullptr || !lane->fix_mid) fail(i, "the problem has no mid-leg fix on this leg");
      u = lane->fix_mid_uncertainty_m.value() + layout.leg_of(s.arguments[0])->uncertainty_m / 2.0;
      data += m.data_per_leg_bytes;
    } else if (s.schema == "survey") {
      const Leg* leg = layout.leg_of(s.arguments[0]);
      if (leg == nullptr || layout.leg_of(s.arguments[1]) != leg) fail(i, "no survey leg between these waypoints");
      u += leg->uncertainty_m;
      surveyed.emplace_back(leg, u);  // credited with the uncertainty it ends with (survey_domain.hpp)
      data += m.data_per_leg_bytes;
    } else {
      const std::vector<Move>& moves = s.schema == "transit"           ? layout.transits
                                       : s.schema == "transit_gps"     ? layout.gps_transits
                                       : s.schema == "transit_revisit" ? layout.revisits
                                                                       : layout.comms;
      const Move* move = find_move(moves, s);
      if (move == nullptr) fail(i, "the problem has no such move");
      if (s.schema == "transit_gps" || s.schema == "transit_revisit")
        u = move->uncertainty_m;
      else
        u += move->uncertainty_m;
      if (s.schema == "transit_gps" || s.schema == "transit_comm") data = 0.0;
    }
    at = s.arguments[1];
  }
  for (const auto& [leg, u0] : surveyed) out.predicted_width_m += swath - u0;

  // Re-spacing: surveyed legs in across order share the width in proportion to their credited width.
  // Not over cells (issue 16): their legs are each clipped to their own strip of their cell.
  // Nor over the lane model's layout, which the plan's lanes were checked against.
  if (options.respace_legs && layout.cells.empty() && !g.options.lanes && !surveyed.empty() &&
      out.predicted_width_m > 0.0) {
    std::vector<std::pair<double, std::pair<std::string, double>>> order;  // across, (leg a, credited width)
    for (const auto& [leg, u0] : surveyed) order.push_back({leg->across_m, {leg->a, swath - u0}});
    std::sort(order.begin(), order.end());
    const double scale = layout.area_width_m / out.predicted_width_m;
    double edge = 0.0;
    for (const auto& [across, item] : order) {
      const double strip = item.second * scale;
      const double centre = edge + strip / 2.0;
      edge += strip;
      for (Leg& leg : layout.legs) {
        if (leg.a != item.first) continue;
        leg.across_m = centre;
        for (Waypoint& w : layout.waypoints) {
          if (w.name == leg.a) w.position = layout.leg_point(0.0, centre);
          if (w.name == leg.b) w.position = layout.leg_point(layout.leg_length_m, centre);
        }
      }
    }
  }

  // The pose where the leg starting at `from` (towards `to`) begins, extended backwards by `extension`.
  const auto leg_start = [&](const std::string& from, double extension) {
    Pose2 p = layout.arrival_pose(from, m.start);
    return advance(p, 0, 1.0, -extension);
  };
  const auto extension = [&](std::size_t i) {
    return options.along_track_compensation ? out.uncertainty_before[i] : 0.0;
  };
  // A decomposed area's leg end may lie before a grown no-go zone: the extension beyond it stops there.
  const auto limited = [&](const std::string& waypoint, double e) {
    const auto it = layout.extension_limit_m.find(waypoint);
    return it == layout.extension_limit_m.end() ? e : std::min(e, it->second);
  };
  // Where a transit-type step i must end: the start of the following survey, or the arrival pose.
  const auto transit_goal = [&](std::size_t i) {
    const std::string& to = plan[i].arguments[1];
    if (i + 1 < plan.size() && (plan[i + 1].schema == "survey" || plan[i + 1].schema == "survey_fix_mid")) {
      return leg_start(to, limited(to, extension(i + 1)));
    }
    return layout.arrival_pose(to, m.start);
  };

  // Pass 2: the segments.
  const double rho = m.vehicle.min_turn_radius_m, depth = m.depth_m;
  const double vt = m.vehicle.transit_speed_mps, vs = m.vehicle.survey_speed_mps;
  Pose2 pose = m.start;
  Path& path = out.path;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& s = plan[i];
    const std::string action = "(" + s.schema + " " + s.arguments[0] + " " + s.arguments[1] +
                               (s.arguments.size() > 2 ? " " + s.arguments[2] : "") + ")";
    if (g.options.lanes && (s.schema == "survey" || s.schema == "survey_fix_mid")) {
      const Pose2 begin = leg_start(s.arguments[0], extension(i));
      if (std::hypot(begin.x_m - pose.x_m, begin.y_m - pose.y_m) > 1e-6) {
        append(path, to_segments(dubins_shortest(pose, begin, rho), depth, vt, Activity::Transit, action));
      }
      append(path, lane_leg_segments(s, begin, extension(i), g, m, action));
      pose = path.segments.back().end;
      continue;
    }
    if (s.schema == "survey") {
      const double e = extension(i);
      const double e_begin = limited(s.arguments[0], e), e_end = limited(s.arguments[1], e);
      const Pose2 begin = leg_start(s.arguments[0], e_begin);
      if (std::hypot(begin.x_m - pose.x_m, begin.y_m - pose.y_m) > 1e-6) {  // e.g. a plan starting with a survey
        append(path, to_segments(dubins_shortest(pose, begin, rho), depth, vt, Activity::Transit, action));
      }
      const Point2 a = layout.find_waypoint(s.arguments[0])->position,
                   b = layout.find_waypoint(s.arguments[1])->position;
      const double flown = layout.cells.empty() ? layout.leg_length_m + 2.0 * e
                                                : std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) + e_begin + e_end;
      path.segments.push_back(straight(begin, flown, depth, vs, Activity::Survey, action));
      pose = path.segments.back().end;
      continue;
    }
    const Pose2 goal = transit_goal(i);
    if (s.schema == "transit") {
      // Around no-go zones through the detour's points, as the transit planner planned it (detour.hpp).
      for (const DubinsPath& p : detour_paths(pose, goal, find_move(layout.transits, s)->detour, rho)) {
        append(path, to_segments(p, depth, vt, Activity::Transit, action));
      }
    } else if (s.schema == "transit_gps") {
      append(path, gps_segments(plan_gps_transit(pose, goal, m), m, action));
    } else if (s.schema == "transit_revisit") {
      const RevisitArea* area = nullptr;
      for (const RevisitArea& r : layout.revisit_areas) {
        if (r.name == s.arguments[2]) area = &r;
      }
      if (area == nullptr) fail(i, "unknown revisit area " + s.arguments[2]);
      append(path, to_segments(dubins_shortest(pose, area->entry, rho), depth, vt, Activity::Transit, action));
      path.segments.push_back(straight(area->entry, area->length_m, depth, vs, Activity::Revisit, action));
      append(path, to_segments(dubins_shortest(area->exit, goal, rho), depth, vt, Activity::Transit, action));
    } else {
      const CommCentre* centre = nullptr;
      for (const CommCentre& c : layout.comm_centres) {
        if (c.name == s.arguments[2]) centre = &c;
      }
      if (centre == nullptr) fail(i, "unknown communication area " + s.arguments[2]);
      const CommVia via = plan_comm_via(pose, goal, centre->centre, rho);
      append(path, to_segments(via.in, depth, vt, Activity::Transit, action));
      // Circle at the centre while the data goes out: total_data / bit_rate seconds, whole turns.
      const double hold_s = data_before[i] / centre->bit_rate_bytes_per_s;
      const int loops = static_cast<int>(std::ceil(hold_s * vt / (2.0 * std::numbers::pi * rho) - 1e-9));
      for (int k = 0; k < loops; ++k) {
        DubinsPath circle;
        circle.start = via.out.start;
        circle.radius_m = rho;
        circle.word = DubinsWord::LSL;
        circle.lengths_m = {2.0 * std::numbers::pi * rho, 0.0, 0.0};
        append(path, to_segments(circle, depth, vt, Activity::Communicate, action));
      }
      append(path, to_segments(via.out, depth, vt, Activity::Transit, action));
    }
    pose = goal;
  }
  return out;
}

}  // namespace auvplan::generator
