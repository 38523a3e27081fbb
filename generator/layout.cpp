#include "generator/layout.hpp"

#include <algorithm>
#include <cmath>

namespace auvplan::generator {

const Waypoint* SurveyLayout::find_waypoint(const std::string& name) const {
  for (const Waypoint& w : waypoints) {
    if (w.name == name) return &w;
  }
  return nullptr;
}

const Leg* SurveyLayout::leg_of(const std::string& waypoint) const {
  for (const Leg& l : legs) {
    if (l.a == waypoint || l.b == waypoint) return &l;
  }
  return nullptr;
}

double SurveyLayout::along_of(Point2 p) const {
  return (p.x_m - origin.x_m) * along.x_m + (p.y_m - origin.y_m) * along.y_m;
}

double SurveyLayout::across_of(Point2 p) const {
  return (p.x_m - origin.x_m) * across.x_m + (p.y_m - origin.y_m) * across.y_m;
}

double SurveyLayout::rectangle_length_m() const {
  double length = 0.0;
  for (const Point2& corner : rectangle) length = std::max(length, along_of(corner));
  return length;
}

Point2 SurveyLayout::leg_point(double along_m, double across_m) const {
  return {origin.x_m + along_m * along.x_m + across_m * across.x_m,
          origin.y_m + along_m * along.y_m + across_m * across.y_m};
}

namespace {
Pose2 pose_towards(const Point2& at, const Point2& towards) {
  return Pose2{at.x_m, at.y_m, std::atan2(towards.y_m - at.y_m, towards.x_m - at.x_m)};
}
}  // namespace

Pose2 SurveyLayout::departure_pose(const std::string& waypoint, const Pose2& start) const {
  const Leg* leg = leg_of(waypoint);
  if (leg == nullptr) return start;
  const Point2 here = find_waypoint(waypoint)->position;
  const Point2 other = find_waypoint(leg->a == waypoint ? leg->b : leg->a)->position;
  Pose2 p = pose_towards(other, here);
  p.x_m = here.x_m;
  p.y_m = here.y_m;
  return p;
}

Pose2 SurveyLayout::arrival_pose(const std::string& waypoint, const Pose2& start) const {
  const Leg* leg = leg_of(waypoint);
  if (leg == nullptr) return start;
  const Point2 here = find_waypoint(waypoint)->position;
  const Point2 other = find_waypoint(leg->a == waypoint ? leg->b : leg->a)->position;
  return pose_towards(here, other);
}

}  // namespace auvplan::generator
