#pragma once
// Connections through an area (revisit and communication transits): from each waypoint, the k leg waypoints with
// the shortest straight-line route from -> area entry ... area exit -> to. No distance threshold applies, so a far
// area stays available and the planner decides whether it pays (section 6-1-1, the small far revisit area).
#include <string>
#include <utility>
#include <vector>

#include "generator/layout.hpp"

namespace auvplan::generator {

std::vector<std::pair<std::string, std::string>> via_pairs(const SurveyLayout& layout, Point2 entry, Point2 exit,
                                                           int k);

}  // namespace auvplan::generator
