#pragma once
// What the Problem Generator's sub-planners decide (section 5-1): the survey rectangle, legs and waypoints, the
// revisit and communication areas, and every allowed move with its duration and uncertainty. The PDDL problem is
// derived from it (problem_generator.hpp); the Path Planner flies it (path_planner.hpp).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "generator/mission.hpp"

namespace auvplan::generator {

struct Waypoint {
  std::string name;
  Point2 position;
  friend bool operator==(const Waypoint&, const Waypoint&) = default;
};

// A survey leg between waypoints a and b (flyable both ways), across_m its offset from the rectangle's first side
// (a cell's legs: along the cell's across axis), length_m its length and uncertainty_m the growth over it (the
// problem's (leg_length a b) and (uncertainty_survey a b), rounded up).
struct Leg {
  std::string a, b;
  double across_m = 0.0;
  double length_m = 0.0;
  double uncertainty_m = 0.0;
  friend bool operator==(const Leg&, const Leg&) = default;
};

struct RevisitArea {
  std::string name;
  std::vector<std::size_t> contacts;  // indices into Mission::contacts
  Pose2 entry;                        // start of the straight crossing, heading = the contacts' direction
  Pose2 exit;                         // end of the crossing, same heading
  double length_m = 0.0;              // entry to exit
  double fix_along_m = 0.0;           // distance from entry to the last contact (where the SLAM fix is complete)
  double fix_uncertainty_m = 0.0;     // 3-sigma after fusing the contacts (revisit_planner.hpp states the model)
  Polygon2 outline;                   // the swath imaged on the crossing, for drawings
  friend bool operator==(const RevisitArea&, const RevisitArea&) = default;
};

struct CommCentre {
  std::string name;
  std::size_t area = 0;   // index into Mission::comm_areas
  Point2 centre;          // the point passed through
  double radius_m = 0.0;  // distance from the centre to the area's border (the comm guard's value)
  double bit_rate_bytes_per_s = 0.0;
  friend bool operator==(const CommCentre&, const CommCentre&) = default;
};

// One allowed move of a transit-type action: transit / transit_gps (via empty), transit_revisit / transit_comm.
struct Move {
  std::string from, to, via;
  double time_s = 0.0;
  double uncertainty_m = 0.0;  // growth (transit, comm) or the value assigned (gps, revisit)
  double length_m = 0.0;       // horizontal length of the move's path
  bool helix = false;          // GPS fixes only: eq. 5-1 asked for a helix
  // Transits only: the points a transit rerouted around no-go zones passes through, in order (detour.hpp); empty
  // for the direct Dubins path.
  std::vector<Point2> detour;
  friend bool operator==(const Move&, const Move&) = default;
};

// A cell of a decomposed area (issue 16, area_decomposition.hpp): its legs are legs[first_leg, first_leg + legs).
struct LayoutCell {
  Polygon2 outline;
  double heading_rad = 0.0;  // along its legs
  double width_m = 0.0;      // across its legs
  std::size_t first_leg = 0, legs = 0;
  friend bool operator==(const LayoutCell&, const LayoutCell&) = default;
};

struct SurveyLayout {
  Polygon2 rectangle;         // minimum-area bounding rectangle, counter-clockwise
  Point2 origin;              // the rectangle corner where along = across = 0
  Point2 along;               // unit vector along the legs (from the waypoints a towards b)
  Point2 across;              // unit vector across the legs (from leg 0 onwards)
  double leg_length_m = 0.0;  // the longest leg's (every leg's in the rectangle)
  double area_width_m = 0.0;
  double spacing_m = 0.0;
  double uncertainty_survey_m = 0.0;  // growth over the longest leg
  std::vector<Waypoint> waypoints;    // "start" first, then wp0 wp1 ... (leg i joins wp2i and wp2i+1)
  std::vector<Leg> legs;
  std::vector<RevisitArea> revisit_areas;
  std::vector<CommCentre> comm_centres;
  std::vector<Move> transits, gps_transits, revisits, comms;
  // Decomposed areas only (empty for the bounding-rectangle layout): the cells, whose legs have their own lengths
  // (Leg::length_m, the distance between their waypoints; leg_length_m is the longest), and how far beyond each leg end
  // the along-track extension may run before it would enter a grown no-go zone.
  std::vector<LayoutCell> cells;
  std::map<std::string, double> extension_limit_m;
  // Decomposed areas beside no-go zones: the last headland_legs legs are headland passes (generator/headland.hpp),
  // straight legs along the grown zones' edges in no cell, added where the cells' strips leave the region unimaged.
  std::size_t headland_legs = 0;
  // Decomposed areas beside no-go zones: the cells are the best decomposition without a sweep split at the zones,
  // chosen over one by the lawnmower's track (plan_cell_survey; a re-plan with extra legs keeps the choice).
  bool cells_apart = false;

  const Waypoint* find_waypoint(const std::string& name) const;
  const Leg* leg_of(const std::string& waypoint) const;  // nullptr for "start"
  // The heading the vehicle has when it leaves `waypoint` after surveying the leg into it, and the heading it needs
  // to arrive with to survey the leg out of it. "start" gives the start pose both ways.
  Pose2 departure_pose(const std::string& waypoint, const Pose2& start) const;
  Pose2 arrival_pose(const std::string& waypoint, const Pose2& start) const;
  Point2 leg_point(double along_m, double across_m) const;
  // The inverse: a point's coordinates in the rectangle's frame, and the rectangle's extent along the legs.
  double along_of(Point2 p) const;
  double across_of(Point2 p) const;
  double rectangle_length_m() const;
};

}  // namespace auvplan::generator
