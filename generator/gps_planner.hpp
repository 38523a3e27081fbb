#pragma once
// The GPS planner (section 5-1-2): the same connections as the transit planner, each flown as a GPS transit
// (gps_path.hpp): simple, or with a helix when eq. 5-1 says so. The value assigned to total_uncertainty is the fix's
// own uncertainty plus the growth while descending to the next waypoint.
#include "generator/layout.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

// Fills layout.gps_transits (empty when the mission does not allow GPS fixes).
void plan_gps(SurveyLayout& layout, const Mission& mission);

}  // namespace auvplan::generator
