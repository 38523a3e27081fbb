#include "generator/mid_leg_fixes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "generator/dubins.hpp"
#include "generator/gps_path.hpp"
#include "generator/survey_planner.hpp"
#include "model/error.hpp"

namespace auvplan::generator {
namespace {

PathSegment survey_straight(const Pose2& from, double length, const Mission& m, const std::string& action) {
  PathSegment s;
  s.kind = PathSegment::Kind::Straight;
  s.activity = Activity::Survey;
  s.start = from;
  s.end = advance(from, 0, 1.0, length);
  s.start_depth_m = s.end_depth_m = m.depth_m;
  s.length_m = length;
  s.speed_mps = m.vehicle.survey_speed_mps;
  s.duration_s = length / s.speed_mps;
  s.action = action;
  return s;
}

// The loop from `at` back onto its own line, `back` metres behind it.
GpsTransit loop(const Pose2& at, double back, const Mission& m) {
  return plan_gps_transit(at, advance(at, 0, 1.0, -back), m);
}

}  // namespace

MidLegFixPattern mid_leg_fix_pattern(const Mission& m, const MidLegFixOptions& options) {
  if (!m.gps.allowed) throw model::InputError("mid-leg fixes: the mission does not allow GPS fixes");
  const double g = m.navigation.growth_straight_per_m;
  if (!(g >= 0.0 && g < 1.0)) throw model::InputError("mid-leg fixes: the straight growth must be in [0, 1)");
  if (m.parameters.decomposition == GeneratorParameters::Decomposition::Cells) {
    throw model::InputError("mid-leg fixes: the pattern is laid over the bounding rectangle, not over an area's cells");
  }
  Mission flat = m;
  flat.navigation.growth_straight_per_m = 0.0;  // only the rectangle and axes are wanted
  flat.navigation.growth_turning_per_m = 0.0;
  const SurveyLayout layout = plan_survey(flat);
  const double swath = 2.0 * m.sonar_range_per_side_m;
  const double width = layout.area_width_m, length = layout.leg_length_m;
  const double rho = m.vehicle.min_turn_radius_m;

  MidLegFixPattern out;
  out.legs = static_cast<int>(std::floor(width / swath + 1e-9)) + 1;
  out.overlap_m = (out.legs * swath - width) / (out.legs + 1);

  // The loop's geometry does not depend on where it is flown: choose the restart distance b at a reference pose.
  // plan_gps_transit adds whole turns until eq. 5-1 holds; a loop back b behind is about (k + 1) 2 pi rho + b long,
  // so the candidates are the smallest b that make k extra turns enough, never below the reset uncertainty.
  const Pose2 reference{0.0, 0.0, 0.0};
  out.fix_uncertainty_m = loop(reference, 0.0, m).reset_uncertainty_m;
  const double need = 2.0 * m.depth_m / std::tan(m.vehicle.max_pitch_rad) + m.gps.surface_distance_m;
  double best = std::numeric_limits<double>::infinity();
  // The restart must overlap the along-track 3-sigma on both sides of the fix (eq. 4-2 at the split): after it u_f,
  // before it what the last turn added along the legs, a heading error times the turn's motion across them (the
  // straights add across-track error only): the mission's growth over the spacing of neighbouring legs.
  const double spacing = swath - out.overlap_m;
  const double least = out.fix_uncertainty_m + g * spacing;
  for (int k = 0; k < 4; ++k) {
    const double b = std::max(least, need - (k + 1) * 2.0 * std::numbers::pi * rho + 0.01);
    const GpsTransit t = loop(reference, b, m);
    const double cost = t.time_s + b / m.vehicle.survey_speed_mps;  // the loop and the stretch imaged twice
    if (cost < best - 1e-9) {
      best = cost;
      out.restart_back_m = b;
      out.loop_time_s = t.time_s;
    }
  }
  if (options.restart_back_m > 0.0) {
    out.restart_back_m = options.restart_back_m;
    out.loop_time_s = loop(reference, out.restart_back_m, m).time_s;
  }
  // The run-in and run-out hold the along-track 3-sigma at a leg's end, by the restart's argument: the fix's, plus
  // what the turn's motion across the legs added along them.
  out.run_m = out.fix_uncertainty_m + g * spacing;
  // Each lane's overlap split between its two ends in proportion to the mission's 3-sigma of the lane's opening
  // there: at the end a turn joins, the errors of the two legs are the same error continued through the turn, and
  // the opening is what the turn adds (its growth over about pi * max(spacing / 2, rho)); at the far end the two
  // passes are a leg, two run-outs and a run-in and the turn apart.
  const double turn_growth = m.navigation.growth_turning_per_m * std::numbers::pi * std::max(spacing / 2.0, rho);
  const double far_growth = g * (length + 3.0 * out.run_m) + turn_growth;
  out.joined_overlap_m = out.far_overlap_m = out.overlap_m;
  if (turn_growth + far_growth > 0.0) {
    out.joined_overlap_m = 2.0 * out.overlap_m * turn_growth / (turn_growth + far_growth);
    out.far_overlap_m = 2.0 * out.overlap_m - out.joined_overlap_m;
  }
  // Lane k (between legs k and k + 1) is joined at along = length when k is even (leg k flown forward). At each
  // end the swath left over by the lanes is shared by the two outer edges, so the legs are not quite parallel.
  const auto across_at = [&](int leg, bool at_length) {
    std::vector<double> overlap;
    double lanes = 0.0;
    for (int k = 0; k + 1 < out.legs; ++k) {
      overlap.push_back((k % 2 == 0) == at_length ? out.joined_overlap_m : out.far_overlap_m);
      lanes += overlap.back();
    }
    double y = m.sonar_range_per_side_m - (out.legs * swath - width - lanes) / 2.0;
    for (int k = 0; k < leg; ++k) y += swath - overlap[static_cast<std::size_t>(k)];
    return y;
  };

  const double depth = m.depth_m, vt = m.vehicle.transit_speed_mps;
  Pose2 pose = m.start;
  for (int i = 0; i < out.legs; ++i) {
    const double at_0 = across_at(i, false), at_length = across_at(i, true);
    const double slope = (at_length - at_0) / length;  // across per metre along
    const bool forward = i % 2 == 0;
    const Point2 a = forward ? layout.leg_point(-out.run_m, at_0 - slope * out.run_m)
                             : layout.leg_point(length + out.run_m, at_length + slope * out.run_m);
    const Point2 b = forward ? layout.leg_point(length + out.run_m, at_length + slope * out.run_m)
                             : layout.leg_point(-out.run_m, at_0 - slope * out.run_m);
    const Pose2 begin{a.x_m, a.y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
    const std::string leg = "(survey leg" + std::to_string(i) + ")";
    for (PathSegment& s : to_segments(dubins_shortest(pose, begin, rho), depth, vt, Activity::Transit,
                                      "(transit leg" + std::to_string(i) + ")")) {
      out.path.segments.push_back(s);
    }
    const double half = 0.5 * std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);  // (length + 2 e) / cos(tilt) / 2
    out.path.segments.push_back(survey_straight(begin, half, m, leg));
    const Pose2 split = out.path.segments.back().end;
    const GpsTransit fix = loop(split, out.restart_back_m, m);
    for (PathSegment& s : gps_segments(fix, m, "(gps_fix leg" + std::to_string(i) + ")")) {
      out.path.segments.push_back(s);
    }
    const Pose2 restart = advance(split, 0, 1.0, -out.restart_back_m);
    out.path.segments.push_back(survey_straight(restart, half + out.restart_back_m, m, leg));
    pose = out.path.segments.back().end;
  }
  return out;
}

}  // namespace auvplan::generator
