#pragma once
// The Problem Generator for the lane model of the survey domain (model/survey_lanes.hpp, issue 15): a fixed
// boustrophedon layout over the bounding rectangle whose lanes the Task Planner must keep closed, choosing for each
// turn a plain transit or a GPS fix, and for each leg a plain pass or one with a GPS fix in its middle.
//
// The layout: n = floor(W / swath) + 1 + extra legs (always some swath to spare), leg i entered at along 0 when i is
// even; the spare n * swath - W shared by the two outer edges and the n - 1 lanes, at each end of the rectangle:
// - Parallel: every gap the same at both ends (legs parallel);
// - Joined: each lane's overlap split between its ends in proportion to what the lane must absorb there with a fix
//   in the middle of every leg (the lane model's steady state: the turn's growth at the end a turn joins, the fix's
//   independent errors at the far end), the edges sharing what the lanes leave; the legs are slightly tilted.
// The moves: start -> the first leg, each leg's end -> the next leg's start, as a Dubins transit, with GPS allowed
// as a GPS transit (gps_path.hpp), and through each contact cluster's revisit area (revisit_planner.hpp: the same
// areas, fused fix and detour as the thesis's revisits) and through each communication area; with data to hand
// over, the way home from the last leg's end to the start (a GPS fix, a communication area); every leg offers a
// mid-leg fix: the loop from its middle to
// the surface and back onto its line, its time the largest over the restart distances the domain's horizon allows.
// Numbers are rounded safely (rounding.hpp): overlaps down; lengths, growths, times and reset uncertainties up.
#include "generator/mission.hpp"
#include "generator/problem_generator.hpp"

namespace auvplan::generator {

struct LaneLayoutOptions {
  enum class Split { Parallel, Joined };
  Split split = Split::Joined;
  int extra_legs = 0;         // legs beyond the least that leaves swath to spare
  bool mid_leg_fixes = true;  // offer survey_fix_mid (with GPS allowed); off: fixes in the turns only
};

// Throws model::InputError naming the field for what the lane model does not cover yet: a decomposed area (cells,
// holes, no-go zones, several areas).
GeneratedProblem generate_lane_problem(const Mission& mission, const LaneLayoutOptions& options = {});

}  // namespace auvplan::generator
