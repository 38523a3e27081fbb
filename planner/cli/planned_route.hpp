#pragma once
// The path an IMC plan asks the vehicle to fly, in a local east-north frame (metres), maneuver by maneuver: what
// `dispatch` measures the vehicle's track against (cross-track error, distance to go). A FollowPath is the polyline of
// its points (lat/lon displaced by x north, y east); a PopUp (not at its current position), Goto, Loiter or
// StationKeeping its one point. A FollowPath of two points at one depth is a straight level leg: in auvplan's plans,
// a survey leg (generator/imc_plan.hpp writes a level straight segment as its end point alone).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "generator/geodesy.hpp"
#include "generator/imc/plan_messages.hpp"

namespace auvplan::cli {

struct RouteManeuver {
  std::string id;
  std::string kind;                       // "FollowPath", "PopUp", ...
  std::vector<generator::Point2> points;  // east, north (m); empty: a PopUp where the vehicle is
  bool follows_path = false;              // cross-track is measured against `points`
  bool straight_level_leg = false;
  double length_m = 0.0;
  // The time the plan gives it: a FollowPath's length at its speed (auvplan's plans give the horizontal speed); a
  // PopUp's hold and its way from the previous maneuver's end; a Goto's way; a Loiter's or StationKeeping's duration.
  std::optional<double> planned_s;
};

// Where a position is against one maneuver's polyline.
struct RouteFix {
  double cross_track_m = 0.0;  // distance to the nearest segment
  double to_go_m = 0.0;        // along the polyline from the nearest point on it to its end
};

class PlannedRoute {
 public:
  // origin: the local frame's centre (any point near the plan).
  PlannedRoute(const imc::PlanSpecification& plan, generator::GeoOrigin origin);

  const generator::GeoOrigin& origin() const { return origin_; }
  const std::vector<RouteManeuver>& maneuvers() const { return maneuvers_; }
  // The index of the maneuver with this id; nullopt for an id not in the plan.
  std::optional<std::size_t> index_of(const std::string& id) const;
  // The position against maneuver i (which must have points).
  RouteFix locate(std::size_t i, generator::Point2 p) const;
  // The distance left in the plan: to go in maneuver i from p, then every later maneuver and the links between.
  double plan_to_go_m(std::size_t i, generator::Point2 p) const;
  // A position given as IMC does (EstimatedState): lat/lon (rad) displaced by x north, y east (m).
  generator::Point2 local(double lat_rad, double lon_rad, double north_m, double east_m) const;

 private:
  std::optional<generator::Point2> previous_end() const;  // the last point of the maneuvers so far
  generator::GeoOrigin origin_;
  std::vector<RouteManeuver> maneuvers_;
  std::vector<double> after_m_;  // after_m_[i]: the route's length after maneuver i ends (links included)
};

}  // namespace auvplan::cli
