#pragma once
// The transit planner (section 5-1-2): each waypoint is connected to its k nearest leg waypoints (straight-line
// distance) within the distance threshold, both ways ("start" only outwards). A waypoint is never connected to
// itself, to "start", or to the other end of its own leg. Durations and growths come from the Dubins path between
// the departure pose at `from` and the arrival pose at `to` (layout.hpp) at the transit speed. A transit whose Dubins
// path enters a no-go zone grown by its clearance is rerouted around the zones (detour.hpp), or left out when no
// detour is clear (no_go_check.hpp).
#include <string>
#include <utility>
#include <vector>

#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

// The ordered (from, to) pairs, sorted by from then to (waypoint order).
std::vector<std::pair<std::string, std::string>> transit_pairs(const SurveyLayout& layout,
                                                               const GeneratorParameters& parameters);

// Fills layout.transits.
void plan_transits(SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
