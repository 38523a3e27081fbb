#pragma once
// A transit with a GPS fix (section 5-1-2, figure 5-3, eq. 5-1). The horizontal track is the Dubins path between
// the two poses; the vehicle climbs at its maximum pitch from the start, stays at the surface, and descends at the
// maximum pitch to arrive at depth. The climb and descent each need z / tan(theta) metres horizontally and the fix
// needs d_gps at the surface, so when the Dubins length d_total < 2 z / tan(theta) + d_gps (eq. 5-1) full turns at
// the minimum radius are inserted at the start, on the circle of the path's first turn: a helix up and over. The
// vehicle holds at the surface where it reaches it, for the mission's surface time or longer, so that the hold and
// the surface run together last at least the sensors' time to a first fix (gps_time_to_fix_s), less the run's
// part the vehicle flies still finishing its climb (it lags a climb at the pitch limit: VehicleResponse).
#include <string>
#include <vector>

#include "generator/dubins.hpp"
#include "generator/mission.hpp"

namespace auvplan::generator {

struct GpsTransit {
  DubinsPath dubins;
  int loops = 0;          // full turns inserted before the Dubins path (0 for a simple fix)
  int loop_turn = 1;      // +1 left, -1 right
  double climb_m = 0.0;   // horizontal distance of the climb (and of the descent): z / tan(theta)
  double length_m = 0.0;  // horizontal length: Dubins + loops
  double hold_s = 0.0;    // the surface hold: gps.surface_time_s, longer where the surface run alone (what of it
                          // the vehicle flies at the surface) is shorter than the sensors' time to a fix
  double time_s = 0.0;    // including the surface hold
  double reset_uncertainty_m = 0.0;  // GPS fix + growth over the descent
  bool helix() const { return loops > 0; }
};

// True when eq. 5-1 asks for a helix.
bool needs_helix(double d_total_m, double depth_m, double max_pitch_rad, double d_gps_m);

GpsTransit plan_gps_transit(const Pose2& from, const Pose2& to, const Mission& mission);

// The 3-D segments (straight / arc / helix / surface hold), activity GpsFix.
std::vector<PathSegment> gps_segments(const GpsTransit& transit, const Mission& mission, const std::string& action);

// The rest of a GPS transit re-planned from where the fix put the vehicle (Algorithm 3.1 on the vehicle: a fix moves
// the estimate by up to the pre-fix 3-sigma, and the planned rest of the turn is then somewhere else): the Dubins
// path from `from` at the surface to `run_in_m` before `to` on its line, then straight to `to` (a run-in that lets
// the vehicle settle on the line), descending at `max_pitch_rad` to `depth_m` over the last depth / tan(pitch)
// metres, after full turns on the circle of its first turn where it is shorter than that (a helix down). Level at
// `speed_mps`, sloped at speed cos(pitch), as gps_segments; activity GpsFix.
struct RejoinLimits {
  double turn_radius_m = 10.0;
  double max_pitch_rad = 0.26;
  double speed_mps = 1.2;
  double run_in_m = 0.0;
};
std::vector<PathSegment> rejoin_segments(const Pose2& from, const Pose2& to, double depth_m,
                                         const RejoinLimits& limits, const std::string& action);

}  // namespace auvplan::generator
