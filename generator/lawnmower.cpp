#include "generator/lawnmower.hpp"

#include <cmath>

#include "generator/dubins.hpp"
#include "generator/survey_planner.hpp"

namespace auvplan::generator {

Path lawnmower_path(const Mission& m) {
  Mission one = m;
  one.navigation.growth_straight_per_m = 0.0;  // only the rectangle and axes are wanted
  one.navigation.growth_turning_per_m = 0.0;
  one.parameters.decomposition = GeneratorParameters::Decomposition::BoundingRectangle;  // the thesis's baseline
  const SurveyLayout layout = plan_survey(one);
  const double swath = 2.0 * m.sonar_range_per_side_m;
  const int n = static_cast<int>(std::ceil(layout.area_width_m / swath - 1e-9));
  const double rho = m.vehicle.min_turn_radius_m;
  Path path;
  Pose2 pose = m.start;
  for (int i = 0; i < n; ++i) {
    const double across = m.sonar_range_per_side_m + i * swath;
    const bool forward = i % 2 == 0;
    const Point2 a = layout.leg_point(forward ? 0.0 : layout.leg_length_m, across);
    const Point2 b = layout.leg_point(forward ? layout.leg_length_m : 0.0, across);
    const Pose2 begin{a.x_m, a.y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
    const std::string leg = "(survey leg" + std::to_string(i) + ")";
    for (PathSegment& s : to_segments(dubins_shortest(pose, begin, rho), m.depth_m, m.vehicle.transit_speed_mps,
                                      Activity::Transit, "(transit leg" + std::to_string(i) + ")")) {
      path.segments.push_back(s);
    }
    PathSegment s;
    s.kind = PathSegment::Kind::Straight;
    s.activity = Activity::Survey;
    s.start = begin;
    s.end = Pose2{b.x_m, b.y_m, begin.heading_rad};
    s.start_depth_m = s.end_depth_m = m.depth_m;
    s.length_m = layout.leg_length_m;
    s.speed_mps = m.vehicle.survey_speed_mps;
    s.duration_s = s.length_m / s.speed_mps;
    s.action = leg;
    path.segments.push_back(s);
    pose = s.end;
  }
  return path;
}

}  // namespace auvplan::generator
