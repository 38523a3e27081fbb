#pragma once
// The path as an IMC PlanSpecification (imc/): one FollowPath maneuver per plan step (PathPoint offsets x north,
// y east, z down in metres from the maneuver's lat/lon/z reference, rounded to centimetres; lat/lon in radians; z
// units DEPTH; a level straight segment by its end point, turns and depth changes a point every sample_spacing_m), and for
// each GPS fix the FollowPath of the climb, a PopUp at depth 0 at the end of the surface run (WAIT_AT_SURFACE,
// duration = the surface hold; DUNE flies the surface run as the PopUp's way to its lat/lon) and the FollowPath of
// the descent.
// Maneuvers are chained with "ManeuverIsDone" transitions. Timeouts: twice the maneuver's time plus a margin, at
// most 65535 s (IMC's uint16_t; DUNE does not enforce a FollowPath's). Needs a geographic origin (a WGS84
// mission); throws InputError otherwise.
// Two forms of the same specification: IMC's binary packet (vehicle_plan.imc, what DUNE and Neptus read) and
// auvplan's JSON form of it (vehicle_plan.imc.json, generator/imc/json.hpp; for people and scripts, no IMC tool reads it).
#include <cstdint>
#include <string>
#include <vector>

#include "generator/mission.hpp"
#include "generator/path.hpp"
#include "generator/imc/plan_check.hpp"
#include "generator/imc/plan_messages.hpp"

namespace auvplan::generator {

imc::PlanSpecification imc_plan(const Mission& mission, const Path& path, const std::string& plan_id,
                                double sample_spacing_m = 10.0);

// The limits the vehicle plan of `mission` is checked against before it is written or sent: /vehicle/max_depth_m
// (without it the survey depth and a centimetre: no point of the plan goes deeper than the mission asks) and /vehicle/home.
imc::PlanLimits vehicle_plan_limits(const Mission& mission);

// The JSON form, indented, with a final newline.
std::string to_imc_plan(const Mission& mission, const Path& path, const std::string& plan_id,
                        double sample_spacing_m = 10.0);

// The binary packet (header with timestamp 0 and null addresses: a plan file, not a sent message). EncodeError
// (an InputError) if the plan exceeds IMC's 65535-byte payload.
std::vector<std::uint8_t> to_imc_packet(const Mission& mission, const Path& path, const std::string& plan_id,
                                        double sample_spacing_m = 10.0);

}  // namespace auvplan::generator
