#pragma once
// Transits around no-go zones (issue 16): when the direct Dubins path between two poses enters a grown no-go zone,
// the shortest polyline around the zones is found on a visibility graph over the zones' vertices (each moved out
// from its zone by the turning radius and a margin, so the turns at them stay clear), and the vehicle flies Dubins
// paths through its points, each point passed with the heading that halves the polyline's turn there. The detour is
// used only when every one of those Dubins paths keeps out of the zones.
#include <optional>
#include <vector>

#include "generator/dubins.hpp"
#include "generator/mission.hpp"
#include "generator/no_go_check.hpp"

namespace auvplan::generator {

// The Dubins paths from `from` through `via` to `to` (`via` empty: the one direct path).
std::vector<DubinsPath> detour_paths(const Pose2& from, const Pose2& to, const std::vector<Point2>& via,
                                     double radius_m);

class DetourPlanner {
 public:
  DetourPlanner(const NoGoCheck& check, double radius_m);
  // The points of a clear detour from `from` to `to`, or nullopt when there is none.
  std::optional<std::vector<Point2>> find(const Pose2& from, const Pose2& to) const;

 private:
  bool visible(Point2 a, Point2 b) const;  // the segment keeps out of every grown zone's interior
  const NoGoCheck& check_;
  double radius_m_;
  std::vector<Point2> nodes_;                 // the moved-out zone vertices outside every zone
  std::vector<std::vector<double>> between_;  // visibility distances between nodes (infinity: hidden)
};

}  // namespace auvplan::generator
