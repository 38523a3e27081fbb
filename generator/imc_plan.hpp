#pragma once
// The path as an IMC PlanSpecification in IMC's JSON form (field names and units of the IMC v5 message
// definitions, as LSTS Neptus / DUNE use them): one FollowPath maneuver per plan step (PathPoint offsets x north,
// y east, z down in metres from the maneuver's lat/lon/z reference; lat/lon in radians), and for each GPS fix a
// PopUp maneuver at the point where the path reaches the surface (FLG_WAIT_AT_SURFACE, duration = surface time +
// surface distance / speed) followed by the FollowPath of the descent. Maneuvers are chained with
// "ManeuverIsDone" transitions. Needs a geographic origin (a WGS84 mission); throws InputError otherwise.
#include <string>

#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::generator {

std::string to_imc_plan(const Mission& mission, const Path& path, const std::string& plan_id,
                        double sample_spacing_m = 10.0);

}  // namespace auvplan::generator
