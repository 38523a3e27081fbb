#pragma once
// A survey pattern that takes its GPS fixes in the middle of the legs instead of in the turns between them
// (docs/simulation.md, "Where to take the fixes"). Under a heading-bias random walk, the dominant error of DVL
// navigation, the position error is continuous through a turn, so two neighbouring legs joined by a turn are
// displaced together at that end and the lane between them stays closed there; what opens the lanes is the error
// grown between the two far ends, and a fix at each leg's middle halves the distance flown since the last fix
// there (about L/2 + a turn instead of L + the descent). The pattern:
// - the same rectangle and leg direction as the survey planner and the lawnmower;
// - n = floor(W / swath) + 1 legs (always some swath to spare), the spare n * swath - W shared by the two outer
//   edges and the n - 1 lanes (o = spare / (n + 1) each on average); each lane's overlap is split between its ends
//   in proportion to the mission's 3-sigma of its opening there (the turn's growth at the joined end, a leg's and
//   the turn's at the far end: docs/simulation.md, "What a lane must absorb"), and at each end the edges share what
//   the lanes leave, so the legs are slightly tilted;
// - every leg extended by a run-in and run-out e beyond the rectangle (eq. 4-2) equal to the along-track 3-sigma at
//   its end: the loop's reset uncertainty u_f plus what the turn's motion across the legs added along them,
//   e = u_f + g (swath - o);
// - in the middle of every leg a GPS transit that returns to the same line (generator/gps_path.hpp: a loop, with
//   helix turns when eq. 5-1 asks for them) to a restart point b behind the split (the imaging resumes there), b at
//   least the along-track 3-sigma on both sides of the fix, u_f + g (swath - o) (after the fix u_f; before it what
//   the last turn's motion across the legs added along them, which a heading error makes along-track error), and
//   chosen to make loop plus re-imaged stretch shortest;
// - plain Dubins transits between the legs (no fixes in the turns).
// It is a fixed pattern, not a plan of the planning system: the planning domain (thesis ch. 4) can only fix
// between legs, and its uncertainty model (the 3-sigma at a leg's start) does not see the turn continuity.
#include "generator/mission.hpp"
#include "generator/path.hpp"

namespace auvplan::generator {

struct MidLegFixPattern {
  Path path;
  int legs = 0;
  double overlap_m = 0.0;          // mean across-track overlap of neighbouring swaths, and of each outer edge
  double joined_overlap_m = 0.0;   // a lane's overlap at the end a turn joins its two legs
  double far_overlap_m = 0.0;      // and at its other end (the two add up to 2 overlap_m)
  double run_m = 0.0;              // run-in and run-out beyond the rectangle's edges
  double restart_back_m = 0.0;     // the imaging resumes this far behind the split point
  double fix_uncertainty_m = 0.0;  // the loop's reset uncertainty (3-sigma after the descent)
  double loop_time_s = 0.0;        // duration of one mid-leg GPS loop
};

struct MidLegFixOptions {
  double restart_back_m = 0.0;  // > 0: use this restart distance instead of the rule above (experiments)
};

// Throws model::InputError when the mission does not allow GPS fixes or its straight growth is not below 1.
MidLegFixPattern mid_leg_fix_pattern(const Mission& mission, const MidLegFixOptions& options = {});

}  // namespace auvplan::generator
