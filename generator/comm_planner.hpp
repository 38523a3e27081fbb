#pragma once
// The communication planner (section 5-1-2): each communication area is passed through at its centre (the polygon's
// area centroid by CGAL; for a non-convex area whose centroid lies outside, the interior point farthest from the
// border on a 1 m-scale grid), reached and left by Dubins paths, the heading at the centre chosen among 36 (every
// 10 degrees) to make the pair shortest. The guard value comm_radius is the centre's distance to the border.
#include <string>
#include <vector>

#include "generator/dubins.hpp"
#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

struct CommVia {
  DubinsPath in, out;
  double length_m() const { return in.length_m() + out.length_m(); }
};

CommVia plan_comm_via(const Pose2& from, const Pose2& to, Point2 centre, double radius_m);
CommCentre comm_centre(const CommArea& area, std::size_t index);

// The centres of the mission's communication areas, c0, c1, ...
std::vector<CommCentre> comm_centres(const Mission& mission);

// The move from -> to through `centre`: Dubins paths in and out, their growth; its time at the transit speed.
Move comm_move(const SurveyLayout& layout, const CommCentre& centre, const std::string& from, const std::string& to,
               const Mission& mission);

// Fills layout.comm_centres and layout.comms.
void plan_comms(SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
