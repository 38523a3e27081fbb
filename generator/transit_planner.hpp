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

#include "generator/detour.hpp"
#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

// The ordered (from, to) pairs, sorted by from then to (waypoint order).
std::vector<std::pair<std::string, std::string>> transit_pairs(const SurveyLayout& layout,
                                                               const GeneratorParameters& parameters);

// One transit's flight from `departure` to `arrival`: the direct Dubins path, or where it enters a grown no-go zone,
// the detour around the zones that `detours` finds (`no_go` nullptr: no zones, the direct path). `clear` false: the
// direct path enters a zone and no detour is clear (the paths are the direct one). The move holds the length, the
// transit time and the growth of the paths, and the detour's points (from, to and via are left to the caller).
struct TransitFlight {
  std::vector<DubinsPath> paths;
  Move move;
  bool clear = true;
};
TransitFlight fly_transit(const Pose2& departure, const Pose2& arrival, const Mission& mission, const NoGoCheck* no_go,
                          const DetourPlanner* detours);

// Fills layout.transits.
void plan_transits(SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
